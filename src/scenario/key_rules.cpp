#include "scenario/key_rules.h"

#include <fmt/format.h>

#include <cmath>

#include "scenario/keys.h"
#include "scenario/kind_table.h"

namespace talus::scenario {
namespace {

using Found = std::optional<Contradiction>;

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

}  // namespace

std::vector<KeyRule> grain_rules() {
  return {
      {{"grain.d_min", "grain.d_max"}, "grain.d_min <= grain.d_max", grading_range},
      {{"grain.psd.diameters", "grain.psd.passing_percent"},
       "a grading table of two or more rows, diameters increasing, passing from 0 % to 100 %",
       grading_table},
  };
}

std::vector<KeyRule> run_rules() {
  return {
      {{"run.flow_time", "run.sampling_interval"},
       "run.flow_time a whole number of run.sampling_interval",
       flow_intervals},
  };
}

std::vector<KeyRule> report_rules() {
  return {
      {{"report.residual_window", "run.sampling_interval"},
       "report.residual_window >= run.sampling_interval",
       residual_window},
      {{"report.smoothing_df", "report.smoothing_lambda"},
       "at most one of report.smoothing_lambda and report.smoothing_df",
       one_smoothing},
  };
}

const std::vector<KeyRule>& key_rules(std::string_view kind) {
  return kind_table(kind).rules;
}

void validate(const ScenarioSpec& spec, const std::string& where) {
  for (const KeyRule& rule : key_rules(spec.scenario.kind))
    if (const Found found = rule.check(spec))
      throw ScenarioError(fmt::format("{}: {}: {}", where, found->key, found->what), found->key);
}

std::string key_rules_text(std::string_view kind) {
  std::string out = "\n# and between keys (checked before any work):\n";
  for (const KeyRule& rule : key_rules(kind)) out += "#   " + rule.holds + "\n";
  return out;
}

}  // namespace talus::scenario
