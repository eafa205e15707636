#pragma once
// what a run returns to its caller (tests, calibration), apart from the files it writes.
#include <string>
#include <vector>

namespace talus::runner {

// the grains' x-momentum account over the recorded phase, for checks:
// momentum_end - momentum_start = gravity_impulse + sum of wall_impulse.
struct MomentumAccount {
  double momentum_start = 0;         // kg m/s, sum m v_x at the phase's start
  double momentum_end = 0;           // kg m/s
  double gravity_impulse = 0;        // N s, sum m g_x times the phase's time
  std::vector<double> wall_impulse;  // N s, x-impulse of each wall on the grains
  std::vector<std::string> wall_names;
};

struct RunResult {
  std::string test_name;
  long grains = 0, spheres = 0;
  double sample_mass = 0;  // kg
  double dt = 0;           // s
  double peak_total = 0;   // N/m, largest raw F_total row of the main sensor
  double final_total = 0;  // N/m, its last row
  double resumed_at = 0;   // s of simulated time (all phases) where a resume started
  MomentumAccount momentum;
};

}  // namespace talus::runner
