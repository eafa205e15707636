#include "flume/key_rules.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flume/net_rules.h"
#include "flume/obstacle_rules.h"
#include "flume/sample.h"
#include "flume/spec.h"

namespace talus::flume {
namespace {

using scenario::Contradiction;
using scenario::KeyRule;
using scenario::PsdSpec;
using scenario::ScenarioSpec;
using Found = std::optional<Contradiction>;

double gate_of(const ScenarioSpec& s) {
  return sections(s).sample.gate_position.value_or(sections(s).sample.length);
}
// the key that places the gate: its own, or the sample's length when it is unset.
std::string gate_key(const ScenarioSpec& s) {
  return sections(s).sample.gate_position ? "sample.gate_position" : "sample.length";
}
std::string gate_text(const ScenarioSpec& s) {
  return fmt::format("{} = {:g} m", gate_key(s), gate_of(s));
}

// the largest grain and the key that sets it (the grading table, where there is one).
std::pair<std::string, double> largest_grain(const ScenarioSpec& s) {
  return {s.grain.psd.diameters.empty() ? "grain.d_max" : "grain.psd.diameters",
          diameter_range(s).second};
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
  const double n = 1 - sections(s).sample.unit_weight / s.grain.unit_weight;
  if (n > 0 && n < 1) return {};
  return Contradiction{
      "sample.unit_weight",
      fmt::format("sample.unit_weight = {:g} N/m^3 against grain.unit_weight = {:g} N/m^3 gives a "
                  "porosity 1 - gamma_t / gamma_s = {:.3g}: it must lie in (0, 1), i.e. the "
                  "sample lighter than its grains",
                  sections(s).sample.unit_weight, s.grain.unit_weight, n)};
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
                  sections(s).sample.length, sections(s).sample.height, sections(s).flume.width,
                  sections(s).sample.unit_weight, count, resolved_d50(s), s.grain.unit_weight,
                  most_grains)};
}

Found gate_in_flume(const ScenarioSpec& s) {
  if (gate_of(s) < sections(s).flume.length) return {};
  return Contradiction{gate_key(s),
                       fmt::format("the gate at {} is not inside the flume (flume.length = {:g} m)",
                                   gate_text(s), sections(s).flume.length)};
}

// the sample's box, L x H, stands behind the gate: at a gate short of L it stands taller.
Found sample_under_walls(const ScenarioSpec& s) {
  const double column = sections(s).sample.length * sections(s).sample.height / gate_of(s);
  if (column <= sections(s).flume.height + 1e-12) return {};
  if (!sections(s).sample.gate_position)
    return Contradiction{"sample.height",
                         fmt::format("sample.height = {:g} m exceeds flume.height = {:g} m",
                                     sections(s).sample.height, sections(s).flume.height)};
  return Contradiction{
      "sample.gate_position",
      fmt::format("sample.length = {:g} m x sample.height = {:g} m behind the gate at "
                  "sample.gate_position = {:g} m stands {:.3g} m tall, above flume.height = {:g} m",
                  sections(s).sample.length, sections(s).sample.height, gate_of(s), column,
                  sections(s).flume.height)};
}

Found grains_fit(const ScenarioSpec& s) {
  const auto [key, largest] = largest_grain(s);
  const std::vector<std::pair<std::string, double>> room = {
      {gate_text(s) + " (the gate)", gate_of(s)},
      {fmt::format("flume.width = {:g} m", sections(s).flume.width), sections(s).flume.width},
      {fmt::format("sample.height = {:g} m", sections(s).sample.height),
       sections(s).sample.height}};
  for (const auto& [what, size] : room)
    if (largest >= size)
      return Contradiction{
          key, fmt::format("grains of {} = {:g} m do not fit in {}", key, largest, what)};
  return {};
}

Found end_wall_segments(const ScenarioSpec& s) {
  if (sections(s).flume.segment_count * sections(s).flume.segment_height <=
      sections(s).flume.height + 1e-12)
    return {};
  return Contradiction{
      "flume.segment_count",
      fmt::format("flume.segment_count = {} segments of flume.segment_height = {:g} m exceed the "
                  "end wall's flume.height = {:g} m",
                  sections(s).flume.segment_count, sections(s).flume.segment_height,
                  sections(s).flume.height)};
}

Found barrier_lists(const ScenarioSpec& s) {
  const BarriersSpec& b = sections(s).flume.barriers;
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
  return sections(s).flume.barriers.inclination_deg.empty()
             ? 90
             : sections(s).flume.barriers.inclination_deg[i];
}

// a barrier stands between the gate and the end wall, its foot and its top a grain clear of
// each (a leaning face reaches past its foot).
Found barrier_positions(const ScenarioSpec& s) {
  const BarriersSpec& b = sections(s).flume.barriers;
  const double gate = gate_of(s), end = sections(s).flume.length, d = largest_grain(s).second;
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
  const BarriersSpec& b = sections(s).flume.barriers;
  for (size_t i = 0; i < b.x.size(); ++i)
    if (!(b.height[i] > 0) || b.height[i] > sections(s).flume.height)
      return Contradiction{"flume.barriers.height",
                           fmt::format("flume.barriers.height[{}] = {:g} m: must be > 0 and at "
                                       "most flume.height = {:g} m",
                                       i, b.height[i], sections(s).flume.height)};
  return {};
}

Found barrier_segments(const ScenarioSpec& s) {
  const BarriersSpec& b = sections(s).flume.barriers;
  for (size_t i = 0; i < b.segment_count.size(); ++i) {
    if (b.segment_count[i] != std::floor(b.segment_count[i]))
      return Contradiction{"flume.barriers.segment_count",
                           fmt::format("flume.barriers.segment_count[{}] = {:g}: a whole number", i,
                                       b.segment_count[i])};
    const double face = b.height[i] / std::sin(inclination(s, i) * std::numbers::pi / 180);
    if (b.segment_count[i] * sections(s).flume.segment_height > face + 1e-12)
      return Contradiction{
          "flume.barriers.segment_count",
          fmt::format("flume.barriers.segment_count[{}] = {:g} segments of flume.segment_height = "
                      "{:g} m exceed the face of flume.barriers.height[{}] = {:g} m ({:.4g} m "
                      "long)",
                      i, b.segment_count[i], sections(s).flume.segment_height, i, b.height[i],
                      face)};
  }
  return {};
}

// settling runs whole intervals too; one longer than the settling time would overrun it.
Found settling_intervals(const ScenarioSpec& s) {
  if (s.run.sampling_interval <= sections(s).settling.max_time) return {};
  return Contradiction{"run.sampling_interval",
                       fmt::format("run.sampling_interval = {:g} s is longer than "
                                   "settling.max_time = {:g} s",
                                   s.run.sampling_interval, sections(s).settling.max_time)};
}

std::vector<KeyRule> own_rules() {
  return {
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
  };
}

void append(std::vector<KeyRule>& to, std::vector<KeyRule> rules) {
  for (KeyRule& r : rules) to.push_back(std::move(r));
}

}  // namespace

std::vector<KeyRule> key_rules() {
  // the order is the order of the checks: a rule may rely on those above it (d50 on the
  // grading table); the shared blocks sit where they did when the table was one.
  std::vector<KeyRule> rules = scenario::grain_rules();
  append(rules, own_rules());
  append(rules, obstacle_rules());
  append(rules, net_rules());
  append(rules, scenario::run_rules());
  append(rules, {
                    {{"run.sampling_interval", "settling.max_time"},
                     "run.sampling_interval <= settling.max_time",
                     settling_intervals},
                });
  append(rules, scenario::report_rules());
  return rules;
}

}  // namespace talus::flume
