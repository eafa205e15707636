#include "runner/run_driver.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/divergence.h"
#include "engine/world.h"
#include "runner/checkpoint.h"
#include "runner/folder_lock.h"
#include "runner/output_files.h"
#include "runner/progress.h"
#include "runner/run_checkpoint.h"
#include "runner/run_timing.h"
#include "runner/scenario_kind.h"
#include "runner/stop_request.h"
#include "runner/thread_governor.h"
#include "runner/vtk_output.h"
#include "scenario/keys.h"

namespace talus::runner {
namespace {

using scenario::ScenarioSpec;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// where the driver stands; with the kind's own counters, all of it goes into the checkpoint.
struct Progression {
  size_t phase = 0;                    // index into the kind's phases
  std::vector<long long> intervals;    // done, per phase
  std::vector<long long> phase_steps;  // the world's step count when each phase began
  nlohmann::json basics;               // the kind's set-up block of run.json
  std::vector<std::pair<double, std::string>> vtk_frames;  // (t, frame stem) written so far
  long steps_in_interval = 0;  // of the interval under way: a signal stops a run between steps

  NLOHMANN_DEFINE_TYPE_INTRUSIVE(Progression, phase, intervals, phase_steps, basics, vtk_frames,
                                 steps_in_interval)
};

class RunDriver {
 public:
  RunDriver(ScenarioSpec spec, RunOptions options, std::unique_ptr<ScenarioKind> kind)
      : spec_(std::move(spec)),
        options_(std::move(options)),
        kind_(std::move(kind)),
        phases_(kind_->phases()),
        world_(kind_->model()) {
    if (options_.threads > 0) omp_set_num_threads(options_.threads);
    governor_ = std::make_unique<ThreadGovernor>(omp_get_max_threads(), options_.log);
    p_.intervals.assign(phases_.size(), 0);
    p_.phase_steps.assign(phases_.size(), 0);
  }

  // a new run: the kind's bodies and time step, then (and only then) the output folder.
  void start() {
    const auto began = Clock::now();
    p_.basics = kind_->build(world_, options_.log);
    // a signal while the bodies were built: nothing written yet, so nothing to resume.
    if (const int signal_number = stop_signal(); signal_number != 0)
      throw Interrupted(signal_number, false);
    // bad input has left nothing behind; a folder another process writes is refused untouched.
    lock_.emplace(options_.out);
    prepare_output_folder(options_.out, options_.force);
    configure_phase();
    open_parts({});
    setup_seconds_ = seconds_since(began);
  }

  // a resumed run: state and counters from the checkpoint, parts cut back to its lengths.
  void resume(Checkpoint checkpoint) {
    try {
      const nlohmann::json progress = nlohmann::json::parse(checkpoint.progress_json);
      progress.at("driver").get_to(p_);
      kind_->restore_progress(progress.at("kind"));
    } catch (const nlohmann::json::exception& e) {
      throw CheckpointError(
          fmt::format("{}: its progress record is not this talus's ({}): rerun the scenario",
                      (options_.out / "checkpoint.bin").string(), e.what()));
    }
    if (p_.phase >= phases_.size() || p_.intervals.size() != phases_.size())
      throw CheckpointError(fmt::format("{}: its phases are not those of a {} run",
                                        (options_.out / "checkpoint.bin").string(),
                                        spec_.scenario.kind));
    configure_phase();
    world_.restore_state(std::move(checkpoint.state));
    restore_sensor_sums(world_, checkpoint, options_.out / "checkpoint.bin",
                        phases_[p_.phase].name);
    resumed_at_ = (interval() + static_cast<double>(p_.steps_in_interval) / steps_per_interval()) *
                  spec_.run.sampling_interval;
    open_parts(checkpoint.part_lengths);
    if (options_.log)
      *options_.log << fmt::format("talus {}: resumed {} at {:.4f} s of simulated time\n",
                                   kind_->test_name(), phases_[p_.phase].name, resumed_at_);
  }

  RunResult run() {
    const auto began = Clock::now();
    steps_at_start_ = world_.state().step;
    std::vector<double> phase_seconds(phases_.size(), 0.0);
    try {
      while (true) {
        const auto phase_began = Clock::now();
        run_phase(phases_[p_.phase]);
        phase_seconds[p_.phase] += seconds_since(phase_began);
        for (const auto& [name, text] : kind_->end_phase(world_, phases_[p_.phase]))
          write_file(options_.out / name, text);
        if (p_.phase + 1 == phases_.size()) break;
        ++p_.phase;
        p_.phase_steps[p_.phase] = world_.state().step;
        configure_phase();
      }
      return finish(phase_seconds, seconds_since(began));
    } catch (const WriteError& e) {
      throw WriteError(write_failure_message(e.what(), options_.out));
    }
  }

 private:
  ScenarioSpec spec_;
  RunOptions options_;
  std::unique_ptr<ScenarioKind> kind_;
  std::vector<Phase> phases_;
  World world_;
  Progression p_;
  std::vector<std::unique_ptr<PartFile>> parts_;
  double resumed_at_ = 0;
  long long steps_at_start_ = 0;
  double setup_seconds_ = 0;  // bodies and set-up, wall s
  std::unique_ptr<ThreadGovernor> governor_;
  std::optional<FolderLock> lock_;  // a new run's, from its folder's preparation to its end
  bool stop_asked_ = false;         // by the on_interval hook: honoured as a signal 0

  long steps_per_interval() const { return p_.basics.at("steps_per_interval"); }
  long long interval() const {
    long long sum = 0;
    for (long long k : p_.intervals) sum += k;
    return sum;
  }

  void configure_phase() {
    world_.set_time_step(p_.basics.at("dt_s").get<double>());
    kind_->configure(world_, phases_[p_.phase]);
  }

  void open_parts(const std::vector<std::uint64_t>& lengths) {
    parts_.clear();
    const auto files = kind_->part_files();
    if (!lengths.empty() && lengths.size() != files.size())
      throw CheckpointError(fmt::format("{}: it records {} files, this scenario {}",
                                        (options_.out / "checkpoint.bin").string(), lengths.size(),
                                        files.size()));
    for (size_t i = 0; i < files.size(); ++i) {
      const fs::path path = options_.out / files[i].first;
      if (lengths.empty()) {
        parts_.push_back(std::make_unique<PartFile>(path));
        parts_.back()->stream() << files[i].second << "\n";
      } else {
        parts_.push_back(std::make_unique<PartFile>(path, lengths[i]));
      }
    }
  }

  void run_phase(const Phase& phase) {
    const State& state = world_.state();
    const double dt_sample = spec_.run.sampling_interval;
    long long& done = p_.intervals[p_.phase];
    const long long vtk_every = options_.vtk_every > 0 && phase.recorded
                                    ? std::max(1LL, std::llround(options_.vtk_every / dt_sample))
                                    : 0;
    if (vtk_every > 0 && done == 0 && p_.vtk_frames.empty()) {
      WallPatchLoads unloaded = kind_->frame_loads(world_);  // nothing loaded yet at the start
      for (auto& sensor : unloaded.segment_force_per_width)
        std::fill(sensor.begin(), sensor.end(), 0.0);
      std::fill(unloaded.wall_force_per_width.begin(), unloaded.wall_force_per_width.end(), 0.0);
      write_frame(0, unloaded);
    }
    Progress progress(options_.log, phase.name, 0, phase.intervals * dt_sample);
    const long long phase_began = p_.phase_steps[p_.phase];
    while (done < phase.intervals) {
      step_interval();
      const long long k = ++done;
      const double t = k * dt_sample;
      const bool frame = vtk_every > 0 && k % vtk_every == 0;
      const bool hook = static_cast<bool>(options_.on_interval);
      WallPatchLoads loads;
      if (frame || hook) loads = kind_->frame_loads(world_);  // before the kind resets its sums
      const bool over = kind_->record(world_, phase, k, parts_);
      check_output();
      if (frame) write_frame(t, loads);
      if (hook && !options_.on_interval(IntervalView{world_, phase, k, t, loads}))
        stop_asked_ = true;
      progress.update(t, state.step - phase_began);
      if (over) break;  // the phase ends on this interval: no guard, as before a next phase
      // a recorded phase's time is the records' own (the flow's: from gate removal).
      after_interval(phase.recorded ? fmt::format("t = {:.4f} s", t)
                                    : fmt::format("{:.4f} s into {}", t, phase.name));
    }
    progress.finish(done * dt_sample, state.step - phase_began);
  }

  // the steps of one interval, from where a resumed run stood. a stop request is looked at
  // after every step (a volatile read), so an interval of minutes does not delay it.
  void step_interval() {
    const long steps = steps_per_interval();
    while (p_.steps_in_interval < steps) {
      world_.step();
      ++p_.steps_in_interval;
      governor_->check();
      if (const int signal_number = stop_signal(); signal_number != 0) {
        save_checkpoint(options_.out / "checkpoint.bin");
        throw Interrupted(signal_number);
      }
    }
    p_.steps_in_interval = 0;
  }

  // after each interval's records: a failed write (a full disk) or a folder removed under the
  // run stops it here, a stat and a flag test an interval, not at the end of the run.
  void check_output() {
    for (auto& part : parts_) part->check();
    std::error_code ec;
    if (!fs::exists(options_.out / run_marker, ec))
      throw WriteError(fmt::format("{}: the results folder (or its {}) was removed during the run",
                                   options_.out.string(), run_marker));
  }

  // once per interval: the divergence guard, then a checkpoint when due or asked for.
  void after_interval(const std::string& when) {
    const Divergence d = check_divergence(world_.state());
    if (d.found) {
      // the state as it diverged, for a look; a periodic checkpoint.bin (the last good state)
      // is kept as it was.
      save_checkpoint(options_.out / "checkpoint-diverged.bin");
      throw DivergenceError(fmt::format(
          "diverged at {}: {}; the state is in checkpoint-diverged.bin; rerun with a smaller time "
          "step (e.g. --set run.dt_factor={:g}) or check the stiffness keys",
          when, d.what, spec_.run.dt_factor / 4));
    }
    const double every = options_.checkpoint_every;
    const long long every_intervals =
        every > 0 ? std::max(1LL, std::llround(every / spec_.run.sampling_interval)) : 0;
    const int signal_number = stop_signal();
    const bool stop = signal_number != 0 || stop_asked_;
    if (stop || (every_intervals > 0 && interval() % every_intervals == 0)) {
      save_checkpoint(options_.out / "checkpoint.bin");
    }
    if (stop) throw Interrupted(signal_number);
  }

  void save_checkpoint(const fs::path& file) {
    std::vector<std::uint64_t> lengths;
    for (auto& part : parts_) lengths.push_back(part->length());
    const nlohmann::json progress = {{"driver", p_}, {"kind", kind_->progress_json()}};
    write_checkpoint(file, checkpoint_of(spec_, progress.dump(), std::move(lengths), world_));
  }

  void write_frame(double t, const WallPatchLoads& loads) {
    write_vtk_frame(options_.out, t, world_.state(), loads, p_.vtk_frames);
  }

  RunResult finish(const std::vector<double>& phase_seconds, double total_seconds) {
    RunResult result;
    result.test_name = kind_->test_name();
    result.grains = p_.basics.at("grains");
    result.spheres = p_.basics.at("spheres");
    result.sample_mass = p_.basics.value("sample_mass_kg", 0.0);
    result.dt = p_.basics.at("dt_s");
    result.resumed_at = resumed_at_;

    // everything in run.json is reproducible; the clock goes to timing.json.
    for (auto& part : parts_) part->finish();
    nlohmann::json run = p_.basics;
    run["talus_version"] = TALUS_VERSION;
    run["test"] = result.test_name;
    run["seed"] = spec_.run.seed;
    run["scenario"] = scenario::resolved_json(spec_);
    kind_->finish(world_, run, result);
    write_file(options_.out / "run.json", run.dump(2) + "\n");
    RunClock clock{.setup_s = setup_seconds_,
                   .phase_s = {},
                   .stepping_s = total_seconds,
                   .steps_at_start = steps_at_start_,
                   .resumed_at_s = resumed_at_};
    for (size_t i = 0; i < phases_.size(); ++i)
      clock.phase_s.emplace_back(phases_[i].name, phase_seconds[i]);
    const nlohmann::json timing = timing_json(world_, clock, result.spheres, governor_->summary());
    write_file(options_.out / "timing.json", timing.dump(2) + "\n");
    std::error_code ignore;
    fs::remove(options_.out / "checkpoint.bin", ignore);  // the run is whole: nothing to resume
    if (options_.log) {
      *options_.log << fmt::format(
          "  F_total peak {:.1f} N/m, final {:.1f} N/m (raw 1 ms means); wall time {:.1f} s\n"
          "  results in {}\n",
          result.peak_total, result.final_total, setup_seconds_ + total_seconds,
          options_.out.string());
    }
    return result;
  }
};

}  // namespace

RunResult run_kind(std::unique_ptr<ScenarioKind> kind, const ScenarioSpec& spec,
                   const RunOptions& options) {
  RunDriver run(spec, options, std::move(kind));
  run.start();
  return run.run();
}

RunResult resume_run(const RunOptions& options, const KindMaker& make_kind) {
  // a folder another process writes is refused before its checkpoint is even read.
  std::error_code ec;
  std::optional<FolderLock> lock;
  if (std::filesystem::is_directory(options.out, ec)) lock.emplace(options.out);
  Checkpoint checkpoint = read_checkpoint(options.out / "checkpoint.bin");
  const ScenarioSpec spec =
      scenario::spec_from_json(nlohmann::json::parse(checkpoint.scenario_json));
  RunDriver run(spec, options, make_kind(spec));
  run.resume(std::move(checkpoint));
  return run.run();
}

}  // namespace talus::runner
