#include "analysis/report_html.h"

#include <fmt/format.h>

#include <cstddef>
#include <utility>

namespace talus::analysis {

using nlohmann::ordered_json;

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

namespace {

// the text of a reported number: the shortest that reads back as the same double.
std::string number_text(double value) {
  return fmt::format("{}", value);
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

}  // namespace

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

  if (s.contains("obstacles")) {
    html +=
        "<h2>Obstacles</h2>\n<p>The magnitude of the grains' force on each obstacle "
        "(obstacles.csv), smoothed as the wall's curves.</p>\n<table>\n<tr><th>obstacle</th>"
        "<th>peak force (N)</th><th>time of peak (s)</th><th>residual force (N)</th></tr>\n";
    const auto& obstacles = s.at("obstacles");
    for (std::size_t i = 0; i < obstacles.size(); ++i) {
      const std::string p = fmt::format("/obstacles/{}", i);
      html += "<tr><td>" + escaped(obstacles[i].at("name").get<std::string>()) + "</td>" +
              cells.td(p + "/peak_force_N") + cells.td(p + "/peak_time_s") +
              cells.td(p + "/residual_force_N") + "</tr>\n";
    }
    html += "</table>\n";
  }

  if (s.contains("net")) {
    html +=
        "<h2>Net</h2>\n<p>The load its anchors carry (the wires' pull at each interval's last "
        "step, net.csv), smoothed as the wall's curves; its deflection along its normal; the "
        "grains past it and its wires' energies at the end.</p>\n<table>\n";
    auto line = [&](const char* what, const std::string& p) {
      html += std::string("<tr><td>") + what + "</td>" + cells.td(p) + "</tr>\n";
    };
    line("anchor load peak (N)", "/net/anchor_force/peak");
    line("its time (s)", "/net/anchor_force/peak_time_s");
    line("anchor load residual (N)", "/net/anchor_force/residual");
    line("downslope anchor load peak (N)", "/net/anchor_force_x/peak");
    line("the grains' load, the nodes' weight taken off, peak (N)", "/net/grain_load/peak");
    line("its residual (N)", "/net/grain_load/residual");
    line("deflection peak (m)", "/net/deflection_peak_m");
    line("deflection at the end (m)", "/net/deflection_final_m");
    line("mass past the net (kg)", "/net/mass_past_kg");
    line("wires' plastic work (J)", "/net/wire_plastic_J");
    line("broken wires", "/net/broken_wires");
    html += "</table>\n";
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
      {"barriers.png", "total force on each barrier and the mass past it"},
      {"net.png", "the load the net's anchors carry, its deflection and the mass past it"}};
  for (const auto& [file, caption] : figures) {
    if (std::string(file) == "barriers.png" && !s.contains("barriers")) continue;
    if (std::string(file) == "net.png" && !s.contains("net")) continue;
    html += fmt::format(
        "<figure><img src=\"figures/{0}\" alt=\"{1}\"><figcaption>{1}</figcaption></figure>\n",
        file, caption);
  }
  return html + "</body>\n</html>\n";
}

}  // namespace talus::analysis
