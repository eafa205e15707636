#include "scenario/shared_keys.h"

#include "scenario/key_makers.h"

namespace talus::scenario {

using namespace key;

Key kind_key(std::string meaning, std::vector<std::string> choices) {
  return text("scenario.kind", std::move(meaning), std::move(choices),
              [](ScenarioSpec& s) -> std::string& { return s.scenario.kind; });
}

// the grains: shape, grading, material.
std::vector<Key> grain_keys() {
  using S = ScenarioSpec;
  return {
      text("grain.shape", "\"dyad\": two-sphere clump of aspect 3/2; \"sphere\"",
           {"dyad", "sphere"}, [](S& s) -> std::string& { return s.grain.shape; }),
      optional_positive(
          "grain.d50",
          "m, D50 of eq. 6 and the flow measures (unset: 0.015 m, or the psd table's D50 by mass)",
          [](S& s) -> std::optional<double>& { return s.grain.d50; }),
      positive("grain.d_min", "m, smallest diameter (uniform in number when no table)",
               [](S& s) -> double& { return s.grain.d_min; }),
      positive("grain.d_max", "m, largest diameter", [](S& s) -> double& { return s.grain.d_max; }),
      positive("grain.unit_weight", "N/m^3, gamma_s; grain density = gamma_s / 9.81",
               [](S& s) -> double& { return s.grain.unit_weight; }),
      positive("grain.young_modulus", "Pa, E: sphere stiffness k_i = E d_i",
               [](S& s) -> double& { return s.grain.young_modulus; }),
      angle("grain.friction_deg", "degree, grain-grain friction angle (the paper is silent)",
            [](S& s) -> double& { return s.grain.friction_deg; }),
      text("grain.psd.basis", "\"number\" or \"mass\": what the table's passing percent counts",
           {"number", "mass"}, [](S& s) -> std::string& { return s.grain.psd.basis; }),
      number_list("grain.psd.diameters", "m, ascending sieve sizes of the grading table", 0, inf,
                  [](S& s) -> std::vector<double>& { return s.grain.psd.diameters; }),
      number_list("grain.psd.passing_percent", "%, passing at each diameter, 0 first and 100 last",
                  0, 100, [](S& s) -> std::vector<double>& { return s.grain.psd.passing_percent; }),
  };
}

// the contact law between any two bodies.
std::vector<Key> contact_keys() {
  using S = ScenarioSpec;
  return {
      number("contact.restitution", "normal restitution of the clamped head-on collision", 0, 1,
             true, false, [](S& s) -> double& { return s.contact.restitution; }),
      number("contact.kt_over_kn", "tangential / normal stiffness", 0, inf, true, false,
             [](S& s) -> double& { return s.contact.kt_over_kn; }),
      text("contact.damping_mass",
           "\"body\": m_eff of the bodies (rebounds at epsilon); \"member\": of the member spheres "
           "as yade",
           {"body", "member"}, [](S& s) -> std::string& { return s.contact.damping_mass; }),
      text("contact.dashpot",
           "\"stepped\": damping solved for the time step, the head-on rebound is epsilon at any "
           "run.dt_factor up to 0.3; \"continuous\": the continuous law's, short of epsilon by "
           "o(dt), as yade (docs/convergence.md)",
           {"stepped", "continuous"}, [](S& s) -> std::string& { return s.contact.dashpot; }),
      text("contact.friction_rule",
           "grain-wall friction angle: \"own\", the wall's; \"min\", the smaller of the grain's "
           "and the wall's, as yade combines two materials",
           {"own", "min"}, [](S& s) -> std::string& { return s.contact.friction_rule; }),
  };
}

// the run: its time, step, seed and the speed-only settings.
std::vector<Key> run_keys() {
  using S = ScenarioSpec;
  return {
      positive("run.flow_time", "s, simulated after the gate is removed",
               [](S& s) -> double& { return s.run.flow_time; }),
      positive("run.sampling_interval", "s, wall forces are means over it; one output row each",
               [](S& s) -> double& { return s.run.sampling_interval; }),
      number("run.dt_factor", "C_dt: dt = C_dt min sqrt(m_eff / k_n)", 0, 1, true, false,
             [](S& s) -> double& { return s.run.dt_factor; }),
      integer("run.seed", "seed of the sample's sizes, positions and orientations", 0, 9.007e15,
              [](S& s) -> std::int64_t& { return s.run.seed; }),
      positive("run.skin",
               "m, verlet skin: lists are rebuilt when a pair left out could touch (speed only)",
               [](S& s) -> double& { return s.run.skin; }),
      integer("run.sort_interval",
              "least steps between spatial sorts of the grains in memory (0: never; speed only)", 0,
              1e9, [](S& s) -> std::int64_t& { return s.run.sort_interval; }),
  };
}

// the paper's data treatment of the records.
std::vector<Key> report_keys() {
  using S = ScenarioSpec;
  return {
      optional_positive(
          "report.smoothing_lambda",
          "s^3, smoothing spline lambda for every curve (unset: smoothing_df, else gcv)",
          [](S& s) -> std::optional<double>& { return s.report.smoothing_lambda; }),
      // a spline of 2 degrees of freedom is the straight line: it needs more.
      make_key("report.smoothing_df", KeyKind::optional_number,
               "effective degrees of freedom of every curve's spline instead", 2, inf, true, false,
               {}, [](S& s) -> std::optional<double>& { return s.report.smoothing_df; }),
      positive("report.residual_window", "s, the residual is the mean over this final stretch",
               [](S& s) -> double& { return s.report.residual_window; }),
  };
}

}  // namespace talus::scenario
