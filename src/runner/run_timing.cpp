#include "runner/run_timing.h"

namespace talus::runner {

nlohmann::json timing_json(const World& world, const RunClock& clock, long long spheres,
                           const nlohmann::json& governor_summary) {
  const State& state = world.state();
  nlohmann::json stages = nlohmann::json::object();
  for (size_t s = 0; s < stage_names.size(); ++s)
    stages[std::string(stage_names[s])] = world.stage_seconds()[s];
  double stepped = 0;
  nlohmann::json wall_seconds = {{"setup", clock.setup_s},
                                 {"total", clock.setup_s + clock.stepping_s}};
  for (const auto& [name, seconds] : clock.phase_s) {
    wall_seconds[name] = seconds;
    stepped += seconds;
  }
  const long long steps = state.step - clock.steps_at_start;
  const double sphere_steps = static_cast<double>(steps) * spheres;
  return {
      {"threads", governor_summary.at("threads")},
      {"thread_governor", governor_summary},
      {"resumed_at_s", clock.resumed_at_s},
      {"wall_seconds", wall_seconds},
      {"engine_stage_seconds", stages},
      {"steps", state.step},
      {"steps_per_second", stepped > 0 ? steps / stepped : 0.0},
      {"ns_per_sphere_step", stepped > 0 ? 1e9 * stepped / sphere_steps : 0.0},
      {"neighbour_builds", state.neighbour_builds},
  };
}

}  // namespace talus::runner
