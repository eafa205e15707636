#include "flume/flow_state.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace talus::flume {
namespace {

// twenty grains at heights 5, 10, ..., 100 mm with v_x = 0.1 m/s per 5 mm of height, listed out
// of order (the analysis must sort).
WindowRecord layered_record() {
  WindowRecord r;
  r.t_s = 0.5;
  for (int k : {7, 1, 20, 13, 2, 19, 3, 18, 4, 17, 5, 16, 6, 15, 14, 8, 12, 9, 11, 10}) {
    r.z_m.push_back(0.005 * k);
    r.v_x_mps.push_back(0.1 * k);
  }
  return r;
}

TEST(FlowState, ThicknessVelocityAndFroudeOfALayeredRecord) {
  FlowStateOptions o;
  o.d50_m = 0.015;
  o.slope_deg = 40;
  const FlowState s = flow_state(layered_record(), 0.49, o);
  EXPECT_EQ(s.grains, 20u);
  EXPECT_DOUBLE_EQ(s.record_time_s, 0.5);
  EXPECT_DOUBLE_EQ(s.requested_time_s, 0.49);
  // 90 % of 20 grains: the 18th lowest, at 90 mm; thickness adds D50/2 = 7.5 mm.
  EXPECT_NEAR(s.height_at_quantile_m, 0.090, 1e-12);
  EXPECT_NEAR(s.thickness_m, 0.0975, 1e-12);
  // within +-7.5 mm of 90 mm: the grains at 85, 90, 95 mm, moving at 1.7, 1.8, 1.9 m/s.
  EXPECT_EQ(s.velocity_grains, 3u);
  EXPECT_NEAR(s.velocity_mps, 1.8, 1e-12);
  const double cos40 = std::cos(40 * std::numbers::pi / 180);
  EXPECT_NEAR(s.froude, 1.8 / std::sqrt(9.81 * 0.0975 * cos40), 1e-12);
  // the cumulative frequency curve: sorted heights against k / n.
  ASSERT_EQ(s.heights_sorted_m.size(), 20u);
  EXPECT_NEAR(s.heights_sorted_m.front(), 0.005, 1e-15);
  EXPECT_NEAR(s.heights_sorted_m.back(), 0.100, 1e-15);
  EXPECT_DOUBLE_EQ(s.cumulative_frequency[0], 0.05);
  EXPECT_DOUBLE_EQ(s.cumulative_frequency[17], 0.9);
  EXPECT_DOUBLE_EQ(s.cumulative_frequency[19], 1.0);
}

TEST(FlowState, QuantileLandingExactlyOnAGrainTakesThatGrain) {
  // ten grains: 90 % is reached exactly at the 9th, whatever rounding 0.9 * 10 suffers.
  WindowRecord r;
  for (int k = 1; k <= 10; ++k) {
    r.z_m.push_back(0.01 * k);
    r.v_x_mps.push_back(2.0);
  }
  FlowStateOptions o;
  o.d50_m = 0.004;
  const FlowState s = flow_state(r, 0, o);
  EXPECT_NEAR(s.height_at_quantile_m, 0.09, 1e-12);
  EXPECT_NEAR(s.thickness_m, 0.092, 1e-12);
  EXPECT_EQ(s.velocity_grains, 1u);  // neighbours are 10 mm away, beyond +-2 mm
  // flat base: Fr = v / sqrt(g h).
  EXPECT_NEAR(s.froude, 2.0 / std::sqrt(9.81 * 0.092), 1e-12);
  o.quantile = 0.5;
  EXPECT_NEAR(flow_state(r, 0, o).height_at_quantile_m, 0.05, 1e-12);
}

TEST(FlowState, VelocityProfileInBinsOfHalfD50) {
  // bins of 7.5 mm from the base: [0, 7.5) holds 2 and 4 mm, [7.5, 15) 10 and 12 mm,
  // [15, 22.5) 20 mm; 40 mm sits in bin 5, and bins 3 and 4 are empty.
  WindowRecord r;
  r.z_m = {0.002, 0.012, 0.004, 0.020, 0.010, 0.040};
  r.v_x_mps = {1, 5, 2, 7, 3, 9};
  FlowStateOptions o;
  o.d50_m = 0.015;
  const FlowState s = flow_state(r, 0, o);
  ASSERT_EQ(s.profile.size(), 4u);
  EXPECT_NEAR(s.profile[0].z_low_m, 0, 1e-15);
  EXPECT_NEAR(s.profile[0].z_high_m, 0.0075, 1e-15);
  EXPECT_EQ(s.profile[0].grains, 2u);
  EXPECT_DOUBLE_EQ(s.profile[0].mean_v_x_mps, 1.5);
  EXPECT_EQ(s.profile[1].grains, 2u);
  EXPECT_DOUBLE_EQ(s.profile[1].mean_v_x_mps, 4);
  EXPECT_EQ(s.profile[2].grains, 1u);
  EXPECT_DOUBLE_EQ(s.profile[2].mean_v_x_mps, 7);
  EXPECT_NEAR(s.profile[3].z_low_m, 0.0375, 1e-15);
  EXPECT_DOUBLE_EQ(s.profile[3].mean_v_x_mps, 9);
}

TEST(FlowState, BadInputIsRefused) {
  FlowStateOptions o;
  EXPECT_THROW(flow_state(WindowRecord{}, 0, o), std::invalid_argument);
  o.d50_m = 0;
  EXPECT_THROW(flow_state(layered_record(), 0, o), std::invalid_argument);
  o.d50_m = 0.015;
  o.quantile = 1.2;
  EXPECT_THROW(flow_state(layered_record(), 0, o), std::invalid_argument);
  o.quantile = 0.9;
  o.slope_deg = 90;
  EXPECT_THROW(flow_state(layered_record(), 0, o), std::invalid_argument);
}

TEST(WindowRecords, GroupedByTimeAndNearestChosen) {
  const auto dir = std::filesystem::temp_directory_path() / "talus_flow_state_test";
  std::filesystem::create_directories(dir);
  const auto file = dir / "flow_window.csv";
  std::ofstream(file) << "t,grain,z,v_x\n"
                         "0.01,4,0.02,1.5\n"
                         "0.005,1,0.01,1\n"
                         "0.005,2,0.03,2\n"
                         "0.01,7,0.04,2.5\n"
                         "0.005,3,0.05,3\n";
  const auto records = window_records(io::read_csv(file));
  ASSERT_EQ(records.size(), 2u);
  EXPECT_DOUBLE_EQ(records[0].t_s, 0.005);
  EXPECT_EQ(records[0].z_m.size(), 3u);
  EXPECT_DOUBLE_EQ(records[0].v_x_mps[2], 3);
  EXPECT_DOUBLE_EQ(records[1].t_s, 0.01);
  EXPECT_EQ(records[1].z_m.size(), 2u);

  EXPECT_DOUBLE_EQ(nearest_record(records, 0.0074).t_s, 0.005);
  EXPECT_DOUBLE_EQ(nearest_record(records, 0.0076).t_s, 0.01);
  EXPECT_DOUBLE_EQ(nearest_record(records, 3.0).t_s, 0.01);
  EXPECT_DOUBLE_EQ(nearest_record(records, -1.0).t_s, 0.005);
  EXPECT_THROW(nearest_record({}, 0), std::invalid_argument);

  std::ofstream(dir / "no_z.csv") << "t,grain,v_x\n0.005,1,1\n";
  EXPECT_THROW(window_records(io::read_csv(dir / "no_z.csv")), io::InputError);
}

TEST(PooledFlowState, MeansAndStandardErrorsOfTheRecordsInTheWindow) {
  // three records 5 ms apart: ten grains at 1..10 cm, raised by 0, 2 and 4 mm, all moving at
  // 1, 2 and 3 m/s; a fourth record 0.2 s later lies outside the +-50 ms window.
  std::vector<WindowRecord> records;
  for (int r = 0; r < 4; ++r) {
    WindowRecord w;
    w.t_s = r < 3 ? 1.000 + 0.005 * r : 1.2;
    for (int k = 1; k <= 10; ++k) {
      w.z_m.push_back(0.01 * k + 0.002 * r);
      w.v_x_mps.push_back(1.0 + r);
    }
    records.push_back(w);
  }
  FlowStateOptions o;
  o.d50_m = 0.015;
  o.slope_deg = 40;
  const auto p = pooled_flow_state(records, 1.005, 0.05, o);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->records, 3u);
  // the 90 % height is the ninth grain: 9 cm + the raise, plus d50 / 2.
  EXPECT_NEAR(p->thickness_m, 0.09 + 0.002 + 0.0075, 1e-12);
  EXPECT_NEAR(p->thickness_se_m, 0.002 / std::sqrt(3.0), 1e-12);  // sd 2 mm over 3 records
  EXPECT_NEAR(p->velocity_mps, 2.0, 1e-12);
  EXPECT_NEAR(p->velocity_se_mps, 1.0 / std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(p->froude, 2.0 / std::sqrt(9.81 * p->thickness_m * std::cos(40 * M_PI / 180)), 1e-12);
  EXPECT_TRUE(std::isnan(p->density_kg_m3));  // no grain mass given
  // ten grains of 10 g in a window of 0.03 m^2 and thickness h_r: 0.1 / (0.03 h_r) kg/m^3.
  o.grain_mass_kg = 0.01;
  o.window_area_m2 = 0.03;
  const auto weighed = pooled_flow_state(records, 1.005, 0.05, o);
  double sum = 0;
  for (int r = 0; r < 3; ++r) sum += 0.1 / (0.03 * (0.0975 + 0.002 * r));
  EXPECT_NEAR(weighed->density_kg_m3, sum / 3, 1e-9);
  EXPECT_FALSE(pooled_flow_state(records, 2.0, 0.05, o).has_value());
  records[1].z_m.push_back(0.05);  // the second record now holds the most grains
  records[1].v_x_mps.push_back(2.0);
  EXPECT_EQ(fullest_record(records).t_s, 1.005);
  const auto one = pooled_flow_state(records, 1.2, 0.05, o);
  ASSERT_TRUE(one.has_value());
  EXPECT_TRUE(std::isnan(one->thickness_se_m));
}

}  // namespace
}  // namespace talus::flume
