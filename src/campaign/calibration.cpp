#include "campaign/calibration.h"

#include <fmt/format.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "campaign/case_plan.h"
#include "campaign/sweep.h"
#include "io/python.h"
#include "runner/output_files.h"
#include "scenario/keys.h"

namespace talus::campaign {

Difference difference(const Statistics& a, const Statistics& b) {
  Difference d;
  d.mean = a.mean - b.mean;
  if (a.n < 2 || b.n < 2) {
    d.low = d.high = NAN;
    return d;
  }
  const double va = a.sd * a.sd / static_cast<double>(a.n);
  const double vb = b.sd * b.sd / static_cast<double>(b.n);
  const double se = std::sqrt(va + vb);
  if (se == 0) {
    d.low = d.high = d.mean;
    return d;
  }
  const double dof =
      (va + vb) * (va + vb) /
      (va * va / static_cast<double>(a.n - 1) + vb * vb / static_cast<double>(b.n - 1));
  const double t = t95(dof);
  d.low = d.mean - t * se;
  d.high = d.mean + t * se;
  return d;
}

CalibrationResult calibrate(const CalibrationOptions& o, const MpiWorld* world) {
  if (!scenario::find_key(o.key))
    throw scenario::ScenarioError(fmt::format("--param {}: unknown key (did you mean '{}'?)", o.key,
                                              scenario::nearest_key(o.key)),
                                  o.key);
  // every case's scenario is checked before anything runs or is written.
  const Plan plan = grid_plan(o.scenario, o.overrides, {{o.key, o.values}}, o.seeds);
  SweepOptions sweep;
  sweep.out = o.out;
  sweep.force = o.force;
  sweep.pool.jobs = o.jobs;
  sweep.pool.threads = o.threads;
  sweep.pool.log = o.log;
  SweepResult run = run_sweep(plan, sweep, world);
  CalibrationResult result;
  result.exit_code = run.exit_code;
  if (run.tables.empty()) return result;  // a rank other than 0, or the folder was refused

  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    const PointTable& t = run.tables[p];
    CalibrationValue v;
    v.value = o.values[p];
    for (std::size_t k = 0; k < t.metrics.size(); ++k)
      if (t.metrics[k].name == o.metric) v.metric = t.values[k];
    if (!t.cases.empty() && v.metric.empty())
      throw scenario::ScenarioError(
          fmt::format("--target {}: the runs' summary.json has no number under that name (e.g. "
                      "flow_state.thickness_m, curves.F_total.peak)",
                      o.metric),
          "--target");
    v.stats = describe(v.metric);
    result.values.push_back(std::move(v));
  }
  double best_gap = INFINITY;
  std::size_t best = 0;
  for (std::size_t p = 0; p < result.values.size(); ++p) {
    const double gap = std::abs(result.values[p].stats.mean - o.target);
    if (gap < best_gap) best_gap = gap, best = p;
  }
  result.best = result.values.empty() ? "" : result.values[best].value;
  for (std::size_t p = 0; p < result.values.size(); ++p) {
    CalibrationValue& v = result.values[p];
    v.against_best = difference(v.stats, result.values[best].stats);
    v.target_inside = v.stats.n > 1 && std::abs(v.stats.mean - o.target) <= v.stats.ci95_half;
    if (p != best && !v.against_best.distinguishable() && !std::isnan(v.against_best.low))
      result.not_distinguishable.push_back(v.value);
  }

  std::string table = fmt::format("{},seed,{}\n", o.key, o.metric);
  nlohmann::json values = nlohmann::json::array();
  auto number = [](double x) { return std::isnan(x) ? nlohmann::json() : nlohmann::json(x); };
  for (std::size_t p = 0; p < result.values.size(); ++p) {
    const CalibrationValue& v = result.values[p];
    for (std::size_t s = 0; s < v.metric.size(); ++s)
      table += fmt::format("{},{},{:.9g}\n", v.value, plan.first_seed + static_cast<long long>(s),
                           v.metric[s]);
    values.push_back(
        {{"value", v.value},
         {"n", v.stats.n},
         {"mean", number(v.stats.mean)},
         {"ci95",
          {number(v.stats.mean - v.stats.ci95_half), number(v.stats.mean + v.stats.ci95_half)}},
         {"sd", number(v.stats.sd)},
         {"minus_best", {number(v.against_best.low), number(v.against_best.high)}},
         {"target_inside", v.target_inside}});
  }
  std::vector<double> means;
  for (const CalibrationValue& v : result.values) means.push_back(v.stats.mean);
  const nlohmann::json summary = {{"key", o.key},
                                  {"values", o.values},
                                  {"metric", o.metric},
                                  {"target", o.target},
                                  {"seeds", o.seeds},
                                  {"mean", means},
                                  {"per_value", values},
                                  {"best", result.best},
                                  {"not_distinguishable_from_best", result.not_distinguishable},
                                  {"interval", "95 % of the mean (student t); differences: welch"}};
  runner::write_file(o.out / "calibration.csv", table);
  runner::write_file(o.out / "calibration.json", summary.dump(2) + "\n");
  try {
    io::run_python(io::find_python(), io::share_dir() / "tools" / "plot_calibration.py",
                   {(o.out / "calibration.json").string(), (o.out / "calibration.csv").string(),
                    (o.out / "calibration.png").string()});
  } catch (const io::PythonError& e) {
    if (o.log) *o.log << "talus: calibration plot not drawn: " << e.what() << "\n";
  }
  if (o.log) {
    for (const CalibrationValue& v : result.values)
      *o.log << fmt::format("  {} = {}: {} = {:.4g} ± {:.2g} ({} seeds){}\n", o.key, v.value,
                            o.metric, v.stats.mean, v.stats.n > 1 ? v.stats.ci95_half : NAN,
                            v.stats.n, v.target_inside ? ", the target inside" : "");
    *o.log << fmt::format("  closest to {} = {:g}: {} = {}", o.metric, o.target, o.key,
                          result.best);
    if (!result.not_distinguishable.empty()) {
      std::string others;
      for (const std::string& v : result.not_distinguishable)
        others += (others.empty() ? "" : ", ") + v;
      *o.log << fmt::format("; not distinguishable from it at {} seeds: {}", o.seeds, others);
    } else if (o.seeds < 2) {
      *o.log << " (one seed: no interval; give --seeds N to compare on means)";
    }
    *o.log << "\n";
  }
  return result;
}

}  // namespace talus::campaign
