#pragma once
// a flume test from a validated scenario: build the sample, settle it against the closed gate,
// remove the gate at t = 0, let it flow, and write the results folder:
//   wall_forces.csv, energy.csv, flow_window.csv (grains 0.40-0.50 m upstream of the wall every
//   5 ms: t, grain, z, v_x), run.json (reproducible), timing.json (this machine's clock),
//   checkpoint.bin (with --checkpoint-every, and on SIGINT / SIGTERM), vtk/ and *.pvd (with
//   --vtk-every).
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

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

// the grains' x-momentum account over the flow (gate removal to the end), for checks:
// momentum_end - momentum_start = gravity_impulse + sum of wall_impulse.
struct MomentumAccount {
  double momentum_start = 0;         // kg m/s, sum m v_x at gate removal
  double momentum_end = 0;           // kg m/s
  double gravity_impulse = 0;        // N s, sum m g_x times the flow time
  std::vector<double> wall_impulse;  // N s, x-impulse of each flow wall on the grains
  std::vector<std::string> wall_names;
};

struct RunResult {
  std::string test_name;
  long grains = 0, spheres = 0;
  double sample_mass = 0;  // kg
  double dt = 0;           // s
  double peak_total = 0;   // N/m, largest raw F_total row
  double final_total = 0;  // N/m, last row
  double resumed_at = 0;   // s of simulated time (settling + flow) where a resume started
  MomentumAccount momentum;
};

// the run stopped by the divergence guard (exit code 3): the message names the body, the
// time and a safe time-step factor; the outputs stay as .part files.
struct DivergenceError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// a signal stopped the run after writing a checkpoint (exit code 128 + signal).
struct Interrupted : std::runtime_error {
  explicit Interrupted(int signal_number)
      : std::runtime_error("interrupted"), signal(signal_number) {}
  int signal;
};

RunResult run_flume(const scenario::ScenarioSpec& spec, const RunOptions& options);

// continues the run in options.out from its checkpoint.bin (options.force is ignored).
RunResult resume_flume(const RunOptions& options);

// SIGINT and SIGTERM make a running run checkpoint and stop at the next sampling interval.
void install_signal_handlers();

}  // namespace talus::runner
