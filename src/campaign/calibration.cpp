#include "campaign/calibration.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign/misfit.h"
#include "flume/paper_comparison.h"
#include "io/python.h"
#include "io/quote.h"
#include "io/share_dir.h"
#include "kinds/kinds.h"
#include "runner/output_files.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace talus::campaign {
namespace {

using nlohmann::ordered_json;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

ordered_json number(double x) {
  return std::isnan(x) ? ordered_json() : ordered_json(x);
}

// a csv cell: empty for NaN, else nine significant digits.
std::string cell(double x) {
  return std::isnan(x) ? "" : fmt::format("{:.9g}", x);
}

// the summary's names for the paper's rows (flume/paper_comparison.h): "peak.F1" ->
// "curves.F1.peak"; the flow as the pooled reading.
std::optional<std::string> metric_of_row(const std::string& key) {
  if (key == "flow.thickness") return "flow_state.pooled.thickness_m";
  if (key == "flow.velocity") return "flow_state.pooled.velocity_mps";
  for (const char* quantity : {"peak", "residual"}) {
    const std::string prefix = std::string(quantity) + ".";
    if (key.rfind(prefix, 0) == 0) return "curves." + key.substr(prefix.size()) + "." + quantity;
  }
  return std::nullopt;  // lags
}

}  // namespace

Plan calibration_plan(const std::filesystem::path& source, const std::vector<std::string>& params,
                      const std::vector<std::string>& values,
                      const std::vector<std::string>& overrides, int seeds) {
  using scenario::ScenarioError;
  if (is_sweep_file(source)) {
    if (!params.empty() || !values.empty())
      throw ScenarioError(
          "a sweep file's [grid] is the grid: --param and --values are for a "
          "scenario file",
          "--param");
    if (seeds > 0)
      throw ScenarioError("a sweep file sets its own seeds: --seeds is for a scenario file",
                          "--seeds");
    return read_sweep(source, overrides);
  }
  if (params.empty())
    throw ScenarioError("no --param: give --param KEY=V1,V2,... (once a key)", "--param");
  std::vector<Axis> axes;
  if (!values.empty()) {
    if (params.size() != 1 || params.front().find('=') != std::string::npos)
      throw ScenarioError("--values goes with a single --param KEY; else --param KEY=V1,V2,...",
                          "--values");
    axes.push_back({params.front(), values});
  } else {
    for (const std::string& text : params) {
      const std::size_t eq = text.find('=');
      if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw ScenarioError(fmt::format("--param {}: expected KEY=V1,V2,...", io::quoted(text)),
                            "--param");
      Axis axis{text.substr(0, eq), {}};
      for (std::size_t start = eq + 1; start <= text.size();) {
        const std::size_t comma = std::min(text.find(',', start), text.size());
        axis.values.push_back(text.substr(start, comma - start));
        start = comma + 1;
      }
      for (const Axis& other : axes)
        if (other.key == axis.key)
          throw ScenarioError(
              fmt::format("--param {}: the key is in the grid already", io::quoted(text)),
              axis.key);
      axes.push_back(std::move(axis));
    }
  }
  const std::string kind = scenario::scenario_kind_of(source, overrides);
  for (const Axis& axis : axes)
    if (!scenario::find_key(axis.key, kind))
      throw ScenarioError(fmt::format("--param {}: unknown key (did you mean '{}'?)",
                                      io::quoted(axis.key), scenario::nearest_key(axis.key, kind)),
                          axis.key);
  return grid_plan(source, overrides, axes, seeds > 0 ? seeds : 1);
}

Target parse_target(const std::string& text) {
  const std::size_t eq = text.find('=');
  const auto bad = [&](const char* why) {
    return scenario::ScenarioError(fmt::format("--target {}: {}", io::quoted(text), why),
                                   "--target");
  };
  if (eq == std::string::npos || eq == 0) throw bad("expected METRIC=VALUE");
  Target t{text.substr(0, eq), 0, "--target"};
  std::size_t used = 0;
  try {
    t.value = std::stod(text.substr(eq + 1), &used);
  } catch (const std::exception&) {
    throw bad("VALUE is not a number");
  }
  if (used != text.size() - eq - 1 || !std::isfinite(t.value)) throw bad("VALUE is not a number");
  return t;
}

std::vector<Target> paper_targets(const nlohmann::json& paper, const std::string& test) {
  const flume::PaperComparison c = flume::compare_with_paper(paper, test, {});
  std::vector<Target> out;
  if (!c.in_paper) return out;
  for (const flume::ComparisonRow& row : c.rows)
    if (row.model)
      if (const auto metric = metric_of_row(row.key))
        out.push_back({*metric, *row.model, "paper model: " + row.label});
  return out;
}

std::vector<std::string> run_metrics(const scenario::ScenarioSpec& spec) {
  // the curves are the columns of the kind's wall_forces.csv, as the report reads them.
  ordered_json summary = {{"curves", ordered_json::object()}};
  for (const auto& [name, header] : kinds::make_kind(spec)->part_files()) {
    if (name != "wall_forces.csv") continue;
    for (std::size_t start = 0; start <= header.size();) {
      const std::size_t comma = std::min(header.find(',', start), header.size());
      const std::string column = header.substr(start, comma - start);
      if (column != "t") summary["curves"][column] = ordered_json::object();
      start = comma + 1;
    }
  }
  std::vector<std::string> names;
  for (const Metric& m : metrics_of(summary)) names.push_back(m.name);
  return names;
}

void check_targets(const std::vector<Target>& targets, const std::vector<std::string>& metrics) {
  if (targets.empty())
    throw scenario::ScenarioError("no target: give --target METRIC=VALUE or --targets FILE",
                                  "--target");
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const Target& t = targets[i];
    if (std::find(metrics.begin(), metrics.end(), t.metric) == metrics.end())
      throw scenario::ScenarioError(
          fmt::format("{} {}: no run writes that metric into summary.json (did you mean '{}'?)",
                      t.source, io::quoted(t.metric), scenario::nearest_name(t.metric, metrics)),
          t.metric);
    for (std::size_t j = 0; j < i; ++j)
      if (targets[j].metric == t.metric)
        throw scenario::ScenarioError(fmt::format("{} {}: that metric has a target already ({})",
                                                  t.source, t.metric, targets[j].source),
                                      t.metric);
  }
}

CalibrationResult fit_points(const Plan& plan, const std::vector<PointTable>& tables,
                             const std::vector<Target>& targets, SpreadKind spread, int draws) {
  CalibrationResult result;
  // each point's statistics of each target, then the spreads they give.
  std::vector<std::vector<Statistics>> stats(plan.points.size());
  for (std::size_t p = 0; p < plan.points.size(); ++p)
    for (const Target& t : targets) {
      Statistics s = describe({});
      for (std::size_t k = 0; k < tables[p].metrics.size(); ++k)
        if (tables[p].metrics[k].name == t.metric) s = tables[p].stats[k];
      stats[p].push_back(s);
    }
  std::vector<Spread> pooled;
  for (std::size_t m = 0; m < targets.size(); ++m) {
    std::vector<Statistics> column;
    for (const auto& point : stats) column.push_back(point[m]);
    pooled.push_back(pooled_spread(column));
  }
  std::vector<double> values;
  for (const Target& t : targets) values.push_back(t.value);
  std::vector<std::vector<double>> drawn;
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    CalibrationPoint point;
    point.label = plan.points[p].label;
    point.params = plan.points[p].overrides;
    point.seeds = tables[p].cases.size();
    std::vector<Spread> spreads;
    std::vector<double> z;
    for (std::size_t m = 0; m < targets.size(); ++m) {
      const Statistics& s = stats[p][m];
      // a point of one seed has no spread of its own, nor a share of the pooled one: it is
      // not ranked.
      if (spread == SpreadKind::own)
        spreads.push_back(own_spread(s));
      else
        spreads.push_back(s.n >= 2 ? pooled[m] : Spread{nan, 0});
      z.push_back(z_score(s.mean, spreads.back(), targets[m].value));
      point.fits.push_back({targets[m].metric, targets[m].value, s, spreads.back().sd, z.back()});
    }
    point.misfit = misfit(z);
    // each point its own stream: its draws do not depend on the other points.
    drawn.push_back(misfit_draws(stats[p], spreads, values, draws, 0x7a1u + p));
    result.points.push_back(std::move(point));
  }
  for (std::size_t p = 0; p < result.points.size(); ++p)
    if (!std::isnan(result.points[p].misfit)) result.ranking.push_back(p);
  // ties keep the plan's order.
  std::stable_sort(result.ranking.begin(), result.ranking.end(), [&](std::size_t a, std::size_t b) {
    return result.points[a].misfit < result.points[b].misfit;
  });
  for (std::size_t r = 0; r < result.ranking.size(); ++r)
    result.points[result.ranking[r]].rank = r + 1;
  if (result.ranking.empty()) return result;
  const std::size_t best = result.ranking.front();
  result.best = best;
  for (std::size_t p = 0; p < result.points.size(); ++p) {
    CalibrationPoint& point = result.points[p];
    point.share_not_worse = share_not_worse(drawn[p], drawn[best]);
    point.in_best_set = p == best || point.share_not_worse >= best_set_share;
  }
  return result;
}

namespace {

std::string calibration_csv(const CalibrationResult& r, const std::vector<Target>& targets) {
  std::string csv;
  if (r.points.empty()) return csv;
  for (const Assignment& a : r.points.front().params) csv += a.key + ",";
  csv += "seeds,misfit,rank,in_best_set,share_not_worse";
  for (const Target& t : targets)
    csv += fmt::format(",{0}.mean,{0}.sd,{0}.ci95_half,{0}.spread,{0}.z", t.metric);
  csv += "\n";
  for (const CalibrationPoint& p : r.points) {
    for (const Assignment& a : p.params) csv += a.value + ",";
    csv += fmt::format("{},{},{},{},{}", p.seeds, cell(p.misfit), p.rank, p.in_best_set ? 1 : 0,
                       cell(p.share_not_worse));
    for (const MetricFit& f : p.fits)
      csv += fmt::format(",{},{},{},{},{}", cell(f.stats.mean), cell(f.stats.sd),
                         cell(f.stats.ci95_half), cell(f.spread), cell(f.z));
    csv += "\n";
  }
  return csv;
}

ordered_json point_json(const CalibrationPoint& p) {
  ordered_json params = ordered_json::object(), metrics = ordered_json::object();
  for (const Assignment& a : p.params) params[a.key] = a.value;
  for (const MetricFit& f : p.fits)
    metrics[f.metric] = {
        {"target", f.target},
        {"n", f.stats.n},
        {"mean", number(f.stats.mean)},
        {"sd", number(f.stats.sd)},
        {"ci95",
         {number(f.stats.mean - f.stats.ci95_half), number(f.stats.mean + f.stats.ci95_half)}},
        {"spread", number(f.spread)},
        {"z", number(f.z)}};
  return {{"label", p.label},
          {"params", params},
          {"seeds", p.seeds},
          {"misfit", number(p.misfit)},
          {"rank", p.rank},
          {"in_best_set", p.in_best_set},
          {"share_not_worse", number(p.share_not_worse)},
          {"metrics", metrics}};
}

ordered_json calibration_json(const CalibrationOptions& o, const CalibrationResult& r) {
  ordered_json keys = ordered_json::array(), targets = ordered_json::array();
  if (!r.points.empty())
    for (const Assignment& a : r.points.front().params) keys.push_back(a.key);
  for (const Target& t : o.targets)
    targets.push_back({{"metric", t.metric}, {"value", t.value}, {"source", t.source}});
  ordered_json points = ordered_json::array(), best_set = ordered_json::array();
  for (const CalibrationPoint& p : r.points) {
    points.push_back(point_json(p));
    if (p.in_best_set) best_set.push_back(p.label);
  }
  return {{"params", keys},
          {"targets", targets},
          {"seeds", o.plan.seeds},
          {"spread", o.spread == SpreadKind::pooled ? "pooled" : "own"},
          {"misfit",
           o.spread == SpreadKind::pooled
               ? "the mean over the targets of z^2, z = (mean - target) / sd, sd the spread of "
                 "single runs pooled over every point's seeds: each target is one run of the "
                 "paper's"
               : "the mean over the targets of z^2, z = (mean - target) / sd, sd the spread of "
                 "the point's own seeds (n - 1): each target is one run of the paper's"},
          {"best_set",
           fmt::format("the best point and those at or below its misfit in at least {:g} % of {} "
                       "paired draws, each metric's mean drawn as mean + sd / sqrt(n) t, t of "
                       "the spread's degrees of freedom, the metrics independently",
                       100 * best_set_share, o.draws)},
          {"best", r.best ? ordered_json(r.points[*r.best].label) : ordered_json()},
          {"best_set_points", best_set},
          {"ranking",
           [&] {
             ordered_json a = ordered_json::array();
             for (std::size_t p : r.ranking) a.push_back(r.points[p].label);
             return a;
           }()},
          {"points", points}};
}

void log_result(std::ostream& log, const CalibrationResult& r) {
  if (!r.best) {
    log << "  no point ranked: each needs two seeds or more with a spread in every target\n";
    return;
  }
  log << "  rank  misfit  point\n";
  for (std::size_t k = 0; k < r.ranking.size() && k < 10; ++k) {
    const CalibrationPoint& p = r.points[r.ranking[k]];
    log << fmt::format("  {:4}  {:6.3g}  {}{}\n", p.rank, p.misfit, p.label,
                       p.in_best_set ? "  (best set)" : "");
  }
  std::size_t in_set = 0;
  for (const CalibrationPoint& p : r.points) in_set += p.in_best_set;
  const CalibrationPoint& best = r.points[*r.best];
  log << fmt::format("  best: {} (misfit {:.3g}); {} point(s) the seeds cannot tell from it\n",
                     best.label, best.misfit, in_set - 1);
  for (const MetricFit& f : best.fits)
    log << fmt::format("    {}: {:.4g} ± {:.2g} against {:.4g} (z {:+.2f})\n", f.metric,
                       f.stats.mean, f.stats.ci95_half, f.target, f.z);
}

}  // namespace

CalibrationResult calibrate(const CalibrationOptions& o, const MpiWorld* world) {
  // the targets are checked before anything runs or is written.
  if (!o.plan.cases.empty()) check_targets(o.targets, run_metrics(o.plan.cases.front().spec));
  SweepResult run = run_sweep(o.plan, o.sweep, world);
  CalibrationResult result;
  if (run.tables.empty()) {  // a rank other than 0, or the folder was refused
    result.exit_code = run.exit_code;
    return result;
  }
  result = fit_points(o.plan, run.tables, o.targets, o.spread, o.draws);
  result.exit_code = run.exit_code;
  const std::filesystem::path& out = o.sweep.out;
  runner::write_file(out / "calibration.csv", calibration_csv(result, o.targets));
  runner::write_file(out / "calibration.json", calibration_json(o, result).dump(2) + "\n");
  std::ostream* log = o.sweep.pool.log;
  try {
    std::filesystem::create_directories(out / "figures");
    io::run_python(io::find_python(), io::share_dir().scripts / "plot_calibration.py",
                   {(out / "calibration.json").string(), (out / "figures").string()});
  } catch (const std::exception& e) {
    if (log) *log << "talus: calibration figures not drawn: " << e.what() << "\n";
  }
  if (log) log_result(*log, result);
  return result;
}

}  // namespace talus::campaign
