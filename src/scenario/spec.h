#pragma once
// the validated scenario: plain structs with units and defaults (DESIGN 2). every field is a
// key of the scenario file under the dotted name in its comment; the kind's key table
// (kind_table.h) gives names and ranges, so a default lives in exactly one place: here, or in
// the kind's own sections.
#include <any>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace talus::scenario {

// which scenario kind runs it; the kind's own keys live under its sections (the flume's:
// flume, walls, sample, settling), the others (grain, contact, run, report) are shared.
inline constexpr const char* default_kind = "flume";  // of a scenario file that names none

struct KindSpec {
  std::string kind = default_kind;  // scenario.kind: "flume"
};

struct PsdSpec {  // a grading table; empty diameters: uniform in number over [d_min, d_max]
  std::string basis = "number";         // grain.psd.basis: "number" or "mass"
  std::vector<double> diameters;        // grain.psd.diameters, m, ascending
  std::vector<double> passing_percent;  // grain.psd.passing_percent, %, 0 .. 100 ascending
};

struct GrainSpec {
  std::string shape = "dyad";  // grain.shape: "dyad" (the paper's clump) or "sphere"
  std::optional<double> d50;   // grain.d50, m (unset: 0.015, or the table's D50 by mass)
  double d_min = 0.010;        // grain.d_min, m
  double d_max = 0.020;        // grain.d_max, m
  PsdSpec psd;
  double unit_weight = 26500;  // grain.unit_weight, N/m^3: gamma_s; density = gamma_s / g
  double young_modulus = 1e8;  // grain.young_modulus, Pa: k_i = E d_i
  double friction_deg = 30;    // grain.friction_deg, degree (the paper is silent)
};

struct ContactSpec {
  double restitution = 0.3;           // contact.restitution, normal
  double kt_over_kn = 2.0 / 7.0;      // contact.kt_over_kn
  std::string damping_mass = "body";  // contact.damping_mass: "body" or "member"
  std::string dashpot = "stepped";    // contact.dashpot: "stepped" or "continuous"
  std::string friction_rule = "own";  // contact.friction_rule: "own" or "min" (grain-wall angle)
};

struct RunSpec {
  double flow_time = 4.0;             // run.flow_time, s after gate removal
  double sampling_interval = 0.001;   // run.sampling_interval, s: force means and output rows
  double dt_factor = 0.3;             // run.dt_factor: C_dt (docs/convergence.md)
  std::int64_t seed = 1;              // run.seed
  double skin = 0.001;                // run.skin, m: verlet skin (speed only, not physics)
  std::int64_t sort_interval = 1000;  // run.sort_interval, least steps between sorts (speed)
};

// the paper's data treatment of the run's records (talus report's flags win over these).
struct ReportSpec {
  std::optional<double> smoothing_lambda;  // report.smoothing_lambda, s^3 (unset: df, else gcv)
  std::optional<double> smoothing_df;      // report.smoothing_df, effective degrees of freedom
  double residual_window = 0.5;            // report.residual_window, s at the end of the record
};

// the shared sections, and the kind's own as one value of the kind's type (the flume's:
// FlumeSections, src/flume/spec.h), copied with the spec. only the kind's code and its key
// table look inside; the cost is a type check where they do, never in the step.
struct ScenarioSpec {
  KindSpec scenario;
  GrainSpec grain;
  ContactSpec contact;
  RunSpec run;
  ReportSpec report;
  std::any sections;
};

constexpr double standard_gravity = 9.81;  // m/s^2, as the paper and DESIGN use
constexpr double default_d50 = 0.015;      // m, the paper's

}  // namespace talus::scenario
