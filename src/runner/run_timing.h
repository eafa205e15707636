#pragma once
// timing.json: this machine's clock for one run (wall seconds by phase and by engine stage,
// steps per second, ns per sphere-step). kept apart from run.json, which is reproducible.
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "engine/world.h"

namespace talus::runner {

struct RunClock {
  double setup_s = 0;                                   // bodies and set-up, wall s
  std::vector<std::pair<std::string, double>> phase_s;  // wall s stepping each phase
  double stepping_s = 0;                                // wall s of run(): phases and files
  long long steps_at_start = 0;                         // a resumed run counts from there
  double resumed_at_s = 0;                              // simulated s; 0 for a new run
};

nlohmann::json timing_json(const World& world, const RunClock& clock, long long spheres,
                           const nlohmann::json& governor_summary);

}  // namespace talus::runner
