// two ensembles metric by metric: welch's interval of the difference of the means, a metric
// that moved is flagged, one that did not is not, and points are matched by label.
#include "campaign/ensemble_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "io/csv_table.h"

namespace talus::campaign {
namespace {

using nlohmann::json;

json point(const std::string& label, std::vector<double> peak, std::vector<double> residual) {
  return {{"label", label},
          {"metrics",
           {{"curves.F_total.peak", {{"unit", "N/m"}, {"values", peak}}},
            {"curves.F_total.residual", {{"unit", "N/m"}, {"values", residual}}}}}};
}

TEST(EnsembleCompare, AMovedMeanIsFlaggedWithWelchsIntervalAndAnUnmovedOneIsNot) {
  const json a = {{"points", {point("", {10, 12, 14}, {5, 6, 7})}}};
  const json b = {{"points", {point("other name", {20, 22, 24}, {5, 7, 6})}}};
  const EnsembleComparison c = compare_ensembles(a, b);
  ASSERT_EQ(c.rows.size(), 2u);
  const MetricDifference& peak = c.rows[0];
  EXPECT_EQ(peak.metric, "curves.F_total.peak");
  EXPECT_DOUBLE_EQ(peak.d.difference, -10);
  // sd 2 on both sides, n 3: welch's dof is 4, t = 2.7764, half width 2.7764 sqrt(8/3)
  EXPECT_NEAR(peak.d.dof, 4, 1e-12);
  EXPECT_NEAR(peak.d.low, -10 - 2.776445 * std::sqrt(8.0 / 3), 1e-5);
  EXPECT_NEAR(peak.d.high, -10 + 2.776445 * std::sqrt(8.0 / 3), 1e-5);
  EXPECT_FALSE(holds_zero(peak.d));
  EXPECT_TRUE(holds_zero(c.rows[1].d));  // the same values in another order
  EXPECT_EQ(c.differing(), 1u);
  const std::string table = comparison_table(c, "before", "after");
  EXPECT_NE(table.find("**differs**"), std::string::npos);
  EXPECT_NE(table.find("1 of 2 metrics differ"), std::string::npos);
}

TEST(EnsembleCompare, SweepsArePairedByLabelAndWhatIsInOneOnlyIsListed) {
  const json a = {{"points", {point("phi=20", {1, 2}, {1, 2}), point("phi=22", {3, 4}, {3, 4})}}};
  json b = {{"points", {point("phi=22", {3, 4}, {3, 4}), point("phi=24", {5, 6}, {5, 6})}}};
  b["points"][0]["metrics"].erase("curves.F_total.residual");
  const EnsembleComparison c = compare_ensembles(a, b);
  ASSERT_EQ(c.rows.size(), 1u);
  EXPECT_EQ(c.rows[0].point, "phi=22");
  EXPECT_EQ(c.only_in_a, (std::vector<std::string>{"phi=20", "phi=22: curves.F_total.residual"}));
  EXPECT_EQ(c.only_in_b, (std::vector<std::string>{"phi=24"}));
  EXPECT_EQ(c.differing(), 0u);
}

TEST(EnsembleCompare, OneValueASideCannotBeToldAndCountsAsNoDifference) {
  const json a = {{"points", {point("", {10}, {1, 2})}}};
  const json b = {{"points", {point("", {20}, {1, 2})}}};
  const EnsembleComparison c = compare_ensembles(a, b);
  EXPECT_TRUE(cannot_tell(c.rows[0].d));
  EXPECT_FALSE(holds_zero(c.rows[0].d));
  EXPECT_EQ(c.differing(), 0u);
  EXPECT_NE(comparison_table(c, "a", "b").find("n < 2"), std::string::npos);
}

TEST(EnsembleCompare, AFolderWithoutTablesIsNamed) {
  const auto dir = std::filesystem::temp_directory_path() / "talus_ensemble_compare_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  try {
    compare_ensemble_folders(dir, dir);
    FAIL() << "a folder without ensemble.json was compared";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir / "ensemble.json").string() + ": not there"),
              std::string::npos);
  }
  std::ofstream(dir / "ensemble.json") << "{\"plan\": {}}";
  EXPECT_THROW(compare_ensemble_folders(dir, dir), io::InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace talus::campaign
