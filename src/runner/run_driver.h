#pragma once
// the run driver: one loop for every scenario kind (scenario_kind.h). it builds the kind's
// world, runs its phases as whole sampling intervals, checks each interval for divergence,
// writes checkpoints when due or on SIGINT / SIGTERM (after the step under way), keeps the records
// as .part files until the run is whole, takes paraview frames, and writes run.json (reproducible)
// and timing.json (this machine's clock).
#include <filesystem>
#include <functional>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>

#include "engine/world.h"
#include "runner/run_result.h"
#include "runner/scenario_kind.h"
#include "runner/vtk_output.h"
#include "scenario/spec.h"

namespace talus::runner {

// what the on_interval hook sees after an interval's records: the world (its state is whole:
// no half step owed), the phase, the interval's number in it (1-based) and the wall loads of the
// interval as a paraview frame draws them (sensors' segments and each wall, N/m).
struct IntervalView {
  const World& world;
  const Phase& phase;
  long long interval = 0;  // within the phase
  double time = 0;         // s into the phase
  const WallPatchLoads& loads;
};

struct RunOptions {
  std::filesystem::path out;
  bool force = false;           // replace a previous talus run in `out`
  int threads = 0;              // 0: openmp's default
  std::ostream* log = nullptr;  // counts and progress lines; null: silent
  double checkpoint_every = 0;  // simulated s between checkpoints; 0: only on a signal
  double vtk_every = 0;         // simulated s between paraview frames of the flow; 0: none
  // called after every interval's records (the python module's callback); false stops the run
  // as a signal does, with a checkpoint, by Interrupted with signal 0 (on a phase's last interval
  // the stop comes at the end of the next one). unset: no call and no loads taken, nothing else.
  std::function<bool(const IntervalView&)> on_interval;
};

// the run stopped by the divergence guard (exit code 3): the message names the body, the
// time and a safe time-step factor; the outputs stay as .part files.
struct DivergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a signal stopped the run (exit code 128 + signal): after writing a checkpoint, or before
// the output folder was made (checkpointed false: nothing to resume). signal 0: the
// on_interval hook asked to stop.
struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal_number, bool wrote_checkpoint = true)
      : std::runtime_error("interrupted"), signal(signal_number), checkpointed(wrote_checkpoint) {}
  int signal;
  bool checkpointed;
};

// a new run of a given kind into options.out (kinds::run_scenario makes the kind a scenario
// names; a test may hand one of its own); the spec gives the shared keys (run.*).
class ScenarioKind;
RunResult run_kind(std::unique_ptr<ScenarioKind> kind, const scenario::ScenarioSpec& spec,
                   const RunOptions& options);

// continues the run in options.out from its checkpoint.bin (options.force is ignored), as the
// kind `make_kind` makes of the checkpoint's scenario.
using KindMaker = std::function<std::unique_ptr<ScenarioKind>(const scenario::ScenarioSpec&)>;
RunResult resume_run(const RunOptions& options, const KindMaker& make_kind);

}  // namespace talus::runner
