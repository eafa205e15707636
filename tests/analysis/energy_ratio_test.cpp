#include "analysis/energy_ratio.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace talus::analysis {
namespace {

namespace fs = std::filesystem;

fs::path energy_file(const char* text) {
  const fs::path dir = fs::temp_directory_path() / "talus_energy_ratio_test";
  fs::create_directories(dir);
  std::ofstream(dir / "energy.csv") << text;
  return dir / "energy.csv";
}

TEST(EnergyRatio, MeanOverTheRowsInMotion) {
  const fs::path file =
      energy_file("t,E_translational,E_rotational\n0.001,0,0\n0.002,3,1\n0.003,1,1\n");
  const EnergyRatio r = energy_ratio(io::read_csv(file));
  EXPECT_EQ(r.rows_used, 2u);
  EXPECT_TRUE(std::isnan(r.rotational_fraction[0]));
  EXPECT_DOUBLE_EQ(r.rotational_fraction[1], 0.25);
  EXPECT_DOUBLE_EQ(r.mean, (0.25 + 0.5) / 2);
}

TEST(EnergyRatio, TheDepositAtRestDoesNotCountInTheMean) {
  // a flow of 4 J and 2 J, then a heap at rest whose noise-floor energy is mostly rotational:
  // below 1 % of the largest total (0.04 J), those rows keep their ratio but leave the mean.
  const fs::path file = energy_file(
      "t,E_translational,E_rotational\n0.001,3,1\n0.002,1.5,0.5\n0.003,1e-3,2e-2\n"
      "0.004,3e-8,1e-7\n");
  const EnergyRatio r = energy_ratio(io::read_csv(file));
  EXPECT_DOUBLE_EQ(r.in_motion_j, 0.04);
  EXPECT_EQ(r.rows_used, 2u);
  EXPECT_DOUBLE_EQ(r.mean, 0.25);
  EXPECT_NEAR(r.rotational_fraction[3], 1e-7 / 1.3e-7, 1e-12);
}

TEST(EnergyRatio, AGrainThrownOverTheWallAfterTheFlowStoppedDoesNotCount) {
  // the flow (4 J, 2 J) stops at 0.003 s; then one grain falls on past the end wall, its
  // energy growing above the threshold again with no rotation: those rows leave the mean.
  const fs::path file = energy_file(
      "t,E_translational,E_rotational\n0.001,3,1\n0.002,1.5,0.5\n0.003,1e-3,1e-3\n"
      "0.004,0.1,0\n0.005,0.5,0\n");
  const EnergyRatio r = energy_ratio(io::read_csv(file));
  EXPECT_EQ(r.rows_used, 2u);
  EXPECT_DOUBLE_EQ(r.mean, 0.25);
  EXPECT_DOUBLE_EQ(r.flow_end_s, 0.003);
  EXPECT_DOUBLE_EQ(r.rotational_fraction[4], 0.0);
}

}  // namespace
}  // namespace talus::analysis
