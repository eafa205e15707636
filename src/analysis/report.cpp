#include "analysis/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <system_error>

#include "analysis/curve_files.h"
#include "analysis/summary.h"
#include "io/atomic_write.h"
#include "io/python.h"

namespace talus::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using nlohmann::ordered_json;  // keys stay in the order written: F1..F10, not F1, F10, F2

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// ---- files ----

std::string folder_name(const fs::path& dir) {
  fs::path p = dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "runs/a/" names "a"
  return p.filename().string();
}

// ---- numbers as reported ----

// the text of a reported number: the shortest that reads back as the same double.
std::string number_text(double value) {
  return fmt::format("{}", value);
}

// ---- the analysis of one run ----

ImpactOptions impact_options(const ReportOptions& options) {
  ImpactOptions o;
  o.smoothing.lambda = options.lambda_s3;
  o.smoothing.degrees_of_freedom = options.degrees_of_freedom;
  o.residual_window_s = options.residual_window_s.value_or(ImpactOptions{}.residual_window_s);
  return o;
}

// ---- report.html ----

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// a number of summary.json by its json pointer: the text carries the pointer as data-key.
class Cells {
 public:
  explicit Cells(const ordered_json& summary) : summary_(summary) {}

  bool has(const std::string& pointer) const {
    const ordered_json::json_pointer p(pointer);
    return summary_.contains(p) && summary_.at(p).is_number();
  }
  std::string number(const std::string& pointer, const std::string& suffix = "") const {
    if (!has(pointer)) return "<span class=\"none\">&mdash;</span>";
    const double v = summary_.at(ordered_json::json_pointer(pointer)).get<double>();
    return fmt::format("<span data-key=\"{}\">{}</span>{}", escaped(pointer), number_text(v),
                       suffix);
  }
  std::string td(const std::string& pointer, const std::string& suffix = "") const {
    return "<td>" + number(pointer, suffix) + "</td>";
  }

 private:
  const ordered_json& summary_;
};

std::string metrics_table(const Cells& cells, const ordered_json& curves, const std::string& base,
                          bool with_smoothing) {
  std::string html =
      "<table>\n<tr><th>curve</th><th>unit</th><th>peak</th><th>peak time (s)</th>"
      "<th>first load (s)</th><th>residual</th>";
  if (with_smoothing) html += "<th>&lambda; (s&sup3;)</th><th>df</th>";
  html += "</tr>\n";
  for (const auto& [name, c] : curves.items()) {
    const std::string p = base + "/" + name;
    html += fmt::format("<tr><td>{}</td><td>{}</td>", escaped(name),
                        escaped(c.at("unit").get<std::string>()));
    html += cells.td(p + "/peak") + cells.td(p + "/peak_time_s") +
            cells.td(p + "/first_load_time_s") + cells.td(p + "/residual");
    if (with_smoothing) html += cells.td(p + "/lambda_s3") + cells.td(p + "/degrees_of_freedom");
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string difference_td(const Cells& cells, const std::string& pointer, bool lag) {
  if (!cells.has(pointer + "/difference")) return "<td><span class=\"none\">&mdash;</span></td>";
  if (lag)
    return "<td>" + cells.number(pointer + "/difference", " ms") + " (" +
           cells.number(pointer + "/relative_pct", " %") + ")</td>";
  return cells.td(pointer + "/relative_pct", " %");
}

std::string comparison_table(const Cells& cells, const ordered_json& comparison) {
  const bool in_paper = comparison.at("in_paper").get<bool>();
  const auto& labels = comparison.at("runs");
  const std::size_t n = labels.size();
  std::string html = "<table>\n<tr><th>quantity</th><th>unit</th>";
  for (const auto& l : labels) html += "<th>talus: " + escaped(l.get<std::string>()) + "</th>";
  if (in_paper) {
    html += "<th>paper model</th>";
    for (const auto& l : labels)
      html += "<th>&Delta; model: " + escaped(l.get<std::string>()) + "</th>";
    html += "<th>experiment</th>";
    for (const auto& l : labels)
      html += "<th>&Delta; experiment: " + escaped(l.get<std::string>()) + "</th>";
  }
  html += "</tr>\n";
  const auto& rows = comparison.at("rows");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const std::string p = fmt::format("/paper_comparison/rows/{}", i);
    const bool lag = row.at("kind") == "lag";
    html += fmt::format(
        "<tr data-row=\"{}\"><td>{}</td><td>{}</td>", escaped(row.at("key").get<std::string>()),
        escaped(row.at("label").get<std::string>()), escaped(row.at("unit").get<std::string>()));
    for (std::size_t r = 0; r < n; ++r) html += cells.td(fmt::format("{}/runs/{}/talus", p, r));
    if (in_paper) {
      html += cells.td(p + "/model");
      for (std::size_t r = 0; r < n; ++r)
        html += difference_td(cells, fmt::format("{}/runs/{}/vs_model", p, r), lag);
      html += cells.td(p + "/experiment");
      for (std::size_t r = 0; r < n; ++r)
        html += difference_td(cells, fmt::format("{}/runs/{}/vs_experiment", p, r), lag);
    }
    html += "</tr>\n";
  }
  return html + "</table>\n";
}

std::string report_html(const ordered_json& s) {
  const Cells cells(s);
  const std::string test = s.at("test").get<std::string>();
  std::string html = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<title>talus report: {0}</title>\n<style>\n"
      "body {{ font-family: sans-serif; margin: 2em; max-width: 80em; }}\n"
      "table {{ border-collapse: collapse; margin: 1em 0; }}\n"
      "td, th {{ border: 1px solid #bbb; padding: 0.2em 0.6em; text-align: right; }}\n"
      "td:first-child, th:first-child {{ text-align: left; }}\n"
      ".none {{ color: #999; }}\nimg {{ max-width: 100%; }}\n</style>\n</head>\n<body>\n"
      "<h1>talus report: {0}</h1>\n",
      escaped(test));

  html += "<h2>Run</h2>\n<table>\n";
  html += "<tr><td>results folder</td><td>" + escaped(s.at("label").get<std::string>()) +
          "</td></tr>\n";
  html += "<tr><td>grains</td>" + cells.td("/grains") + "</tr>\n";
  html += "<tr><td>sample mass (kg)</td>" + cells.td("/sample_mass_kg") + "</tr>\n";
  html += "<tr><td>D50 (m)</td>" + cells.td("/d50_m") + "</tr>\n";
  html += "<tr><td>smoothing</td><td>" +
          escaped(s.at("/smoothing/method"_json_pointer).get<std::string>()) + "</td></tr>\n";
  html += "<tr><td>residual window (s)</td>" + cells.td("/residual_window_s") + "</tr>\n";
  html +=
      "<tr><td>impulse of F_total (N&middot;s/m)</td>" + cells.td("/impulse_N_s_per_m") + "</tr>\n";
  html += "<tr><td>mean rotational / total kinetic energy</td>" +
          cells.td("/energy/rotational_fraction_mean") + "</tr>\n";
  html += "</table>\n";

  html += "<h2>Impact metrics</h2>\n<p>From the smoothed curves (first load: first above " +
          cells.number("/first_load_fraction") + " of the peak; residual: mean over the last " +
          cells.number("/residual_window_s") + " s).</p>\n";
  html += metrics_table(cells, s.at("curves"), "/curves", true);
  if (s.contains("compare")) {
    html += "<h3>Compared run: " + escaped(s.at("/compare/label"_json_pointer).get<std::string>()) +
            "</h3>\n";
    if (s.at("/compare/test"_json_pointer) != s.at("test"))
      html += "<p>Its test, " + escaped(s.at("/compare/test"_json_pointer).get<std::string>()) +
              ", differs from this run's.</p>\n";
    html += metrics_table(cells, s.at("/compare/curves"_json_pointer), "/compare/curves", false);
    html += "<table>\n<tr><td>impulse of F_total (N&middot;s/m)</td>" +
            cells.td("/compare/impulse_N_s_per_m") +
            "</tr>\n<tr><td>mean rotational / total kinetic energy</td>" +
            cells.td("/compare/energy_rotational_fraction_mean") + "</tr>\n</table>\n";
  }

  if (s.contains("barriers")) {
    html +=
        "<h2>Barriers</h2>\n<p>Upstream of the end wall, in downslope order; the mass past "
        "a barrier is that of the grains whose centre lies downslope of its plane.</p>\n";
    const auto& barriers = s.at("barriers");
    for (std::size_t i = 0; i < barriers.size(); ++i) {
      const std::string p = fmt::format("/barriers/{}", i);
      const auto& entry = barriers[i];
      html += "<h3>" + escaped(entry.at("name").get<std::string>()) + "</h3>\n<table>\n";
      if (entry.contains("x_m"))
        html += "<tr><td>foot x (m)</td>" + cells.td(p + "/x_m") +
                "</tr>\n<tr><td>height (m)</td>" + cells.td(p + "/height_m") +
                "</tr>\n<tr><td>inclination (degree)</td>" + cells.td(p + "/inclination_deg") +
                "</tr>\n";
      html += "<tr><td>mass past it at the end (kg)</td>" + cells.td(p + "/overflow_final_kg") +
              "</tr>\n<tr><td>share of the sample past it</td>" +
              cells.td(p + "/overflow_final_fraction") + "</tr>\n</table>\n";
      if (entry.at("curves").is_object())
        html += metrics_table(cells, entry.at("curves"), p + "/curves", false);
      else
        html += "<p>its curves are those of the impact metrics above.</p>\n";
    }
  }

  html += "<h2>Flow state</h2>\n";
  if (s.at("flow_state").is_null()) {
    html += "<p>no flow window record</p>\n";
  } else {
    const std::string f = "/flow_state";
    html += "<table>\n";
    html += "<tr><td>record time (s)</td>" + cells.td(f + "/record_time_s") + "</tr>\n";
    html += "<tr><td>asked for (s, " +
            escaped(s.at("/flow_state/time_source"_json_pointer).get<std::string>()) + ")</td>" +
            cells.td(f + "/requested_time_s") + "</tr>\n";
    html += "<tr><td>grains in the window</td>" + cells.td(f + "/grains") + "</tr>\n";
    html += "<tr><td>height at the quantile (m)</td>" + cells.td(f + "/height_at_quantile_m") +
            "</tr>\n";
    html += "<tr><td>flow thickness (m)</td>" + cells.td(f + "/thickness_m") + "</tr>\n";
    html += "<tr><td>flow velocity (m/s)</td>" + cells.td(f + "/velocity_mps") + "</tr>\n";
    html += "<tr><td>Froude number</td>" + cells.td(f + "/froude") + "</tr>\n";
    html += "</table>\n";
  }

  html += "<h2>Against the paper</h2>\n";
  for (const auto& note : s.at("/paper_comparison/notes"_json_pointer))
    html += "<p>" + escaped(note.get<std::string>()) + "</p>\n";
  html += comparison_table(cells, s.at("paper_comparison"));

  html += "<h2>Figures</h2>\n";
  const std::pair<const char*, const char*> figures[] = {
      {"segment_forces.png", "segment forces, raw (faint) and smoothed (the paper's figure 4)"},
      {"total_force_moment.png", "total force and moment (figure 5)"},
      {"flow_state.png", "cumulative frequency of centre heights and velocity profile (figure 3)"},
      {"energy_ratio.png", "rotational / total kinetic energy (figure 2a)"},
      {"barriers.png", "total force on each barrier and the mass past it"}};
  for (const auto& [file, caption] : figures) {
    if (std::string(file) == "barriers.png" && !s.contains("barriers")) continue;
    html += fmt::format(
        "<figure><img src=\"figures/{0}\" alt=\"{1}\"><figcaption>{1}</figcaption></figure>\n",
        file, caption);
  }
  return html + "</body>\n</html>\n";
}

}  // namespace

EnergyRatio energy_ratio(const io::CsvTable& energy) {
  EnergyRatio out;
  out.t_s = energy.column("t");
  const auto& translational = energy.column("E_translational");
  const auto& rotational = energy.column("E_rotational");
  double largest = 0;
  for (std::size_t i = 0; i < out.t_s.size(); ++i)
    largest = std::max(largest, translational[i] + rotational[i]);
  out.in_motion_j = in_motion_fraction * largest;
  double sum = 0;
  out.rotational_fraction.reserve(out.t_s.size());
  for (std::size_t i = 0; i < out.t_s.size(); ++i) {
    const double total = translational[i] + rotational[i];
    if (!(total > 0)) {
      out.rotational_fraction.push_back(nan);  // at rest the ratio is undefined
      continue;
    }
    out.rotational_fraction.push_back(rotational[i] / total);
    if (total < out.in_motion_j) continue;
    sum += out.rotational_fraction.back();
    ++out.rows_used;
  }
  out.mean = out.rows_used ? sum / static_cast<double>(out.rows_used) : nan;
  return out;
}

flume::TalusHeadline RunAnalysis::headline() const {
  flume::TalusHeadline h;
  for (const auto& c : impact.curves)
    h.curves.push_back({c.name, c.peak, c.peak_time_s, c.residual});
  if (flow) {
    h.flow_thickness_m = flow->thickness_m;
    h.flow_velocity_mps = flow->velocity_mps;
  }
  return h;
}

namespace {

RunAnalysis analyse_run(const fs::path& dir, RunRecord run, const ReportOptions& options) {
  io::CsvTable wall_forces = io::read_csv(dir / "wall_forces.csv");
  ImpactMetrics impact = impact_metrics(wall_forces, impact_options(options));

  std::optional<flume::FlowState> flow;
  std::optional<flume::PooledFlowState> pooled_flow, incoming_flow;
  if (fs::exists(dir / "flow_window.csv")) {
    const auto records = flume::window_records(io::read_csv(dir / "flow_window.csv"));
    if (!records.empty()) {
      flume::FlowStateOptions o;
      o.d50_m = run.d50_m.get();
      o.slope_deg = run.slope_deg.get();
      const double window_m = run.flow_window_m.get();
      o.window_area_m2 = window_m * run.width_m.get();
      o.grain_mass_kg = run.sample_mass_kg / static_cast<double>(run.grains);
      const double wanted = options.flow_state_time_s.value_or(impact.curve("F_total").peak_time_s);
      try {
        flow = flume::flow_state(flume::nearest_record(records, wanted), wanted, o);
        pooled_flow = flume::pooled_flow_state(records, wanted, options.flow_pool_half_window_s, o);
        incoming_flow = flume::pooled_flow_state(records, flume::fullest_record(records).t_s,
                                                 options.flow_pool_half_window_s, o);
      } catch (const std::invalid_argument& e) {
        throw io::InputError(fmt::format("{}: {}", (dir / "flow_window.csv").string(), e.what()));
      }
    }
  }
  EnergyRatio energy = energy_ratio(io::read_csv(dir / "energy.csv"));

  // barriers upstream of the end wall: run.json lists every barrier, the end wall last.
  std::vector<BarrierAnalysis> barriers;
  std::optional<Overflow> overflow;
  if (!run.barriers.empty()) {
    for (std::size_t i = 0; i + 1 < run.barriers.size(); ++i) {
      const BarrierEntry& entry = run.barriers[i];
      io::CsvTable forces = io::read_csv(dir / ("wall_forces_" + entry.name + ".csv"));
      ImpactMetrics impact = impact_metrics(forces, impact_options(options));
      barriers.push_back({entry.name, entry.geometry, std::move(forces), std::move(impact)});
    }
    const io::CsvTable table = io::read_csv(dir / "overflow.csv");
    Overflow o;
    o.t_s = table.column("t");
    for (const BarrierEntry& entry : run.barriers) {
      o.names.push_back(entry.name);
      o.mass_kg.push_back(table.column(o.names.back()));
    }
    overflow = std::move(o);
  }

  RunAnalysis a{dir,
                folder_name(dir),
                std::move(run),
                std::move(wall_forces),
                std::move(impact),
                std::move(flow),
                std::move(pooled_flow),
                std::move(incoming_flow),
                std::move(energy),
                std::move(barriers),
                std::move(overflow)};
  if (!a.run.grain_shape.empty()) a.label += " (" + a.run.grain_shape + ")";
  return a;
}

// the flags given, else the scenario's report keys as the run resolved them, else the
// defaults (gcv, the impact metrics' residual window).
ReportOptions resolved_options(ReportOptions options, const ReportKeys& keys) {
  if (!options.lambda_s3 && !options.degrees_of_freedom) {
    options.lambda_s3 = keys.smoothing_lambda;
    if (!options.lambda_s3) options.degrees_of_freedom = keys.smoothing_df;
  }
  if (!options.residual_window_s)
    options.residual_window_s = keys.residual_window.value_or(ImpactOptions{}.residual_window_s);
  return options;
}

// the time flags against the flow they read: a time past its end, or a window longer than it,
// is a typed mistake, not a choice (a scenario's own window is not refused: its default 0.5 s
// outlasts a short trial run, whose residual is then the whole flow's).
void check_time_flags(const ReportOptions& given, const RunAnalysis& a) {
  if (a.impact.t_s.empty()) return;
  const double flow_s = a.impact.t_s.back();
  if (given.flow_state_time_s && *given.flow_state_time_s > flow_s)
    throw io::InputError(fmt::format("--flow-time {:g} s: past the end of the flow in {} ({:g} s)",
                                     *given.flow_state_time_s, (a.dir / "wall_forces.csv").string(),
                                     flow_s));
  if (given.residual_window_s && *given.residual_window_s > flow_s)
    throw io::InputError(
        fmt::format("--residual-window {:g} s: longer than the flow in {} ({:g} s)",
                    *given.residual_window_s, (a.dir / "wall_forces.csv").string(), flow_s));
}

}  // namespace

RunAnalysis analyse_run(const fs::path& dir, const ReportOptions& options) {
  return analyse_run(dir, read_run_record(dir), options);
}

void write_report(const fs::path& dir, const ReportOptions& given) {
  RunRecord run = read_run_record(dir);
  const ReportOptions options = resolved_options(given, run.report);
  RunAnalysis a = analyse_run(dir, std::move(run), options);
  check_time_flags(given, a);
  std::optional<RunAnalysis> b;
  if (options.compare_dir) {
    const fs::path& other = *options.compare_dir;
    if (!fs::is_directory(other))
      throw io::InputError(fmt::format("--compare {}: no such folder", other.string()));
    if (fs::equivalent(other, dir))
      throw std::invalid_argument(
          fmt::format("--compare {}: the same folder as the report's", other.string()));
    b = analyse_run(other, options);  // its flow state at its own peak, unless a time is given
    if (b->label == a.label) {  // e.g. a/L44-H15-a40 and b/L44-H15-a40: legends need the paths
      a.label = a.dir.lexically_normal().string() + " (" + a.run.grain_shape + ")";
      b->label = b->dir.lexically_normal().string() + " (" + b->run.grain_shape + ")";
    }
  }

  const fs::path paper_file =
      options.paper_values.value_or(io::share_dir() / "data" / "paper-values.json");
  std::vector<flume::TalusHeadline> headlines{a.headline()};
  if (b) headlines.push_back(b->headline());
  const flume::PaperComparison paper =
      flume::compare_with_paper(flume::load_paper_values(paper_file), a.run.test, headlines);
  const RunAnalysis* compared = b ? &*b : nullptr;
  const ordered_json summary = summary_json(a, compared, paper, options);

  io::write_atomically(dir / "smoothed.csv", smoothed_csv(a));
  io::write_atomically(dir / "summary.json", summary.dump(2) + "\n");

  const fs::path figures = dir / "figures";
  fs::create_directories(figures);
  io::write_atomically(figures / "plot_data.json", plot_data_json(a, compared).dump() + "\n");

  const fs::path script = io::share_dir() / "tools" / "plot_report.py";
  if (!fs::exists(script))
    throw io::PythonError(
        fmt::format("{}: the plotting script is missing; set TALUS_SHARE_DIR to the "
                    "talus source folder",
                    script.string()));
  const std::string python = io::find_python();
  io::run_python(python, script, {(figures / "plot_data.json").string(), figures.string()});

  io::write_atomically(dir / "report.html", report_html(summary));
}

}  // namespace talus::analysis
