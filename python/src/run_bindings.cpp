// runs: a spec into a results folder through kinds::run_scenario, as `talus run` (and its
// report after), with an optional python callback after intervals. the gil is released while
// the engine steps and taken back for the callback, where python's signals are looked at too,
// so ctrl-c stops a run with a checkpoint as SIGINT stops `talus run`.
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "analysis/report.h"
#include "bindings.h"
#include "interval_view.h"
#include "io/python.h"
#include "kinds/kinds.h"
#include "runner/folder_lock.h"
#include "runner/run_driver.h"

namespace talus::python {
namespace {

// the callback's side of a run: what python raised in it, if anything (kept with the gil).
struct Hook {
  py::object fn;            // none: only python's signals are looked at
  double every = 0;         // simulated s between calls; 0: every interval
  long long intervals = 0;  // the same in whole intervals, from the first interval's time
  std::optional<py::error_already_set> raised;
  bool stopped = false;  // fn returned False

  bool operator()(const runner::IntervalView& view) {
    py::gil_scoped_acquire gil;
    if (PyErr_CheckSignals() != 0) {  // ctrl-c: KeyboardInterrupt, raised after the checkpoint
      raised.emplace();
      return false;
    }
    if (fn.is_none()) return true;
    if (intervals == 0)
      intervals =
          std::max(1LL, std::llround(every * static_cast<double>(view.interval) / view.time));
    if (view.interval % intervals != 0) return true;
    // python owns the view; once the call is over it is cut from the state, so a view kept
    // past the call raises instead of reading memory the engine has moved.
    py::object handle = py::cast(PyIntervalView{&view});
    auto forget = [&] { handle.cast<PyIntervalView&>().view = nullptr; };
    try {
      const py::object answer = fn(handle);
      forget();
      if (answer.is(py::bool_(false))) stopped = true;
      return !stopped;
    } catch (py::error_already_set& e) {
      forget();
      raised.emplace(std::move(e));
      return false;
    }
  }
};

py::dict result_dict(const runner::RunResult& r, bool stopped) {
  py::dict out;
  out["test_name"] = r.test_name;
  out["grains"] = r.grains;
  out["spheres"] = r.spheres;
  out["sample_mass_kg"] = r.sample_mass;
  out["dt_s"] = r.dt;
  out["peak_total_N_per_m"] = r.peak_total;
  out["final_total_N_per_m"] = r.final_total;
  out["resumed_at_s"] = r.resumed_at;
  out["stopped"] = stopped;
  return out;
}

// the report after a finished run, as talus run's: a missing plotting interpreter leaves the
// numbers and is said in "report_error".
void report_into(py::dict& result, const std::filesystem::path& dir) {
  try {
    py::gil_scoped_release nogil;
    std::error_code ec;
    std::optional<runner::FolderLock> lock;
    if (std::filesystem::is_directory(dir, ec)) lock.emplace(dir);
    analysis::write_report(dir);
  } catch (const io::PythonError& e) {
    result["report_error"] = std::string(e.what());
  }
}

template <class Run>
py::dict guarded_run(runner::RunOptions options, py::object on_interval, double every, bool report,
                     Run run) {
  auto hook = std::make_shared<Hook>();
  hook->fn = std::move(on_interval);
  hook->every = every;
  options.on_interval = [hook](const runner::IntervalView& v) { return (*hook)(v); };
  runner::RunResult result;
  bool stopped = false;
  try {
    py::gil_scoped_release nogil;
    result = run(options);
  } catch (const runner::Interrupted& e) {
    if (hook->raised) {
      py::error_already_set raised = std::move(*hook->raised);
      hook->raised.reset();
      throw raised;
    }
    stopped = true;
  }
  py::dict out = result_dict(result, stopped);
  if (stopped) {
    out["checkpoint"] = (options.out / "checkpoint.bin").string();
    return out;
  }
  if (report) report_into(out, options.out);
  return out;
}

runner::RunOptions options_of(const std::filesystem::path& out, int threads, bool force,
                              double checkpoint_every, double vtk_every, bool log) {
  runner::RunOptions o;
  o.out = out;
  o.threads = threads;
  o.force = force;
  o.checkpoint_every = checkpoint_every;
  o.vtk_every = vtk_every;
  o.log = log ? &std::cout : nullptr;
  return o;
}

}  // namespace

void bind_run(py::module_& m) {
  m.def(
      "run",
      [](const scenario::ScenarioSpec& spec, const std::filesystem::path& out, int threads,
         bool force, double checkpoint_every, double vtk_every, py::object on_interval,
         double every, bool log, bool report) {
        return guarded_run(options_of(out, threads, force, checkpoint_every, vtk_every, log),
                           std::move(on_interval), every, report, [&](const runner::RunOptions& o) {
                             return kinds::run_scenario(spec, o);
                           });
      },
      py::arg("spec"), py::arg("out"), py::arg("threads") = 0, py::arg("force") = false,
      py::arg("checkpoint_every") = 0.0, py::arg("vtk_every") = 0.0,
      py::arg("on_interval") = py::none(), py::arg("every") = 0.0, py::arg("log") = false,
      py::arg("report") = true);
  m.def(
      "resume",
      [](const std::filesystem::path& out, int threads, double checkpoint_every, double vtk_every,
         py::object on_interval, double every, bool log, bool report) {
        return guarded_run(options_of(out, threads, false, checkpoint_every, vtk_every, log),
                           std::move(on_interval), every, report,
                           [&](const runner::RunOptions& o) { return kinds::resume_run(o); });
      },
      py::arg("out"), py::arg("threads") = 0, py::arg("checkpoint_every") = 0.0,
      py::arg("vtk_every") = 0.0, py::arg("on_interval") = py::none(), py::arg("every") = 0.0,
      py::arg("log") = false, py::arg("report") = true);
}

}  // namespace talus::python
