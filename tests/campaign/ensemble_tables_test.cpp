// the metrics an ensemble reads from a summary.json: the paper's lags and the design
// coefficients derived from it, and what a missing number becomes.
#include "campaign/ensemble_tables.h"

#include <gtest/gtest.h>

#include <cmath>

namespace talus::campaign {
namespace {

nlohmann::ordered_json summary() {
  return nlohmann::ordered_json::parse(R"({
    "curves": {"F3": {"unit": "N/m", "peak": 150, "peak_time_s": 1.40, "first_load_time_s": 0.9,
                      "residual": 110},
               "F_total": {"unit": "N/m", "peak": 750, "peak_time_s": 1.32,
                           "first_load_time_s": 0.88, "residual": 640}},
    "impulse_N_s_per_m": 2500,
    "flow_state": {"thickness_m": 0.039, "velocity_mps": 2.5, "froude": 4.4,
                   "pooled": {"thickness_m": 0.02, "velocity_mps": 1.0, "froude": 2.3,
                              "density_kg_m3": 100},
                   "incoming": {"thickness_m": 0.04, "velocity_mps": 2.5, "froude": 4.3,
                                "density_kg_m3": 600}}})");
}

TEST(EnsembleMetrics, LagsAndDesignCoefficientsFollowFromTheSummary) {
  const auto s = summary();
  EXPECT_NEAR(metric_value(s, "curves.F3.peak_lag_ms"), 80.0, 1e-9);  // 1.40 - 1.32 s
  // the incoming flow's: hydrodynamic 750 / (600 * 2.5^2 * 0.04) = 5; hydrostatic: 2 * 750 / (600
  // * 9.81 * 0.04^2).
  EXPECT_NEAR(metric_value(s, "design.alpha_d"), 5.0, 1e-12);
  EXPECT_NEAR(metric_value(s, "design.k_hydrostatic"), 1500 / (600 * 9.81 * 0.0016), 1e-9);
  EXPECT_EQ(metric_value(s, "curves.F_total.residual"), 640);
  EXPECT_TRUE(std::isnan(metric_value(s, "curves.F9.peak")));
  auto no_flow = s;
  no_flow["flow_state"] = nullptr;
  EXPECT_TRUE(std::isnan(metric_value(no_flow, "design.alpha_d")));
}

TEST(EnsembleMetrics, EveryCurveGivesItsFourNumbersAndALag) {
  std::vector<std::string> names;
  for (const Metric& m : metrics_of(summary())) names.push_back(m.name);
  const std::vector<std::string> first{"curves.F3.peak", "curves.F3.peak_time_s",
                                       "curves.F3.first_load_time_s", "curves.F3.residual"};
  EXPECT_TRUE(std::equal(first.begin(), first.end(), names.begin()));
  EXPECT_NE(std::find(names.begin(), names.end(), "curves.F3.peak_lag_ms"), names.end());
  EXPECT_EQ(std::find(names.begin(), names.end(), "curves.F_total.peak_lag_ms"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "design.alpha_d"), names.end());
}

}  // namespace
}  // namespace talus::campaign
