#include "campaign/ensemble_tables.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

#include "io/atomic_write.h"
#include "io/csv_table.h"
#include "io/python.h"
#include "io/share_dir.h"
#include "scenario/keys.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double design_gravity = 9.81;  // m/s^2, the flume's g

ordered_json read_summary(const fs::path& file) {
  std::ifstream in(file);
  if (!in) throw io::InputError(fmt::format("{}: cannot read it", file.string()));
  try {
    return ordered_json::parse(in);
  } catch (const ordered_json::exception& e) {
    throw io::InputError(fmt::format("{}: {}", file.string(), e.what()));
  }
}

// 9 significant digits: the same text from the same doubles, and enough to compare runs.
std::string number(double x) {
  return std::isnan(x) ? "" : fmt::format("{:.9g}", x);
}

ordered_json json_number(double x) {
  return std::isnan(x) ? ordered_json() : ordered_json(x);
}

std::string file_stem(const PointTable& t) {
  return t.label.empty() ? "ensemble" : t.label;
}

// the mean smoothed curves of a point with the 95 % interval of the mean at every row; empty
// when the cases' records do not line up (then the point has no curve file).
std::string mean_curves(const fs::path& root, const PointTable& t, std::string& why_not) {
  std::vector<io::CsvTable> runs;
  for (const std::string& name : t.cases) {
    // a case kept as a record (its json files alone) counts in the statistics, not here.
    std::error_code ec;
    if (!fs::exists(root / name / "smoothed.csv", ec))
      return why_not = fmt::format("{}: no smoothed.csv", name), "";
    runs.push_back(io::read_csv(root / name / "smoothed.csv"));
  }
  if (runs.empty()) return why_not = "no finished case", "";
  const io::CsvTable& first = runs.front();
  for (const io::CsvTable& r : runs)
    if (r.names() != first.names() || r.rows() != first.rows() ||
        r.column("t") != first.column("t"))
      return why_not = fmt::format("{} and {} have different rows", first.source().string(),
                                   r.source().string()),
             "";
  std::string text = "t";
  std::vector<std::string> curves;
  for (const std::string& n : first.names())
    if (n != "t") curves.push_back(n), text += fmt::format(",{0}_mean,{0}_low,{0}_high", n);
  text += "\n";
  const std::vector<double>& time = first.column("t");
  for (std::size_t row = 0; row < first.rows(); ++row) {
    text += number(time[row]);
    for (const std::string& c : curves) {
      std::vector<double> x;
      for (const io::CsvTable& r : runs) x.push_back(r.column(c)[row]);
      const Statistics s = describe(x);
      const double half = s.n < 2 ? 0 : s.ci95_half;
      text += "," + number(s.mean) + "," + number(s.mean - half) + "," + number(s.mean + half);
    }
    text += "\n";
  }
  return text;
}

}  // namespace

std::vector<Metric> metrics_of(const ordered_json& summary) {
  std::vector<Metric> m;
  if (summary.contains("curves"))
    for (const auto& [curve, fields] : summary.at("curves").items()) {
      const std::string unit = fields.value("unit", "");
      m.push_back({"curves." + curve + ".peak", unit});
      m.push_back({"curves." + curve + ".peak_time_s", "s"});
      m.push_back({"curves." + curve + ".first_load_time_s", "s"});
      m.push_back({"curves." + curve + ".residual", unit});
    }
  // the paper's lags: each curve's time of peak after the total's, per run (its time origin is
  // not the gate release, so the paper compares lags, not times).
  if (summary.contains("curves") && summary.at("curves").contains("F_total"))
    for (const auto& [curve, fields] : summary.at("curves").items())
      if (curve != "F_total") m.push_back({"curves." + curve + ".peak_lag_ms", "ms"});
  m.push_back({"impulse_N_s_per_m", "N*s/m"});
  m.push_back({"flow_state.thickness_m", "m"});
  m.push_back({"flow_state.velocity_mps", "m/s"});
  m.push_back({"flow_state.froude", "-"});
  m.push_back({"flow_state.pooled.thickness_m", "m"});
  m.push_back({"flow_state.pooled.velocity_mps", "m/s"});
  m.push_back({"flow_state.pooled.froude", "-"});
  m.push_back({"flow_state.pooled.density_kg_m3", "kg/m^3"});
  m.push_back({"flow_state.incoming.time_s", "s"});
  m.push_back({"flow_state.incoming.thickness_m", "m"});
  m.push_back({"flow_state.incoming.velocity_mps", "m/s"});
  m.push_back({"flow_state.incoming.froude", "-"});
  m.push_back({"flow_state.incoming.density_kg_m3", "kg/m^3"});
  // the wall design formulas per unit width, solved for their coefficient from each run's
  // F_total peak and its incoming flow: hydrodynamic F = alpha_d rho v^2 h, hydrostatic
  // F = k rho g h^2 / 2.
  m.push_back({"design.alpha_d", "-"});
  m.push_back({"design.k_hydrostatic", "-"});
  // a net's: its anchors' load, deflection, the mass past it, its wires.
  if (summary.contains("net")) {
    for (const char* c : {"anchor_force", "anchor_force_x", "grain_load"}) {
      m.push_back({std::string("net.") + c + ".peak", "N"});
      m.push_back({std::string("net.") + c + ".peak_time_s", "s"});
      m.push_back({std::string("net.") + c + ".residual", "N"});
    }
    m.push_back({"net.deflection_peak_m", "m"});
    m.push_back({"net.deflection_final_m", "m"});
    m.push_back({"net.mass_past_kg", "kg"});
    m.push_back({"net.wire_plastic_J", "J"});
    m.push_back({"net.broken_wires", "-"});
  }
  return m;
}

double metric_value(const ordered_json& summary, const std::string& name) {
  if (name == "design.alpha_d" || name == "design.k_hydrostatic") {
    const double f = metric_value(summary, "curves.F_total.peak");
    const double h = metric_value(summary, "flow_state.incoming.thickness_m");
    const double v = metric_value(summary, "flow_state.incoming.velocity_mps");
    const double rho = metric_value(summary, "flow_state.incoming.density_kg_m3");
    return name == "design.alpha_d" ? f / (rho * v * v * h)
                                    : 2 * f / (rho * design_gravity * h * h);
  }
  const std::string lag = ".peak_lag_ms";
  if (name.size() > lag.size() && name.compare(name.size() - lag.size(), lag.size(), lag) == 0) {
    const std::string curve = name.substr(0, name.size() - lag.size());  // "curves.F3"
    return 1000 * (metric_value(summary, curve + ".peak_time_s") -
                   metric_value(summary, "curves.F_total.peak_time_s"));
  }
  const ordered_json::json_pointer at(scenario::json_pointer_of(name).to_string());
  if (!summary.contains(at) || !summary.at(at).is_number()) return nan;
  return summary.at(at).get<double>();
}

std::vector<PointTable> point_tables(const fs::path& root, const Plan& plan,
                                     const std::vector<CaseOutcome>& outcomes) {
  std::vector<PointTable> tables(plan.points.size());
  std::vector<std::vector<ordered_json>> summaries(plan.points.size());
  for (std::size_t p = 0; p < plan.points.size(); ++p) tables[p].label = plan.points[p].label;
  for (std::size_t i = 0; i < plan.cases.size(); ++i) {
    const Case& c = plan.cases[i];
    PointTable& t = tables[c.point];
    const CaseOutcome* o = i < outcomes.size() ? &outcomes[i] : nullptr;
    const bool ok = !o || o->status == CaseStatus::ran || o->status == CaseStatus::finished_before;
    std::error_code ec;
    if (ok && fs::exists(root / c.dir / "summary.json", ec)) {
      t.cases.push_back(c.name());
      summaries[c.point].push_back(read_summary(root / c.dir / "summary.json"));
    } else {
      t.failed.push_back(c.name() + ": " +
                         (o && !o->error.empty()                      ? o->error
                          : o && o->status == CaseStatus::interrupted ? "stopped by a signal"
                                                                      : "not run"));
    }
  }
  for (std::size_t p = 0; p < tables.size(); ++p) {
    PointTable& t = tables[p];
    if (summaries[p].empty()) continue;
    t.test = summaries[p].front().value("test", "");
    // every metric any case gives, in the order of the first that gives it: a case reported
    // by an older build may lack a newer one (it counts as missing there).
    for (const ordered_json& summary : summaries[p])
      for (const Metric& m : metrics_of(summary))
        if (std::none_of(t.metrics.begin(), t.metrics.end(),
                         [&](const Metric& known) { return known.name == m.name; }))
          t.metrics.push_back(m);
    for (const Metric& m : t.metrics) {
      std::vector<double> x;
      for (const ordered_json& s : summaries[p]) x.push_back(metric_value(s, m.name));
      t.stats.push_back(describe(x));
      t.values.push_back(std::move(x));
    }
  }
  return tables;
}

void write_tables(const fs::path& root, const Plan& plan, const std::vector<PointTable>& tables,
                  std::ostream* log) {
  std::string csv = "point,metric,unit,n,mean,sd,ci95_low,ci95_high,cv,min,max\n";
  std::string variability = "point,curve,peak_mean,peak_cv,residual_mean,residual_cv\n";
  ordered_json points = ordered_json::array();
  fs::create_directories(root / "curves");
  for (std::size_t p = 0; p < tables.size(); ++p) {
    const PointTable& t = tables[p];
    ordered_json metrics = ordered_json::object();
    for (std::size_t k = 0; k < t.metrics.size(); ++k) {
      const Metric& m = t.metrics[k];
      const Statistics& s = t.stats[k];
      csv += fmt::format("\"{}\",{},{},{},{},{},{},{},{},{},{}\n", t.label, m.name, m.unit, s.n,
                         number(s.mean), number(s.sd), number(s.mean - s.ci95_half),
                         number(s.mean + s.ci95_half), number(s.cv), number(s.min), number(s.max));
      ordered_json values = ordered_json::array();
      for (double v : t.values[k]) values.push_back(json_number(v));
      metrics[m.name] = {
          {"unit", m.unit},
          {"n", s.n},
          {"mean", json_number(s.mean)},
          {"sd", json_number(s.sd)},
          {"ci95", {json_number(s.mean - s.ci95_half), json_number(s.mean + s.ci95_half)}},
          {"cv", json_number(s.cv)},
          {"min", json_number(s.min)},
          {"max", json_number(s.max)},
          {"values", values}};
      // a grid's first point is the reference of the others (e.g. the finest step): the
      // difference of the means with welch's interval, so no reader reckons it again.
      if (p > 0)
        for (std::size_t j = 0; j < tables[0].metrics.size(); ++j)
          if (tables[0].metrics[j].name == m.name) {
            const Difference d = welch(s, tables[0].stats[j]);
            metrics[m.name]["minus_first_point"] = {
                {"difference", json_number(d.difference)},
                {"welch95", {json_number(d.low), json_number(d.high)}},
                {"dof", json_number(d.dof)}};
          }
    }
    // the paper's question: how much more a segment's load varies than the total's.
    ordered_json table = ordered_json::array();
    for (std::size_t k = 0; k + 3 < t.metrics.size(); ++k) {
      const std::string& name = t.metrics[k].name;
      if (name.rfind("curves.", 0) != 0 || name.size() < 5 ||
          name.substr(name.size() - 5) != ".peak")
        continue;
      const std::string curve = name.substr(7, name.size() - 12);
      const Statistics& peak = t.stats[k];
      const Statistics& residual = t.stats[k + 3];
      variability += fmt::format("\"{}\",{},{},{},{},{}\n", t.label, curve, number(peak.mean),
                                 number(peak.cv), number(residual.mean), number(residual.cv));
      table.push_back({{"curve", curve},
                       {"peak_mean", json_number(peak.mean)},
                       {"peak_cv", json_number(peak.cv)},
                       {"residual_mean", json_number(residual.mean)},
                       {"residual_cv", json_number(residual.cv)}});
    }
    std::string why_not;
    const std::string curves = mean_curves(root, t, why_not);
    const fs::path curve_file = fs::path("curves") / (file_stem(t) + ".csv");
    if (!curves.empty()) io::write_atomically(root / curve_file, curves);
    ordered_json set = ordered_json::array();
    for (const Assignment& a : plan.points[p].overrides) set.push_back(a.text());
    points.push_back(
        {{"label", t.label},
         {"set", set},
         {"test", t.test},
         {"cases", t.cases},
         {"failed", t.failed},
         {"curves", curves.empty() ? ordered_json() : ordered_json(curve_file.string())},
         {"curves_missing", why_not.empty() ? ordered_json() : ordered_json(why_not)},
         {"figure", "figures/" + file_stem(t) + ".png"},
         {"metrics", metrics},
         {"variability", table}});
  }
  const ordered_json plan_json = ordered_json::parse(plan.json().dump());
  const ordered_json all = {{"plan", plan_json},
                            {"interval", "95 % interval of the mean (student t, n - 1 dof)"},
                            {"points", points}};
  io::write_atomically(root / "ensemble.csv", csv);
  io::write_atomically(root / "variability.csv", variability);
  io::write_atomically(root / "ensemble.json", all.dump(2) + "\n");
  try {
    fs::create_directories(root / "figures");
    const io::ShareDir share = io::share_dir();
    io::run_python(
        io::find_python(), share.scripts / "plot_ensemble.py",
        {(root / "ensemble.json").string(), (share.data / "paper-values.json").string()});
  } catch (const io::PythonError& e) {
    if (log) *log << "talus: ensemble figures not drawn: " << e.what() << "\n";
  }
}

}  // namespace talus::campaign
