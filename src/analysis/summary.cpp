#include "analysis/summary.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace talus::analysis {
namespace {

using nlohmann::ordered_json;  // keys stay in the order written: F1..F10, not F1, F10, F2

// 6 significant digits: what summary.json and report.html both carry.
ordered_json reported(double value) {
  if (!std::isfinite(value)) return nullptr;
  const std::string text = fmt::format("{:.6g}", value);
  double rounded = 0;
  std::from_chars(text.data(), text.data() + text.size(), rounded);
  return rounded;
}

ordered_json reported(const std::optional<double>& value) {
  return value ? reported(*value) : ordered_json(nullptr);
}

ordered_json reported_percent(const std::optional<double>& fraction) {
  if (!fraction || !std::isfinite(*fraction)) return nullptr;
  return std::round(*fraction * 1000) / 10 + 0.0;  // 0.1 %; + 0.0 turns -0 into 0
}

ordered_json flow_state_json(const flume::FlowState& s, bool requested) {
  ordered_json profile = ordered_json::array();
  for (const auto& b : s.profile)
    profile.push_back({{"z_low_m", reported(b.z_low_m)},
                       {"z_high_m", reported(b.z_high_m)},
                       {"grains", b.grains},
                       {"mean_v_x_mps", reported(b.mean_v_x_mps)}});
  return {{"time_source", requested ? "requested" : "smoothed F_total peak"},
          {"requested_time_s", reported(s.requested_time_s)},
          {"record_time_s", reported(s.record_time_s)},
          {"grains", s.grains},
          {"quantile", reported(s.quantile)},
          {"height_at_quantile_m", reported(s.height_at_quantile_m)},
          {"thickness_m", reported(s.thickness_m)},
          {"velocity_mps", reported(s.velocity_mps)},
          {"velocity_grains", s.velocity_grains},
          {"froude", reported(s.froude)},
          {"profile", profile}};
}

// one smoothed curve's metrics, in `unit`.
ordered_json curve_json(const CurveMetrics& c, const std::string& unit) {
  return {{"unit", unit},
          {"peak", reported(c.peak)},
          {"peak_time_s", reported(c.peak_time_s)},
          {"first_load_time_s", reported(c.first_load_time_s)},
          {"residual", reported(c.residual)},
          {"residual_rows", c.residual_rows},
          {"lambda_s3", reported(c.lambda_s3)},
          {"degrees_of_freedom", reported(c.degrees_of_freedom)}};
}

ordered_json curves_json(const ImpactMetrics& impact) {
  ordered_json curves = ordered_json::object();
  for (const auto& c : impact.curves) curves[c.name] = curve_json(c, curve_unit(c.name));
  return curves;
}

ordered_json difference_json(const std::optional<flume::Difference>& d) {
  if (!d) return nullptr;
  return {{"difference", reported(d->absolute)}, {"relative_pct", reported_percent(d->relative)}};
}

ordered_json comparison_json(const flume::PaperComparison& c,
                             const std::vector<const RunAnalysis*>& runs) {
  ordered_json labels = ordered_json::array();
  for (const auto* r : runs) labels.push_back(r->label);
  ordered_json rows = ordered_json::array();
  for (const auto& row : c.rows) {
    ordered_json cells = ordered_json::array();
    for (const auto& cell : row.runs)
      cells.push_back({{"talus", reported(cell.talus)},
                       {"vs_model", difference_json(cell.vs_model)},
                       {"vs_experiment", difference_json(cell.vs_experiment)}});
    rows.push_back({{"key", row.key},
                    {"label", row.label},
                    {"unit", row.unit},
                    {"kind", row.kind == flume::QuantityKind::lag ? "lag" : "value"},
                    {"model", reported(row.model)},
                    {"experiment", reported(row.experiment)},
                    {"runs", cells}});
  }
  return {{"test", c.test}, {"in_paper", c.in_paper}, {"lag_reference", c.lag_reference},
          {"runs", labels}, {"notes", c.notes},       {"rows", rows}};
}

// the headline of the compared run, for summary.json's "compare" block.
ordered_json compare_json(const RunAnalysis& b) {
  ordered_json curves = ordered_json::object();
  for (const auto& c : b.impact.curves)
    curves[c.name] = {{"unit", curve_unit(c.name)},
                      {"peak", reported(c.peak)},
                      {"peak_time_s", reported(c.peak_time_s)},
                      {"first_load_time_s", reported(c.first_load_time_s)},
                      {"residual", reported(c.residual)}};
  ordered_json flow = nullptr;
  if (b.flow)
    flow = {{"thickness_m", reported(b.flow->thickness_m)},
            {"velocity_mps", reported(b.flow->velocity_mps)},
            {"froude", reported(b.flow->froude)}};
  return {{"label", b.label},
          {"dir", b.dir.string()},
          {"test", b.run.test},
          {"grains", b.run.grains},
          {"sample_mass_kg", reported(b.run.sample_mass_kg)},
          {"grain_shape", b.run.grain_shape},
          {"curves", curves},
          {"impulse_N_s_per_m", reported(b.impact.total_impulse_N_s_per_m)},
          {"flow_state", flow},
          {"energy_rotational_fraction_mean", reported(b.energy.mean)}};
}

// every barrier, the end wall last (its curves are /curves), with the mass past it at the end
// of the record and its largest value.
ordered_json barriers_json(const RunAnalysis& a) {
  const double sample = a.run.sample_mass_kg;
  ordered_json out = ordered_json::array();
  auto passed = [&](std::size_t i, ordered_json& entry) {
    if (!a.overflow || i >= a.overflow->mass_kg.size()) return;
    const auto& m = a.overflow->mass_kg[i];
    const double last = m.empty() ? 0 : m.back();
    const double most = m.empty() ? 0 : *std::max_element(m.begin(), m.end());
    entry["overflow_final_kg"] = reported(last);
    entry["overflow_max_kg"] = reported(most);
    entry["overflow_final_fraction"] = reported(last / sample);
  };
  for (std::size_t i = 0; i < a.barriers.size(); ++i) {
    const BarrierAnalysis& b = a.barriers[i];
    ordered_json entry = {{"name", b.name}};
    for (const auto& [key, value] : b.geometry.items())
      if (key != "name") entry[key] = value;
    entry["curves"] = curves_json(b.impact);
    entry["impulse_N_s_per_m"] = reported(b.impact.total_impulse_N_s_per_m);
    passed(i, entry);
    out.push_back(entry);
  }
  ordered_json end = {{"name", "end"}, {"curves", "/curves"}};
  passed(a.barriers.size(), end);
  out.push_back(end);
  return out;
}

// each obstacle's force magnitude, N: peak, its time, residual, and the smoothing used.
ordered_json obstacles_json(const RunAnalysis& a) {
  ordered_json out = ordered_json::array();
  for (const ObstacleAnalysis& o : a.obstacles)
    out.push_back({{"name", o.name},
                   {"unit", "N"},
                   {"peak_force_N", reported(o.force.peak)},
                   {"peak_time_s", reported(o.force.peak_time_s)},
                   {"residual_force_N", reported(o.force.residual)},
                   {"residual_rows", o.force.residual_rows},
                   {"lambda_s3", reported(o.force.lambda_s3)},
                   {"degrees_of_freedom", reported(o.force.degrees_of_freedom)}});
  return out;
}

// the net: its anchors' load (N) as curves, its deflection, the mass past it, its wires.
ordered_json net_json(const NetAnalysis& n) {
  return {{"name", n.name},
          {"anchor_force", curve_json(n.anchor_force, "N")},
          {"anchor_force_x", curve_json(n.anchor_force_x, "N")},
          {"grain_load", curve_json(n.grain_load, "N")},
          {"deflection_peak_m", reported(n.deflection_peak_m)},
          {"deflection_peak_time_s", reported(n.deflection_peak_time_s)},
          {"deflection_final_m", reported(n.deflection_final_m)},
          {"mass_past_kg", reported(n.mass_past_kg)},
          {"wire_elastic_J", reported(n.elastic_j)},
          {"wire_plastic_J", reported(n.plastic_j)},
          {"wire_broken_J", reported(n.broken_j)},
          {"broken_wires", n.broken_wires}};
}

}  // namespace

ordered_json summary_json(const RunAnalysis& a, const RunAnalysis* b,
                          const flume::PaperComparison& paper, const ReportOptions& options) {
  std::vector<const RunAnalysis*> runs{&a};
  if (b) runs.push_back(b);
  const std::string method = options.lambda_s3            ? "given lambda"
                             : options.degrees_of_freedom ? "given degrees of freedom"
                                                          : "gcv per curve";
  ordered_json s = {
      {"test", a.run.test},
      {"label", a.label},
      {"grains", a.run.grains},
      {"sample_mass_kg", reported(a.run.sample_mass_kg)},
      {"d50_m", reported(a.run.reported_d50_m.get())},
      {"grain_shape", a.run.grain_shape},
      {"units",
       {{"force", "N/m"},
        {"moment", "N*m/m"},
        {"time", "s"},
        {"lag", "ms"},
        {"impulse", "N*s/m"},
        {"lambda", "s^3"},
        {"energy", "J"}}},
      {"smoothing",
       {{"method", method},
        {"lambda_s3", reported(options.lambda_s3)},
        {"degrees_of_freedom",
         options.lambda_s3 ? ordered_json(nullptr) : reported(options.degrees_of_freedom)}}},
      {"residual_window_s", reported(options.residual_window_s)},
      {"first_load_fraction", reported(ImpactOptions{}.first_load_fraction)},
      {"curves", curves_json(a.impact)},
      {"impulse_N_s_per_m", reported(a.impact.total_impulse_N_s_per_m)},
  };
  if (a.flow) {
    s["flow_state"] = flow_state_json(*a.flow, options.flow_state_time_s.has_value());
    auto pooled_json = [](const flume::PooledFlowState& p) {
      return ordered_json{
          {"window_s",
           {reported(p.centre_s - p.half_window_s), reported(p.centre_s + p.half_window_s)}},
          {"records", p.records},
          {"thickness_m", reported(p.thickness_m)},
          {"thickness_se_m", reported(p.thickness_se_m)},
          {"velocity_mps", reported(p.velocity_mps)},
          {"velocity_se_mps", reported(p.velocity_se_mps)},
          {"froude", reported(p.froude)},
          {"density_kg_m3", reported(p.density_kg_m3)},
          {"density_se_kg_m3", reported(p.density_se_kg_m3)}};
    };
    if (a.pooled_flow) s["flow_state"]["pooled"] = pooled_json(*a.pooled_flow);
    if (a.incoming_flow) {
      s["flow_state"]["incoming"] = pooled_json(*a.incoming_flow);
      s["flow_state"]["incoming"]["time_s"] = reported(a.incoming_flow->centre_s);
    }
  } else {
    s["flow_state"] = nullptr;
    s["flow_state_note"] = "no flow window record";
  }
  s["energy"] = {{"rotational_fraction_mean", reported(a.energy.mean)},
                 {"rows_used", a.energy.rows_used},
                 {"in_motion_j", a.energy.in_motion_j},
                 {"flow_end_s", reported(a.energy.flow_end_s)}};
  s["paper_comparison"] = comparison_json(paper, runs);
  if (b) s["compare"] = compare_json(*b);
  if (!a.barriers.empty()) s["barriers"] = barriers_json(a);
  if (!a.obstacles.empty()) s["obstacles"] = obstacles_json(a);
  if (a.net) s["net"] = net_json(*a.net);
  return s;
}

}  // namespace talus::analysis
