// a two-value sweep: the table, the chosen value, and the same table whether the cases run one
// after the other or two at once.
#include "runner/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/file_bytes.h"
#include "support/small_flume.h"

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

using talus::testing::file_bytes;

TEST(Calibration, PicksTheValueClosestToTheTargetAndRunsCasesInParallelAlike) {
  const fs::path work = fs::temp_directory_path() / "talus-calibration";
  fs::remove_all(work);
  fs::create_directories(work);
  std::ofstream(work / "small.toml") << talus::testing::small_flume_toml();
  CalibrationOptions o;
  o.scenario = work / "small.toml";
  o.key = "contact.restitution";
  o.values = {"0.3", "0.9"};
  o.metric = "curves.F_total.peak";
  o.target = 100;
  o.out = work / "serial";
  const CalibrationResult serial = calibrate(o);
  ASSERT_EQ(serial.cases.size(), 2u);
  EXPECT_GT(serial.cases[0].metric, 10.0);                    // the wall was loaded
  EXPECT_NE(serial.cases[0].metric, serial.cases[1].metric);  // epsilon changed the run
  const size_t closest = std::abs(serial.mean[0] - 100) < std::abs(serial.mean[1] - 100) ? 0 : 1;
  EXPECT_EQ(serial.best, o.values[closest]);
  EXPECT_TRUE(fs::exists(o.out / "calibration.png"));
  EXPECT_TRUE(fs::exists(o.out / "cases" / "contact.restitution=0.9_seed1" / "wall_forces.csv"));
  o.out = work / "parallel";
  o.threads = 2;
  calibrate(o);
  EXPECT_EQ(file_bytes(work / "serial" / "calibration.csv"),
            file_bytes(work / "parallel" / "calibration.csv"));
  fs::remove_all(work);
}

}  // namespace
}  // namespace talus::runner
