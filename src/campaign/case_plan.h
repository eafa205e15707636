#pragma once
// the cases of an ensemble or a sweep: a base scenario, points (sets of key overrides, the
// product of a grid's values), and seeds per point. every case is an ordinary run folder,
// DIR/cases/<point>/seed<S> (an ensemble's one point has no name: DIR/cases/seed<S>), made
// exactly as `talus run SCENARIO --set ... --set run.seed=S` would make it.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/spec.h"

namespace talus::campaign {

// one assignment in --set syntax: a key and its value in toml.
struct Assignment {
  std::string key;
  std::string value;
  std::string text() const { return key + "=" + value; }
};

struct Point {
  std::vector<Assignment> overrides;  // in the order of the grid's keys
  std::string label;                  // "flume.slope_deg=35,sample.length=0.24"; "" alone
};

struct Case {
  std::size_t point = 0;  // index into Plan::points
  long long seed = 0;
  std::filesystem::path dir;    // relative to the sweep folder
  scenario::ScenarioSpec spec;  // resolved and validated
  std::string name() const { return dir.generic_string(); }
};

struct Plan {
  std::filesystem::path scenario;      // the base scenario file
  std::vector<std::string> overrides;  // applied to every case, before the point's
  std::vector<Point> points;
  int seeds = 1;
  long long first_seed = 0;     // the base scenario's run.seed
  std::vector<Case> cases;      // point by point, seeds inside
  nlohmann::json json() const;  // what DIR/sweep.json records
};

// one key of a grid and its values (toml text).
struct Axis {
  std::string key;
  std::vector<std::string> values;
};

// the most cases a plan may hold: a step typed a few zeros too small is refused with its count
// before anything is enumerated.
constexpr double max_plan_cases = 1e6;

// the product of the axes (in their order), `seeds` seeds a point from the scenario's run.seed
// (after `overrides`); every case resolved and validated. no axes: one point, an ensemble. a
// value given twice on one axis (as text, or as the same number), or more than max_plan_cases
// cases, throws ScenarioError naming the key and the value or the count.
Plan grid_plan(const std::filesystem::path& scenario, const std::vector<std::string>& overrides,
               const std::vector<Axis>& axes, int seeds);

// an ensemble: one point, `seeds` seeds from the scenario's run.seed.
Plan ensemble_plan(const std::filesystem::path& scenario, const std::vector<std::string>& overrides,
                   int seeds);

// a sweep file (toml):
//   scenario = "L44-H15-a40.toml"      # relative to the sweep file
//   seeds = 3
//   [set]                              # keys for every case
//   run.flow_time = 1.0
//   [grid]                             # the product of these values, in this order
//   flume.slope_deg = [30, 35, 40, 45]
//   sample.length = { from = 0.14, to = 0.44, step = 0.05 }
// `overrides` (--set) apply after [set]. every case is resolved and validated before any runs:
// errors name the file, line and key.
Plan read_sweep(const std::filesystem::path& sweep_file, const std::vector<std::string>& overrides);

// whether `file` reads as a sweep file (a top-level scenario = "..."), not a scenario; false
// for a file toml cannot read, which the scenario reader then reports.
bool is_sweep_file(const std::filesystem::path& file);

// the values of a range, `to` included when a whole number of steps away (within 1e-9 of a
// step); rounded to 12 significant digits so that 0.14 + 2 * 0.05 prints as 0.24.
std::vector<double> range_values(double from, double to, double step);

}  // namespace talus::campaign
