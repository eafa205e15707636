// the ensemble statistics: textbook values, a 95 % interval that holds the true mean in 95 %
// of drawn ensembles, and welch's interval of the difference of two ensembles' means.
#include "campaign/statistics.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/gaussian.h"

namespace talus::campaign {
namespace {

TEST(Statistics, StudentQuantilesMatchTheTables) {
  // two-sided 95 % points of student's t (any statistics table).
  EXPECT_NEAR(t95(1), 12.7062, 1e-4);
  EXPECT_NEAR(t95(7), 2.3646, 1e-4);
  EXPECT_NEAR(t95(30), 2.0423, 1e-4);
}

TEST(Statistics, MeanSpreadAndIntervalOfASmallSample) {
  const Statistics s = describe({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_EQ(s.n, 8u);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);  // squares sum to 32, n - 1 = 7
  EXPECT_NEAR(s.ci95_half, 2.3646 * std::sqrt(32.0 / 7.0) / std::sqrt(8.0), 1e-4);
  EXPECT_NEAR(s.cv, std::sqrt(32.0 / 7.0) / 5.0, 1e-12);
  EXPECT_EQ(s.min, 2.0);
  EXPECT_EQ(s.max, 9.0);
}

TEST(Statistics, MissingValuesAreLeftOutAndOneValueHasNoSpread) {
  const Statistics two = describe({1.0, NAN, 3.0});
  EXPECT_EQ(two.n, 2u);
  EXPECT_DOUBLE_EQ(two.mean, 2.0);
  const Statistics one = describe({4.0});
  EXPECT_EQ(one.n, 1u);
  EXPECT_EQ(one.mean, 4.0);
  EXPECT_TRUE(std::isnan(one.sd) && std::isnan(one.ci95_half) && std::isnan(one.cv));
  const Statistics none = describe({NAN});
  EXPECT_EQ(none.n, 0u);
  EXPECT_TRUE(std::isnan(none.mean));
}

TEST(Statistics, TheIntervalCoversTheTrueMeanNineteenTimesInTwenty) {
  // 4000 ensembles of 5 normal draws (mean 10, sd 3): the interval from t with 4 dof must
  // hold 10 in 95 % of them; the binomial standard error of the rate is 0.34 %.
  talus::testing::Gaussian g(20261214);
  int covered = 0;
  const int trials = 4000;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> x;
    for (int i = 0; i < 5; ++i) x.push_back(10 + 3 * g());
    const Statistics s = describe(x);
    covered += std::abs(s.mean - 10) <= s.ci95_half ? 1 : 0;
  }
  EXPECT_NEAR(static_cast<double>(covered) / trials, 0.95, 0.012);
}

TEST(Statistics, WelchsIntervalTakesTheDegreesOfFreedomRoundedDown) {
  // variances of the means 5/12 and 4/3: welch's dof 3.23, so t with 3 dof (3.1824).
  const Difference d = welch(describe({1, 2, 3, 4}), describe({2, 4, 6}));
  EXPECT_DOUBLE_EQ(d.difference, -1.5);
  EXPECT_NEAR(d.dof, 3.2347, 1e-4);
  EXPECT_NEAR(d.high - d.difference, 3.18245 * std::sqrt(1.75), 1e-4);
  EXPECT_NEAR(d.difference - d.low, d.high - d.difference, 1e-12);
}

TEST(Statistics, WelchWithoutASpreadIsTheDifferenceAloneOrUnknown) {
  const Difference flat = welch(describe({3, 3}), describe({1, 1, 1}));
  EXPECT_EQ(flat.low, 2.0);
  EXPECT_EQ(flat.high, 2.0);
  EXPECT_TRUE(std::isnan(flat.dof));
  const Difference single = welch(describe({3}), describe({1, 2}));
  EXPECT_DOUBLE_EQ(single.difference, 1.5);
  EXPECT_TRUE(std::isnan(single.low) && std::isnan(single.high));
}

TEST(Statistics, WelchsIntervalCoversTheTrueDifferenceAtLeastNineteenTimesInTwenty) {
  // 4000 pairs of ensembles, 3 draws of sd 1 against 6 of sd 4, the same mean: the rounded
  // down dof make the interval wider than welch's, so it holds 0 in at least 95 % of them
  // (the binomial standard error of the rate is 0.34 %).
  talus::testing::Gaussian g(20261221);
  int covered = 0;
  const int trials = 4000;
  for (int k = 0; k < trials; ++k) {
    std::vector<double> a, b;
    for (int i = 0; i < 3; ++i) a.push_back(g());
    for (int i = 0; i < 6; ++i) b.push_back(4 * g());
    const Difference d = welch(describe(a), describe(b));
    covered += d.low <= 0 && 0 <= d.high ? 1 : 0;
  }
  EXPECT_GE(static_cast<double>(covered) / trials, 0.945);
  EXPECT_LE(static_cast<double>(covered) / trials, 0.99);
}

}  // namespace
}  // namespace talus::campaign
