#include "scenario/key_rules.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenario/keys.h"
#include "scenario/sample.h"

namespace talus::scenario {
namespace {

using Found = std::optional<Contradiction>;

double gate_of(const ScenarioSpec& s) {
  return s.sample.gate_position.value_or(s.sample.length);
}
// the key that places the gate: its own, or the sample's length when it is unset.
std::string gate_key(const ScenarioSpec& s) {
  return s.sample.gate_position ? "sample.gate_position" : "sample.length";
}
std::string gate_text(const ScenarioSpec& s) {
  return fmt::format("{} = {:g} m", gate_key(s), gate_of(s));
}

// the largest grain and the key that sets it (the grading table, where there is one).
std::pair<std::string, double> largest_grain(const ScenarioSpec& s) {
  return {s.grain.psd.diameters.empty() ? "grain.d_max" : "grain.psd.diameters",
          diameter_range(s).second};
}

Found grading_range(const ScenarioSpec& s) {
  if (s.grain.d_min <= s.grain.d_max) return {};
  return Contradiction{"grain.d_min",
                       fmt::format("grain.d_min = {:g} m is larger than grain.d_max = {:g} m",
                                   s.grain.d_min, s.grain.d_max)};
}

Found grading_table(const ScenarioSpec& s) {
  const PsdSpec& psd = s.grain.psd;
  if (psd.diameters.empty() && psd.passing_percent.empty()) return {};
  if (psd.diameters.size() != psd.passing_percent.size() || psd.diameters.size() < 2)
    return Contradiction{
        "grain.psd.diameters",
        fmt::format("{} values of grain.psd.diameters for {} of grain.psd.passing_percent: give "
                    "two or more of each, as many of one as of the other",
                    psd.diameters.size(), psd.passing_percent.size())};
  for (size_t i = 1; i < psd.diameters.size(); ++i) {
    if (!(psd.diameters[i] > psd.diameters[i - 1]))
      return Contradiction{"grain.psd.diameters",
                           fmt::format("grain.psd.diameters[{}] = {:g} m after {:g} m: diameters "
                                       "must increase strictly",
                                       i, psd.diameters[i], psd.diameters[i - 1])};
    if (psd.passing_percent[i] < psd.passing_percent[i - 1])
      return Contradiction{"grain.psd.passing_percent",
                           fmt::format("grain.psd.passing_percent[{}] = {:g} % after {:g} %: "
                                       "passing percentages must not decrease",
                                       i, psd.passing_percent[i], psd.passing_percent[i - 1])};
  }
  if (psd.passing_percent.front() != 0 || psd.passing_percent.back() != 100)
    return Contradiction{"grain.psd.passing_percent",
                         fmt::format("grain.psd.passing_percent runs from {:g} % to {:g} %: the "
                                     "table must run from 0 % to 100 %",
                                     psd.passing_percent.front(), psd.passing_percent.back())};
  return {};
}

// eq. 6 counts grains of D50: a D50 outside the grading would give a sample of another weight.
Found d50_in_grading(const ScenarioSpec& s) {
  const auto [low, high] = diameter_range(s);
  const double d50 = resolved_d50(s);
  if (d50 >= low && d50 <= high) return {};
  const std::string range =
      s.grain.psd.diameters.empty()
          ? fmt::format("grain.d_min = {:g} m to grain.d_max = {:g} m", low, high)
          : fmt::format("grain.psd.diameters from {:g} m to {:g} m", low, high);
  if (s.grain.d50)
    return Contradiction{
        "grain.d50", fmt::format("grain.d50 = {:g} m lies outside the grading, {}", d50, range)};
  return Contradiction{"grain.d50",
                       fmt::format("grain.d50 is unset, so eq. 6 counts grains of {:g} m, outside "
                                   "the grading, {}: set grain.d50",
                                   d50, range)};
}

// the sample's unit weight is its grains' times (1 - porosity).
Found porosity(const ScenarioSpec& s) {
  const double n = 1 - s.sample.unit_weight / s.grain.unit_weight;
  if (n > 0 && n < 1) return {};
  return Contradiction{
      "sample.unit_weight",
      fmt::format("sample.unit_weight = {:g} N/m^3 against grain.unit_weight = {:g} N/m^3 gives a "
                  "porosity 1 - gamma_t / gamma_s = {:.3g}: it must lie in (0, 1), i.e. the "
                  "sample lighter than its grains",
                  s.sample.unit_weight, s.grain.unit_weight, n)};
}

// eq. 6's count, from the box, the unit weights and D50: at least one grain, and not so many
// that the arrays alone would need more memory than a large machine has (~1 kB a grain).
constexpr double most_grains = 1e8;
Found grain_count(const ScenarioSpec& s) {
  const double count = eq6_grains(s);
  if (count >= 0.5 && count <= most_grains) return {};
  return Contradiction{
      "sample.length",
      fmt::format("sample.length = {:g} m x sample.height = {:g} m x flume.width = {:g} m at "
                  "sample.unit_weight = {:g} N/m^3 holds {:.4g} grains of D50 = {:g} m "
                  "(grain.unit_weight = {:g} N/m^3, eq. 6): it must hold from 1 to {:g}",
                  s.sample.length, s.sample.height, s.flume.width, s.sample.unit_weight, count,
                  resolved_d50(s), s.grain.unit_weight, most_grains)};
}

Found gate_in_flume(const ScenarioSpec& s) {
  if (gate_of(s) < s.flume.length) return {};
  return Contradiction{gate_key(s),
                       fmt::format("the gate at {} is not inside the flume (flume.length = {:g} m)",
                                   gate_text(s), s.flume.length)};
}

// the sample's box, L x H, stands behind the gate: at a gate short of L it stands taller.
Found sample_under_walls(const ScenarioSpec& s) {
  const double column = s.sample.length * s.sample.height / gate_of(s);
  if (column <= s.flume.height + 1e-12) return {};
  if (!s.sample.gate_position)
    return Contradiction{"sample.height",
                         fmt::format("sample.height = {:g} m exceeds flume.height = {:g} m",
                                     s.sample.height, s.flume.height)};
  return Contradiction{
      "sample.gate_position",
      fmt::format("sample.length = {:g} m x sample.height = {:g} m behind the gate at "
                  "sample.gate_position = {:g} m stands {:.3g} m tall, above flume.height = {:g} m",
                  s.sample.length, s.sample.height, gate_of(s), column, s.flume.height)};
}

Found grains_fit(const ScenarioSpec& s) {
  const auto [key, largest] = largest_grain(s);
  const std::vector<std::pair<std::string, double>> room = {
      {gate_text(s) + " (the gate)", gate_of(s)},
      {fmt::format("flume.width = {:g} m", s.flume.width), s.flume.width},
      {fmt::format("sample.height = {:g} m", s.sample.height), s.sample.height}};
  for (const auto& [what, size] : room)
    if (largest >= size)
      return Contradiction{
          key, fmt::format("grains of {} = {:g} m do not fit in {}", key, largest, what)};
  return {};
}

Found end_wall_segments(const ScenarioSpec& s) {
  if (s.flume.segment_count * s.flume.segment_height <= s.flume.height + 1e-12) return {};
  return Contradiction{
      "flume.segment_count",
      fmt::format("flume.segment_count = {} segments of flume.segment_height = {:g} m exceed the "
                  "end wall's flume.height = {:g} m",
                  s.flume.segment_count, s.flume.segment_height, s.flume.height)};
}

Found barrier_lists(const ScenarioSpec& s) {
  const BarriersSpec& b = s.flume.barriers;
  const size_t count = b.x.size();
  const std::vector<std::tuple<const std::vector<double>*, const char*, bool>> lists = {
      {&b.height, "flume.barriers.height", false},
      {&b.inclination_deg, "flume.barriers.inclination_deg", true},
      {&b.segment_count, "flume.barriers.segment_count", true}};
  for (const auto& [list, key, optional] : lists) {
    if ((optional && list->empty()) || list->size() == count) continue;
    return Contradiction{key, fmt::format("{} values of {} for {} barriers (flume.barriers.x "
                                          "has {} values)",
                                          list->size(), key, count, count)};
  }
  return {};
}

double inclination(const ScenarioSpec& s, size_t i) {
  return s.flume.barriers.inclination_deg.empty() ? 90 : s.flume.barriers.inclination_deg[i];
}

// a barrier stands between the gate and the end wall, its foot and its top a grain clear of
// each (a leaning face reaches past its foot).
Found barrier_positions(const ScenarioSpec& s) {
  const BarriersSpec& b = s.flume.barriers;
  const double gate = gate_of(s), end = s.flume.length, d = largest_grain(s).second;
  for (size_t i = 0; i < b.x.size(); ++i) {
    const double a = inclination(s, i) * std::numbers::pi / 180;
    const double top = b.x[i] + b.height[i] / std::tan(a);
    const std::string at = fmt::format("flume.barriers.x[{}] = {:g} m", i, b.x[i]);
    for (const auto& [where, x] :
         {std::pair{std::string("its foot"), b.x[i]}, std::pair{std::string("its top"), top}}) {
      if (x > gate + d && x < end - d) continue;
      return Contradiction{
          "flume.barriers.x",
          fmt::format("{}: {} at x = {:.4g} m is not downstream of the gate ({}) and upstream of "
                      "the end wall (flume.length = {:g} m), a grain ({:g} m) clear of each",
                      at, where, x, gate_text(s), end, d)};
    }
    if (i > 0 && !(b.x[i] > b.x[i - 1]))
      return Contradiction{
          "flume.barriers.x",
          fmt::format("{} after {:g} m: positions must increase strictly", at, b.x[i - 1])};
  }
  return {};
}

Found barrier_heights(const ScenarioSpec& s) {
  const BarriersSpec& b = s.flume.barriers;
  for (size_t i = 0; i < b.x.size(); ++i)
    if (!(b.height[i] > 0) || b.height[i] > s.flume.height)
      return Contradiction{"flume.barriers.height",
                           fmt::format("flume.barriers.height[{}] = {:g} m: must be > 0 and at "
                                       "most flume.height = {:g} m",
                                       i, b.height[i], s.flume.height)};
  return {};
}

Found barrier_segments(const ScenarioSpec& s) {
  const BarriersSpec& b = s.flume.barriers;
  for (size_t i = 0; i < b.segment_count.size(); ++i) {
    if (b.segment_count[i] != std::floor(b.segment_count[i]))
      return Contradiction{"flume.barriers.segment_count",
                           fmt::format("flume.barriers.segment_count[{}] = {:g}: a whole number", i,
                                       b.segment_count[i])};
    const double face = b.height[i] / std::sin(inclination(s, i) * std::numbers::pi / 180);
    if (b.segment_count[i] * s.flume.segment_height > face + 1e-12)
      return Contradiction{
          "flume.barriers.segment_count",
          fmt::format("flume.barriers.segment_count[{}] = {:g} segments of flume.segment_height = "
                      "{:g} m exceed the face of flume.barriers.height[{}] = {:g} m ({:.4g} m "
                      "long)",
                      i, b.segment_count[i], s.flume.segment_height, i, b.height[i], face)};
  }
  return {};
}

// the flow is recorded as whole sampling intervals: a remainder would be dropped or added.
Found flow_intervals(const ScenarioSpec& s) {
  const double intervals = s.run.flow_time / s.run.sampling_interval;
  const double whole = std::round(intervals);
  if (whole >= 1 && std::abs(intervals - whole) <= 1e-6 * whole) return {};
  return Contradiction{
      "run.flow_time",
      fmt::format("run.flow_time = {:g} s is not a whole number of run.sampling_interval = {:g} s "
                  "({:.6g} intervals)",
                  s.run.flow_time, s.run.sampling_interval, intervals)};
}

// settling runs whole intervals too; one longer than the settling time would overrun it.
Found settling_intervals(const ScenarioSpec& s) {
  if (s.run.sampling_interval <= s.settling.max_time) return {};
  return Contradiction{"run.sampling_interval",
                       fmt::format("run.sampling_interval = {:g} s is longer than "
                                   "settling.max_time = {:g} s",
                                   s.run.sampling_interval, s.settling.max_time)};
}

// a window shorter than one row is a mean of the last row alone: a slip of the unit, most
// likely. one longer than the flow is not refused: the default 0.5 s would refuse every short
// trial run; the report then averages the whole flow and says how many rows it took.
Found residual_window(const ScenarioSpec& s) {
  const double w = s.report.residual_window;
  if (w >= s.run.sampling_interval) return {};
  return Contradiction{"report.residual_window",
                       fmt::format("report.residual_window = {:g} s is shorter than one row, "
                                   "run.sampling_interval = {:g} s",
                                   w, s.run.sampling_interval)};
}

Found one_smoothing(const ScenarioSpec& s) {
  if (!s.report.smoothing_lambda || !s.report.smoothing_df) return {};
  return Contradiction{"report.smoothing_df",
                       fmt::format("report.smoothing_df = {:g} and report.smoothing_lambda = {:g} "
                                   "s^3 both set: give one of them",
                                   *s.report.smoothing_df, *s.report.smoothing_lambda)};
}

std::vector<KeyRule> build_rules() {
  // the order is the order of the checks: a rule may rely on those above it (d50 on the table).
  return {
      {{"grain.d_min", "grain.d_max"}, "grain.d_min <= grain.d_max", grading_range},
      {{"grain.psd.diameters", "grain.psd.passing_percent"},
       "a grading table of two or more rows, diameters increasing, passing from 0 % to 100 %",
       grading_table},
      {{"grain.d50", "grain.d_min", "grain.d_max", "grain.psd.diameters"},
       "grain.d50 (or its unset value) inside the grading",
       d50_in_grading},
      {{"sample.unit_weight", "grain.unit_weight"},
       "a porosity 1 - sample.unit_weight / grain.unit_weight in (0, 1)",
       porosity},
      {{"sample.length", "sample.height", "flume.width", "sample.unit_weight", "grain.unit_weight",
        "grain.d50"},
       "from 1 to 1e8 grains in the sample (eq. 6)",
       grain_count},
      {{"sample.gate_position", "sample.length", "flume.length"},
       "the gate inside the flume",
       gate_in_flume},
      {{"sample.height", "sample.length", "sample.gate_position", "flume.height"},
       "the sample box, sample.length x sample.height behind the gate, no taller than flume.height",
       sample_under_walls},
      {{"grain.d_max", "grain.psd.diameters", "sample.gate_position", "flume.width",
        "sample.height"},
       "the largest grain smaller than the gate's distance, flume.width and sample.height",
       grains_fit},
      {{"flume.segment_count", "flume.segment_height", "flume.height"},
       "the end wall's segments within flume.height",
       end_wall_segments},
      {{"flume.barriers.x", "flume.barriers.height", "flume.barriers.inclination_deg",
        "flume.barriers.segment_count"},
       "one value of each barrier list per barrier",
       barrier_lists},
      {{"flume.barriers.x", "flume.barriers.height", "flume.barriers.inclination_deg",
        "sample.gate_position", "flume.length"},
       "each barrier's foot and top a grain clear of the gate and the end wall, feet increasing",
       barrier_positions},
      {{"flume.barriers.height", "flume.height"},
       "each barrier's height in (0, flume.height]",
       barrier_heights},
      {{"flume.barriers.segment_count", "flume.segment_height", "flume.barriers.height"},
       "each barrier's segments whole and within its face",
       barrier_segments},
      {{"run.flow_time", "run.sampling_interval"},
       "run.flow_time a whole number of run.sampling_interval",
       flow_intervals},
      {{"run.sampling_interval", "settling.max_time"},
       "run.sampling_interval <= settling.max_time",
       settling_intervals},
      {{"report.residual_window", "run.sampling_interval"},
       "report.residual_window >= run.sampling_interval",
       residual_window},
      {{"report.smoothing_df", "report.smoothing_lambda"},
       "at most one of report.smoothing_lambda and report.smoothing_df",
       one_smoothing},
  };
}

}  // namespace

const std::vector<KeyRule>& key_rules() {
  static const std::vector<KeyRule> rules = build_rules();
  return rules;
}

void validate(const ScenarioSpec& spec, const std::string& where) {
  for (const KeyRule& rule : key_rules())
    if (const Found found = rule.check(spec))
      throw ScenarioError(fmt::format("{}: {}: {}", where, found->key, found->what), found->key);
}

std::string key_rules_text() {
  std::string out = "\n# and between keys (checked before any work):\n";
  for (const KeyRule& rule : key_rules()) out += "#   " + rule.holds + "\n";
  return out;
}

}  // namespace talus::scenario
