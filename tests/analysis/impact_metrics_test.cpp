#include "analysis/impact_metrics.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/csv_table.h"
#include "support/gaussian.h"

namespace talus::analysis {
namespace {

using Noise = talus::testing::Gaussian;

// the sampling grid of a run: t_i = i ms, i = 1..n (each row ends its interval).
std::vector<double> grid(std::size_t n, double spacing_s = 0.001) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = spacing_s * static_cast<double>(i + 1);
  return t;
}

TEST(CurveMetrics, NoisyBumpPeakValueAndTime) {
  // a 300 N/m gaussian bump at 0.8 s (sigma 80 ms) under white noise of 10 N/m.
  const auto t = grid(2000);
  Noise noise(42);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    y[i] = 300 * std::exp(-0.5 * std::pow((t[i] - 0.8) / 0.08, 2)) + 10 * noise();
  const CurveMetrics m = curve_metrics("F1", t, y, {});
  // gcv on white noise of this size keeps the peak within a few N/m and a few ms.
  EXPECT_NEAR(m.peak, 300, 6);
  EXPECT_NEAR(m.peak_time_s, 0.8, 0.005);
  // the bump is at 2 % of its peak sqrt(2 ln 50) sigma before it; noise moves that a little.
  ASSERT_TRUE(m.first_load_time_s.has_value());
  EXPECT_NEAR(*m.first_load_time_s, 0.8 - 0.08 * std::sqrt(2 * std::log(50.0)), 0.01);
  EXPECT_GT(m.degrees_of_freedom, 3);
  EXPECT_LT(m.degrees_of_freedom, 100);  // far from interpolating the noise
  EXPECT_GT(m.lambda_s3, 0);
  EXPECT_EQ(m.smoothed.size(), t.size());
}

TEST(CurveMetrics, GivenSmoothingIsUsedAndReported) {
  const auto t = grid(500);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = std::sin(10 * t[i]);
  ImpactOptions by_lambda;
  by_lambda.smoothing.lambda = 1e-6;
  EXPECT_DOUBLE_EQ(curve_metrics("F1", t, y, by_lambda).lambda_s3, 1e-6);
  ImpactOptions by_df;
  by_df.smoothing.degrees_of_freedom = 12;
  EXPECT_NEAR(curve_metrics("F1", t, y, by_df).degrees_of_freedom, 12, 0.01);
}

TEST(CurveMetrics, ResidualOfACurveSettlingOnAPlateau) {
  // rises from 0.2 s with a 50 ms time constant to 120 N/m; 3 s of record.
  const auto t = grid(3000);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    y[i] = t[i] <= 0.2 ? 0 : 120 * (1 - std::exp(-(t[i] - 0.2) / 0.05));
  const CurveMetrics m = curve_metrics("F3", t, y, {});
  EXPECT_EQ(m.residual_rows, 500u);  // the rows ending in (2.5, 3.0] s
  EXPECT_NEAR(m.residual, 120, 1e-3);

  ImpactOptions short_window;
  short_window.residual_window_s = 0.25;
  const CurveMetrics s = curve_metrics("F3", t, y, short_window);
  EXPECT_EQ(s.residual_rows, 250u);
  EXPECT_NEAR(s.residual, 120, 1e-3);
}

TEST(CurveMetrics, ResidualWindowLongerThanTheRecordTakesItAll) {
  const std::vector<double> t{0.001, 0.002, 0.003, 0.004};
  const std::vector<double> y{1, 2, 3, 4};
  ImpactOptions o;
  o.smoothing.lambda = 0;  // interpolation: smoothed = raw
  o.residual_window_s = 10;
  const CurveMetrics m = curve_metrics("F1", t, y, o);
  EXPECT_EQ(m.residual_rows, 4u);
  EXPECT_NEAR(m.residual, 2.5, 1e-9);
}

TEST(CurveMetrics, FirstLoadOfARampIsInterpolated) {
  // zero to 0.5 s, then 1000 N/m/s to 500 N/m at 1.0 s, then held: 2 % of the peak (10 N/m) is
  // reached at 0.51 s. lambda = 0 interpolates, so the smoothed curve is the ramp itself.
  const auto t = grid(1500);
  std::vector<double> y(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) y[i] = 1000 * std::clamp(t[i] - 0.5, 0.0, 0.5);
  ImpactOptions o;
  o.smoothing.lambda = 0;
  const CurveMetrics m = curve_metrics("F2", t, y, o);
  ASSERT_TRUE(m.first_load_time_s.has_value());
  EXPECT_NEAR(*m.first_load_time_s, 0.51, 1e-9);
  EXPECT_NEAR(m.peak, 500, 1e-6);
  EXPECT_NEAR(m.peak_time_s, 1.0, 1e-9);  // the first sample of the plateau

  ImpactOptions five_percent = o;
  five_percent.first_load_fraction = 0.05;  // 25 N/m at 0.525 s
  EXPECT_NEAR(*curve_metrics("F2", t, y, five_percent).first_load_time_s, 0.525, 1e-9);
}

TEST(CurveMetrics, UnloadedSegmentHasNoFirstLoad) {
  const auto t = grid(200);
  const std::vector<double> zero(t.size(), 0.0);
  const CurveMetrics m = curve_metrics("F6", t, zero, {});
  EXPECT_FALSE(m.first_load_time_s.has_value());
  EXPECT_NEAR(m.peak, 0, 1e-12);
  EXPECT_NEAR(m.residual, 0, 1e-12);
}

TEST(CurveMetrics, BadOptionsAreRefused) {
  const auto t = grid(10);
  const std::vector<double> y(t.size(), 1.0);
  ImpactOptions no_window;
  no_window.residual_window_s = 0;
  EXPECT_THROW(curve_metrics("F1", t, y, no_window), std::invalid_argument);
  ImpactOptions bad_fraction;
  bad_fraction.first_load_fraction = 1.5;
  EXPECT_THROW(curve_metrics("F1", t, y, bad_fraction), std::invalid_argument);
  ImpactOptions bad_df;
  bad_df.smoothing.degrees_of_freedom = 1;
  EXPECT_THROW(curve_metrics("F1", t, y, bad_df), std::invalid_argument);
}

TEST(Impulse, ConstantForceOverOneSecond) {
  const auto t = grid(1000);
  const std::vector<double> y(t.size(), 200.0);
  EXPECT_NEAR(interval_impulse(t, y), 200.0, 1e-9);  // N/m for 1 s
}

TEST(Impulse, EachRowIsTheMeanOverItsInterval) {
  // intervals 0.1 (the first takes the second's length), 0.1, 0.2 s.
  const std::vector<double> t{0.1, 0.2, 0.4};
  const std::vector<double> y{1, 2, 3};
  EXPECT_DOUBLE_EQ(interval_impulse(t, y), 1 * 0.1 + 2 * 0.1 + 3 * 0.2);
  // a linear ramp y_i = i on the 1 ms grid: 0.001 * n (n + 1) / 2.
  const auto g = grid(1000);
  std::vector<double> ramp(g.size());
  for (std::size_t i = 0; i < g.size(); ++i) ramp[i] = static_cast<double>(i + 1);
  EXPECT_NEAR(interval_impulse(g, ramp), 0.001 * 1000 * 1001 / 2, 1e-9);
}

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "talus_impact_metrics_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(ImpactMetrics, EveryColumnOfAWallForcesFile) {
  std::string text = "t,F1,F2,F_total,M\n";
  for (int i = 1; i <= 100; ++i) {
    const double t = 0.001 * i;
    const double f1 = 50 * std::sin(std::numbers::pi * t / 0.1);
    const double f2 = 20 * std::sin(std::numbers::pi * t / 0.1);
    text += fmt::format("{},{},{},{},{}\n", t, f1, f2, f1 + f2, f1 * 0.025 + f2 * 0.075);
  }
  const ImpactMetrics m = impact_metrics(io::read_csv(temp_file("wall_forces.csv", text)), {});
  ASSERT_EQ(m.curves.size(), 4u);
  EXPECT_EQ(m.curves[0].name, "F1");
  EXPECT_EQ(m.curves[3].name, "M");
  EXPECT_EQ(m.t_s.size(), 100u);
  // half a sine of amplitude 70 over 0.1 s, sampled at interval ends: sum 70 sin(pi i / 100) ms.
  double expected = 0;
  for (int i = 1; i <= 100; ++i) expected += 0.001 * 70 * std::sin(std::numbers::pi * i / 100.0);
  EXPECT_NEAR(m.total_impulse_N_s_per_m, expected, 1e-9);
  EXPECT_NEAR(m.total_impulse_N_s_per_m, 70 * 0.1 * 2 / std::numbers::pi, 0.01);
  EXPECT_NEAR(m.curve("F_total").peak, 70, 1.0);
  EXPECT_THROW(m.curve("F9"), std::out_of_range);
  EXPECT_EQ(curve_unit("M"), "N*m/m");
  EXPECT_EQ(curve_unit("F_total"), "N/m");
}

TEST(ImpactMetrics, MissingTotalIsAnInputErrorNamingTheFile) {
  const auto path = temp_file("no_total.csv", "t,F1\n0.001,1\n0.002,2\n0.003,3\n");
  try {
    impact_metrics(io::read_csv(path), {});
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_total.csv"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("F_total"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace talus::analysis
