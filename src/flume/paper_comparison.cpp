#include "flume/paper_comparison.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "io/csv_table.h"

namespace talus::flume {
namespace {

using nlohmann::json;

const json* child(const json* node, const std::string& key) {
  if (node == nullptr || !node->is_object()) return nullptr;
  const auto found = node->find(key);
  return found == node->end() ? nullptr : &*found;
}

std::optional<double> number(const json* node) {
  if (node == nullptr || !node->is_number()) return std::nullopt;
  return node->get<double>();
}

// the paper's value of `quantity` ("peak", "peak_time", "residual") for one curve in a model or
// experiment block: segments under block[quantity][Fi], the total and moment in their own blocks.
std::optional<double> paper_value(const json* block, const std::string& curve,
                                  const std::string& quantity) {
  if (curve == "F_total") return number(child(child(block, "total"), quantity));
  if (curve == "M") return number(child(child(block, "moment"), quantity));
  return number(child(child(block, quantity), curve));
}

// the experiment's segment 6 is given apart, with the spheres-vs-clumps remark.
std::optional<double> experiment_value(const json* test, const std::string& curve,
                                       const std::string& quantity) {
  if (auto v = paper_value(child(test, "experiment"), curve, quantity)) return v;
  if (curve == "F6")
    return number(child(child(child(test, "segment_6_spheres_vs_clumps"), "experiment"), quantity));
  return std::nullopt;
}

const CurveHeadline* find_curve(const TalusHeadline& run, const std::string& name) {
  for (const auto& c : run.curves)
    if (c.name == name) return &c;
  return nullptr;
}

std::optional<Difference> difference(std::optional<double> talus, std::optional<double> paper) {
  if (!talus || !paper) return std::nullopt;
  Difference d;
  d.absolute = *talus - *paper;
  if (*paper != 0) d.relative = d.absolute / std::abs(*paper);
  return d;
}

// the curves the comparison covers: the first run's, then any only the paper names.
std::vector<std::string> curve_names(const json* test, const std::vector<TalusHeadline>& runs) {
  std::vector<std::string> names;
  const auto add = [&](const std::string& name) {
    if (std::find(names.begin(), names.end(), name) == names.end()) names.push_back(name);
  };
  if (!runs.empty())
    for (const auto& c : runs.front().curves) add(c.name);
  std::vector<std::string> segments;
  for (const char* source : {"model", "experiment"}) {
    const json* block = child(test, source);
    for (const char* quantity : {"peak", "peak_time", "residual"}) {
      const json* values = child(block, quantity);
      if (values == nullptr || !values->is_object()) continue;
      for (const auto& [name, value] : values->items())
        if (std::find(segments.begin(), segments.end(), name) == segments.end())
          segments.push_back(name);
    }
  }
  // F1 < F2 < ... < F10 by number, not by text.
  std::sort(segments.begin(), segments.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;
  });
  for (const auto& s : segments) add(s);
  for (const char* source : {"model", "experiment"}) {
    if (child(child(test, source), "total")) add("F_total");
    if (child(child(test, source), "moment")) add("M");
  }
  return names;
}

std::string unit_of(const std::string& curve) {
  return curve == "M" ? "N*m/m" : "N/m";
}

}  // namespace

nlohmann::json load_paper_values(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in)
    throw io::InputError(fmt::format("{}: cannot be opened (the paper's values)", file.string()));
  json paper = json::parse(in, nullptr, false);
  if (paper.is_discarded()) throw io::InputError(fmt::format("{}: not valid json", file.string()));
  if (!paper.contains("tests") || !paper["tests"].is_object())
    throw io::InputError(fmt::format("{}: no \"tests\" object", file.string()));
  return paper;
}

PaperComparison compare_with_paper(const nlohmann::json& paper, const std::string& test,
                                   const std::vector<TalusHeadline>& runs) {
  PaperComparison out;
  out.test = test;
  const json* entry = child(child(&paper, "tests"), test);
  out.in_paper = entry != nullptr;
  const json* model = child(entry, "model");

  const bool paper_has_f1_time =
      paper_value(model, "F1", "peak_time") || experiment_value(entry, "F1", "peak_time");
  out.lag_reference = paper_has_f1_time ? "F1" : "F_total";
  const std::string& ref = out.lag_reference;

  const std::vector<std::string> names = curve_names(entry, runs);

  const auto value_row = [&](const std::string& curve, const std::string& quantity,
                             const std::string& what) {
    ComparisonRow row;
    row.key = quantity + "." + curve;
    row.label = curve + " " + what;
    row.unit = unit_of(curve);
    row.model = paper_value(model, curve, quantity);
    row.experiment = experiment_value(entry, curve, quantity);
    for (const auto& run : runs) {
      RunCell cell;
      if (const CurveHeadline* c = find_curve(run, curve))
        cell.talus = quantity == "peak" ? c->peak : c->residual;
      cell.vs_model = difference(cell.talus, row.model);
      cell.vs_experiment = difference(cell.talus, row.experiment);
      row.runs.push_back(cell);
    }
    out.rows.push_back(std::move(row));
  };
  for (const auto& curve : names) value_row(curve, "peak", "peak");
  for (const auto& curve : names) value_row(curve, "residual", "residual");

  // the paper's clock starts at an unstated instant: only differences of peak times compare.
  const auto paper_lag = [&](std::optional<double> at, std::optional<double> at_ref) {
    return at && at_ref ? std::optional<double>(*at - *at_ref) : std::nullopt;
  };
  for (const auto& curve : names) {
    if (curve == ref) continue;
    ComparisonRow row;
    row.key = "lag." + curve;
    row.label = fmt::format("{} peak time - {} peak time", curve, ref);
    row.unit = "ms";
    row.kind = QuantityKind::lag;
    row.model =
        paper_lag(paper_value(model, curve, "peak_time"), paper_value(model, ref, "peak_time"));
    row.experiment = paper_lag(experiment_value(entry, curve, "peak_time"),
                               experiment_value(entry, ref, "peak_time"));
    for (const auto& run : runs) {
      RunCell cell;
      const CurveHeadline* c = find_curve(run, curve);
      const CurveHeadline* r = find_curve(run, ref);
      if (c && r) cell.talus = (c->peak_time_s - r->peak_time_s) * 1000;  // s -> ms
      cell.vs_model = difference(cell.talus, row.model);
      cell.vs_experiment = difference(cell.talus, row.experiment);
      row.runs.push_back(cell);
    }
    out.rows.push_back(std::move(row));
  }

  const json* calibration = child(entry, "calibration");
  const auto flow_row = [&](const std::string& key, const std::string& label,
                            const std::string& unit, const std::string& paper_key, auto talus_of) {
    ComparisonRow row;
    row.key = key;
    row.label = label;
    row.unit = unit;
    row.model = number(child(child(calibration, paper_key), "model"));
    row.experiment = number(child(child(calibration, paper_key), "experiment"));
    for (const auto& run : runs) {
      RunCell cell;
      cell.talus = talus_of(run);
      cell.vs_model = difference(cell.talus, row.model);
      cell.vs_experiment = difference(cell.talus, row.experiment);
      row.runs.push_back(cell);
    }
    out.rows.push_back(std::move(row));
  };
  flow_row("flow.thickness", "flow thickness", "m", "flow_thickness_m",
           [](const TalusHeadline& r) { return r.flow_thickness_m; });
  flow_row("flow.velocity", "flow velocity", "m/s", "flow_velocity_mps",
           [](const TalusHeadline& r) { return r.flow_velocity_mps; });

  if (!out.in_paper) {
    out.notes.push_back(
        fmt::format("test {} is not reported in the paper: talus values alone", test));
    return out;
  }
  out.notes.push_back(fmt::format(
      "the paper's times are on its own axis (its origin is not the gate removal): peak times are "
      "compared as lags from the {} peak",
      ref));
  const auto note = [&](const json* text, const std::string& prefix) {
    if (text != nullptr && text->is_string())
      out.notes.push_back(prefix + text->get<std::string>());
  };
  note(child(entry, "experiment_notes"), "experiment: ");
  note(child(child(entry, "experiment"), "residual_note"), "experiment: ");
  note(child(child(entry, "segment_6_spheres_vs_clumps"), "note"),
       "segment 6, spheres vs clumps: ");
  note(child(calibration, "measure_window"), "flow measure: ");
  return out;
}

}  // namespace talus::flume
