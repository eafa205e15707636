#include "analysis/curve_files.h"

#include <fmt/format.h>

#include <cmath>

namespace talus::analysis {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

ordered_json plot_run_json(const RunAnalysis& a) {
  ordered_json curves = ordered_json::array();
  ordered_json segments = ordered_json::array();
  for (const auto& c : a.impact.curves) {
    if (c.name != "F_total" && c.name != "M") segments.push_back(c.name);
    curves.push_back({{"name", c.name},
                      {"unit", curve_unit(c.name)},
                      {"raw", a.wall_forces.column(c.name)},
                      {"smoothed", c.smoothed},
                      {"peak", c.peak},
                      {"peak_time_s", c.peak_time_s}});
  }
  ordered_json flow = nullptr;
  if (a.flow) {
    ordered_json profile = ordered_json::array();
    for (const auto& b : a.flow->profile)
      profile.push_back({{"z_mid_m", 0.5 * (b.z_low_m + b.z_high_m)},
                         {"grains", b.grains},
                         {"mean_v_x_mps", b.mean_v_x_mps}});
    flow = {{"record_time_s", a.flow->record_time_s},
            {"heights_sorted_m", a.flow->heights_sorted_m},
            {"cumulative_frequency", a.flow->cumulative_frequency},
            {"quantile", a.flow->quantile},
            {"height_at_quantile_m", a.flow->height_at_quantile_m},
            {"thickness_m", a.flow->thickness_m},
            {"velocity_mps", a.flow->velocity_mps},
            {"profile", profile}};
  }
  ordered_json barriers = ordered_json::array();
  for (const BarrierAnalysis& b : a.barriers)
    barriers.push_back({{"name", b.name},
                        {"t_s", b.impact.t_s},
                        {"raw", b.forces.column("F_total")},
                        {"smoothed", b.impact.curve("F_total").smoothed}});
  barriers.push_back({{"name", "end"},
                      {"t_s", a.impact.t_s},
                      {"raw", a.wall_forces.column("F_total")},
                      {"smoothed", a.impact.curve("F_total").smoothed}});
  ordered_json overflow = nullptr;
  if (a.overflow) {
    overflow = {
        {"t_s", a.overflow->t_s}, {"names", a.overflow->names}, {"mass_kg", a.overflow->mass_kg}};
  }
  ordered_json out = {
      {"label", a.label},
      {"t_s", a.impact.t_s},
      {"segments", segments},
      {"curves", curves},
      {"energy",
       {{"t_s", a.energy.t_s},
        {"rotational_fraction", a.energy.rotational_fraction},  // NaN -> null
        {"mean", std::isfinite(a.energy.mean) ? json(a.energy.mean) : json(nullptr)}}},
      {"flow_state", flow}};
  if (!a.barriers.empty()) {  // runs without barriers keep their plot data as it was
    out["barriers"] = barriers;
    out["overflow"] = overflow;
  }
  if (a.net)  // runs without a net keep their plot data as it was
    out["net"] = {{"name", a.net->name},
                  {"t_s", a.net->t_s},
                  {"raw", a.net->raw_force},
                  {"smoothed", a.net->anchor_force.smoothed},
                  {"smoothed_x", a.net->anchor_force_x.smoothed},
                  {"smoothed_grains", a.net->grain_load.smoothed},
                  {"deflection_m", a.net->deflection_m},
                  {"mass_past_kg", a.net->mass_past_series_kg}};
  return out;
}

}  // namespace

std::string smoothed_csv(const RunAnalysis& a) {
  std::string out;
  for (std::size_t c = 0; c < a.wall_forces.names().size(); ++c)
    out += (c ? "," : "") + a.wall_forces.names()[c];
  out += "\n";
  const auto& t = a.impact.t_s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    out += fmt::format("{}", t[i]);
    for (const auto& curve : a.impact.curves) out += fmt::format(",{:.9g}", curve.smoothed[i]);
    out += "\n";
  }
  return out;
}

ordered_json plot_data_json(const RunAnalysis& a, const RunAnalysis* b) {
  ordered_json plot = {{"test", a.run.test}, {"runs", ordered_json::array({plot_run_json(a)})}};
  if (b) plot["runs"].push_back(plot_run_json(*b));
  return plot;
}

}  // namespace talus::analysis
