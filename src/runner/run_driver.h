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

#include "runner/run_result.h"
#include "scenario/spec.h"

namespace talus::runner {

struct RunOptions {
  std::filesystem::path out;
  bool force = false;           // replace a previous talus run in `out`
  int threads = 0;              // 0: openmp's default
  std::ostream* log = nullptr;  // counts and progress lines; null: silent
  double checkpoint_every = 0;  // simulated s between checkpoints; 0: only on a signal
  double vtk_every = 0;         // simulated s between paraview frames of the flow; 0: none
};

// the run stopped by the divergence guard (exit code 3): the message names the body, the
// time and a safe time-step factor; the outputs stay as .part files.
struct DivergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a signal stopped the run (exit code 128 + signal): after writing a checkpoint, or before
// the output folder was made (checkpointed false: nothing to resume).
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
