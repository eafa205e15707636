// a two-value sweep: the table, the chosen value, the comparison on means, and the same table
// whether the cases run one after the other or two at once; welch's interval of a difference.
#include "campaign/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/file_bytes.h"
#include "support/small_flume.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;

using talus::testing::file_bytes;

TEST(Difference, WelchIntervalOfTwoMeans) {
  // a: n 5, mean 10, sd 1; b: n 4, mean 7, sd 2. se^2 = 1/5 + 4/4 = 1.2; satterthwaite dof
  // = 1.44 / (0.04/4 + 1/3) = 4.194; t(0.975, 4.194) = 2.7235 (interpolated tables: 2.776 at
  // 4, 2.571 at 5).
  const Statistics a{5, 10, 1, 0, 0.1, 9, 11};
  const Statistics b{4, 7, 2, 0, 0.2, 5, 9};
  const Difference d = difference(a, b);
  EXPECT_DOUBLE_EQ(d.mean, 3.0);
  const double half = 0.5 * (d.high - d.low);
  EXPECT_GT(half / std::sqrt(1.2), 2.70);
  EXPECT_LT(half / std::sqrt(1.2), 2.76);
  EXPECT_TRUE(d.distinguishable());  // 3 - 2.72 * 1.095 = 0.02 > 0
  const Statistics c{4, 8.5, 2, 0, 0.2, 5, 9};
  EXPECT_FALSE(difference(a, c).distinguishable());
  EXPECT_TRUE(std::isnan(difference(a, Statistics{1, 7, NAN, NAN, NAN, 7, 7}).low));
}

TEST(Calibration, ComparesValuesOnTheirMeansAndRunsCasesInParallelAlike) {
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
  o.seeds = 2;
  o.out = work / "serial";
  const CalibrationResult serial = calibrate(o);
  ASSERT_EQ(serial.exit_code, 0);
  ASSERT_EQ(serial.values.size(), 2u);
  for (const CalibrationValue& v : serial.values) {
    ASSERT_EQ(v.metric.size(), 2u);
    EXPECT_GT(v.metric[0], 10.0);         // the wall was loaded
    EXPECT_NE(v.metric[0], v.metric[1]);  // the seed changed the run
    EXPECT_DOUBLE_EQ(v.stats.mean, 0.5 * (v.metric[0] + v.metric[1]));
  }
  const double gap0 = std::abs(serial.values[0].stats.mean - 100);
  const double gap1 = std::abs(serial.values[1].stats.mean - 100);
  EXPECT_EQ(serial.best, gap0 < gap1 ? "0.3" : "0.9");
  // the other value is "not distinguishable" exactly when welch's interval holds 0.
  const CalibrationValue& other = serial.values[gap0 < gap1 ? 1 : 0];
  EXPECT_EQ(serial.not_distinguishable.size(), other.against_best.distinguishable() ? 0u : 1u);
  EXPECT_TRUE(fs::exists(o.out / "calibration.png"));
  EXPECT_TRUE(
      fs::exists(o.out / "cases" / "contact.restitution=0.9" / "seed2" / "wall_forces.csv"));
  EXPECT_TRUE(fs::exists(o.out / "ensemble.csv"));
  o.out = work / "parallel";
  o.jobs = 2;
  calibrate(o);
  EXPECT_EQ(file_bytes(work / "serial" / "calibration.csv"),
            file_bytes(work / "parallel" / "calibration.csv"));
  EXPECT_EQ(file_bytes(work / "serial" / "calibration.json"),
            file_bytes(work / "parallel" / "calibration.json"));
  fs::remove_all(work);
}

}  // namespace
}  // namespace talus::campaign
