#pragma once
// the validated scenario: plain structs with units and defaults (DESIGN 2). every field is a
// key of the scenario file under the dotted name in its comment; keys.cpp is the one table of
// names, ranges and defaults, so a default lives in exactly one place: here.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace talus::scenario {

// which scenario kind runs it; the kind's own keys live under its sections (the flume's:
// flume, walls, sample, settling), the others (grain, contact, run, report) are shared.
struct KindSpec {
  std::string kind = "flume";  // scenario.kind: "flume"
};

// barriers across the flume upstream of the end wall, one entry of each list per barrier; the
// end wall is the last barrier of every flume. each is a plate the flume's width wide, with
// sensor segments of flume.segment_height along its face from its foot.
struct BarriersSpec {
  std::vector<double> x;                // flume.barriers.x, m: foot of each, ascending
  std::vector<double> height;           // flume.barriers.height, m: top above the base
  std::vector<double> inclination_deg;  // flume.barriers.inclination_deg, degree (empty: all 90)
  std::vector<double> segment_count;    // flume.barriers.segment_count (empty: those that fit)
};

struct FlumeSpec {
  double length = 2.19;            // flume.length, m: base 0 <= x <= length, end wall at x = length
  double width = 0.30;             // flume.width, m
  double height = 0.35;            // flume.height, m: side, back and end walls
  double slope_deg = 40;           // flume.slope_deg, degree: g = 9.81 (sin a, 0, -cos a)
  std::int64_t segment_count = 6;  // flume.segment_count: end-wall sensor segments, 1 = bottom
  double segment_height = 0.05;    // flume.segment_height, m
  BarriersSpec barriers;
};

struct SurfaceSpec {
  double friction_deg;                  // walls.<surface>.friction_deg, degree
  std::optional<double> young_modulus;  // walls.<surface>.young_modulus, Pa (unset: walls')
};

struct WallsSpec {
  std::optional<double> young_modulus;  // walls.young_modulus, Pa (unset: 10 x grain E)
  SurfaceSpec base{25, {}};
  SurfaceSpec sides{15, {}};
  SurfaceSpec back{15, {}};
  SurfaceSpec end{21, {}};
  SurfaceSpec gate{15, {}};
  SurfaceSpec barrier{21, {}};  // the barriers upstream of the end wall
};

struct SampleSpec {
  double length = 0.44;                 // sample.length, m: L of the box behind the gate
  double height = 0.15;                 // sample.height, m: H
  double unit_weight = 13500;           // sample.unit_weight, N/m^3: gamma_t of eq. 6
  std::optional<double> gate_position;  // sample.gate_position, m (unset: sample.length)
  std::string mass_basis = "grading";   // sample.mass_basis: "grading" or "eq6"
  std::string packing;  // sample.packing: a settled_grains.csv to start the flow from ("": none)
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

struct SettlingSpec {
  double damping = 0.3;           // settling.damping: numerical damping while settling
  double speed_threshold = 0.01;  // settling.speed_threshold, m/s: fastest grain below it ends it
  double max_time = 1.0;          // settling.max_time, s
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

struct ScenarioSpec {
  KindSpec scenario;
  FlumeSpec flume;
  WallsSpec walls;
  SampleSpec sample;
  GrainSpec grain;
  ContactSpec contact;
  SettlingSpec settling;
  RunSpec run;
  ReportSpec report;
};

constexpr double standard_gravity = 9.81;  // m/s^2, as the paper and DESIGN use
constexpr double default_d50 = 0.015;      // m, the paper's

}  // namespace talus::scenario
