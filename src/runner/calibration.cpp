#include "runner/calibration.h"

#include <fmt/format.h>

#include <atomic>
#include <cmath>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

#include "analysis/python.h"
#include "analysis/report.h"
#include "runner/output_files.h"
#include "runner/run_driver.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

double metric_of(const fs::path& summary_file, const std::string& metric) {
  std::ifstream in(summary_file);
  const nlohmann::json summary = nlohmann::json::parse(in);
  const nlohmann::json::json_pointer where = scenario::json_pointer_of(metric);
  if (!summary.contains(where) || !summary.at(where).is_number())
    throw scenario::ScenarioError(
        fmt::format("--target {}: {} has no number under that name", metric, summary_file.string()),
        "--target");
  return summary.at(where).get<double>();
}

}  // namespace

CalibrationResult calibrate(const CalibrationOptions& o) {
  if (!scenario::find_key(o.key))
    throw scenario::ScenarioError(fmt::format("--param {}: unknown key (did you mean '{}'?)", o.key,
                                              scenario::nearest_key(o.key)),
                                  o.key);
  // every case's scenario is checked before anything runs or is written.
  struct Case {
    std::string value;
    long long seed;
    scenario::ScenarioSpec spec;
    fs::path dir;
  };
  std::vector<Case> cases;
  const scenario::ScenarioSpec base = scenario::load_scenario(o.scenario, o.overrides);
  for (const std::string& value : o.values) {
    for (int s = 0; s < o.seeds; ++s) {
      std::vector<std::string> overrides = o.overrides;
      overrides.push_back(o.key + "=" + value);
      overrides.push_back(fmt::format("run.seed={}", base.run.seed + s));
      Case c{value, base.run.seed + s, scenario::load_scenario(o.scenario, overrides), {}};
      c.dir = o.out / "cases" / fmt::format("{}={}_seed{}", o.key, value, c.seed);
      cases.push_back(std::move(c));
    }
  }
  prepare_output_folder(o.out, o.force);
  std::vector<double> metric(cases.size(), 0.0);
  std::vector<std::string> failure(cases.size());
  std::atomic<size_t> next{0};
  std::atomic<int> interrupted{0};  // a signal stops the sweep: no worker takes a new case
  std::mutex log_lock;
  auto worker = [&] {
    for (size_t i = next++; i < cases.size() && !interrupted; i = next++) {
      try {
        RunOptions run;
        run.out = cases[i].dir;
        run.threads = 1;
        run_scenario(cases[i].spec, run);
        try {
          analysis::write_report(cases[i].dir);
        } catch (const analysis::PythonError&) {
          // summary.json is written before the figures: the metric is there.
        }
        metric[i] = metric_of(cases[i].dir / "summary.json", o.metric);
        if (o.log) {
          std::lock_guard<std::mutex> lock(log_lock);
          *o.log << fmt::format("  {} = {}, seed {}: {} = {:.6g}\n", o.key, cases[i].value,
                                cases[i].seed, o.metric, metric[i]);
        }
      } catch (const Interrupted& e) {
        interrupted = e.signal;
      } catch (const std::exception& e) {
        failure[i] = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  const int workers = std::max(1, std::min<int>(o.threads, static_cast<int>(cases.size())));
  for (int w = 0; w < workers; ++w) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (interrupted) throw Interrupted(interrupted);
  for (size_t i = 0; i < cases.size(); ++i)
    if (!failure[i].empty())
      throw std::runtime_error(fmt::format("case {} = {} (seed {}): {}", o.key, cases[i].value,
                                           cases[i].seed, failure[i]));

  CalibrationResult result;
  std::string table = fmt::format("{},seed,{}\n", o.key, o.metric);
  for (size_t i = 0; i < cases.size(); ++i) {
    result.cases.push_back({cases[i].value, cases[i].seed, metric[i]});
    table += fmt::format("{},{},{:.9g}\n", cases[i].value, cases[i].seed, metric[i]);
  }
  double best_gap = INFINITY;
  for (size_t v = 0; v < o.values.size(); ++v) {
    double sum = 0;
    for (int s = 0; s < o.seeds; ++s) sum += metric[v * o.seeds + s];
    result.mean.push_back(sum / o.seeds);
    const double gap = std::abs(result.mean.back() - o.target);
    if (gap < best_gap) best_gap = gap, result.best = o.values[v];
  }
  write_file(o.out / "calibration.csv", table);
  const nlohmann::json summary = {{"key", o.key},       {"values", o.values}, {"metric", o.metric},
                                  {"target", o.target}, {"seeds", o.seeds},   {"mean", result.mean},
                                  {"best", result.best}};
  write_file(o.out / "calibration.json", summary.dump(2) + "\n");
  try {
    analysis::run_python(
        analysis::find_python(), analysis::share_dir() / "tools" / "plot_calibration.py",
        {(o.out / "calibration.json").string(), (o.out / "calibration.csv").string(),
         (o.out / "calibration.png").string()});
  } catch (const analysis::PythonError& e) {
    if (o.log) *o.log << "talus: calibration plot not drawn: " << e.what() << "\n";
  }
  if (o.log)
    *o.log << fmt::format("  closest to {} = {:g}: {} = {}\n", o.metric, o.target, o.key,
                          result.best);
  return result;
}

}  // namespace talus::runner
