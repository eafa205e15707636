#include "analysis/curve_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace talus::analysis {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

CurveMetrics curve(std::string name, std::vector<double> smoothed, double peak) {
  CurveMetrics c;
  c.name = std::move(name);
  c.smoothed = std::move(smoothed);
  c.peak = peak;
  c.peak_time_s = 0.002;
  return c;
}

// two rows of one segment, its total and moment, smoothed; no flow record, no barrier.
RunAnalysis two_rows(std::string label) {
  io::CsvTable raw("wall_forces.csv", {"t", "F1", "F_total", "M"},
                   {{0.001, 0.002}, {1, 2}, {1, 2}, {0.5, 1}});
  ImpactMetrics impact;
  impact.t_s = {0.001, 0.002};
  impact.curves = {curve("F1", {1.0 / 3, 2.0 / 3}, 2.0 / 3), curve("F_total", {1.0 / 3, 2}, 2),
                   curve("M", {0.25, 1e-12}, 0.25)};
  EnergyRatio energy;
  energy.t_s = {0.001, 0.002};
  energy.rotational_fraction = {nan, 0.25};
  energy.mean = 0.25;
  return {"runs/" + label,   std::move(label),
          RunRecord{},       std::move(raw),
          std::move(impact), std::nullopt,
          std::nullopt,      std::nullopt,
          std::move(energy), {},
          std::nullopt,      {}};
}

TEST(CurveFiles, SmoothedCsvKeepsTheHeaderAndNineDigits) {
  EXPECT_EQ(smoothed_csv(two_rows("a")),
            "t,F1,F_total,M\n"
            "0.001,0.333333333,0.333333333,0.25\n"
            "0.002,0.666666667,2,1e-12\n");
}

TEST(CurveFiles, PlotDataHoldsEachRunAtFullPrecision) {
  const RunAnalysis a = two_rows("a");
  RunAnalysis b = two_rows("b");
  b.energy.mean = nan;
  const nlohmann::ordered_json plot = plot_data_json(a, &b);
  ASSERT_EQ(plot.at("runs").size(), 2u);
  const auto& run = plot.at("runs").at(0);
  EXPECT_EQ(run.at("label"), "a");
  EXPECT_EQ(run.at("segments"), nlohmann::ordered_json::array({"F1"}));  // not F_total, M
  EXPECT_EQ(run.at("curves").at(0).at("smoothed").at(0).get<double>(), 1.0 / 3);
  EXPECT_EQ(run.at("curves").at(2).at("unit"), "N*m/m");
  EXPECT_EQ(run.at("curves").at(1).at("raw").at(1).get<double>(), 2);
  // NaN at rest, written as null.
  EXPECT_EQ(run.at("energy").at("rotational_fraction").dump(), "[null,0.25]");
  EXPECT_TRUE(run.at("flow_state").is_null());
  EXPECT_FALSE(run.contains("barriers"));  // runs without barriers: the plot data as it was
  EXPECT_EQ(plot.at("runs").at(1).at("label"), "b");
  EXPECT_TRUE(plot.at("runs").at(1).at("energy").at("mean").is_null());
  EXPECT_EQ(plot_data_json(a, nullptr).at("runs").size(), 1u);
}

}  // namespace
}  // namespace talus::analysis
