// the metrics an ensemble reads from a summary.json: the paper's lags and the design
// coefficients derived from it, and what a missing number becomes; the tables' json: each
// point against the first, and cases kept without their curves.
#include "campaign/ensemble_tables.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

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

PointTable point(const std::string& label, const std::vector<double>& peaks) {
  PointTable t;
  t.label = label;
  for (std::size_t i = 0; i < peaks.size(); ++i)
    t.cases.push_back("cases/" + label + "/seed" + std::to_string(i + 1));
  t.metrics = {{"curves.F_total.peak", "N/m"}};
  t.stats = {describe(peaks)};
  t.values = {peaks};
  return t;
}

TEST(EnsembleTables, EachPointAfterTheFirstCarriesItsWelchDifferenceFromIt) {
  namespace fs = std::filesystem;
  const fs::path root = fs::temp_directory_path() / "talus-ensemble-tables-welch";
  fs::remove_all(root);
  fs::create_directories(root);
  ::setenv("TALUS_PYTHON", (root / "no-python").c_str(), 1);  // no figures: not what is tested
  Plan plan;
  plan.scenario = root / "small.toml";
  plan.points = {{{{"run.dt_factor", "0.1"}}, "run.dt_factor=0.1"},
                 {{{"run.dt_factor", "0.3"}}, "run.dt_factor=0.3"}};
  // the cases are records: no smoothed.csv, so no mean curves, but their statistics.
  write_tables(root, plan,
               {point("run.dt_factor=0.1", {2, 4, 6}), point("run.dt_factor=0.3", {1, 2, 3, 4})},
               nullptr);
  std::ifstream in(root / "ensemble.json");
  const auto all = nlohmann::ordered_json::parse(in);
  const auto& first = all["points"][0]["metrics"]["curves.F_total.peak"];
  EXPECT_FALSE(first.contains("minus_first_point"));
  const auto& d = all["points"][1]["metrics"]["curves.F_total.peak"]["minus_first_point"];
  EXPECT_DOUBLE_EQ(d["difference"].get<double>(), -1.5);  // 2.5 - 4
  EXPECT_NEAR(d["dof"].get<double>(), 3.2347, 1e-4);
  EXPECT_NEAR(d["welch95"][1].get<double>(), -1.5 + 3.18245 * std::sqrt(1.75), 1e-4);
  EXPECT_EQ(all["points"][0]["curves"], nullptr);
  EXPECT_EQ(all["points"][0]["curves_missing"], "cases/run.dt_factor=0.1/seed1: no smoothed.csv");
  ::unsetenv("TALUS_PYTHON");
  fs::remove_all(root);
}

}  // namespace
}  // namespace talus::campaign
