// the misfit of a calibration point: z against the seeds' spread, the mean of z^2, and draws of
// it that follow the mean's t distribution.
#include "campaign/misfit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace talus::campaign {
namespace {

TEST(Misfit, ZIsTheGapInSeedSpreadsAndTheMisfitItsMeanSquare) {
  const Statistics s = describe({9, 11, 10, 12});  // mean 10.5, sd 1.291
  EXPECT_NEAR(z_score(s, 8), 2.5 / std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_TRUE(std::isnan(z_score(describe({10}), 8)));      // one seed: no spread
  EXPECT_TRUE(std::isnan(z_score(describe({10, 10}), 8)));  // no spread either
  EXPECT_DOUBLE_EQ(misfit({1, -2, 3}), 14.0 / 3);
  EXPECT_TRUE(std::isnan(misfit({1, NAN})));
  EXPECT_TRUE(std::isnan(misfit({})));
}

TEST(Misfit, DrawsFollowTheMeansTDistributionAndRepeat) {
  // one metric, n = 5 seeds, sd 2, on its target: z* = t(4) / sqrt(5), so the misfit drawn is
  // t^2 / 5, whose median is t(4)'s 75 % quantile squared over 5: 0.7407^2 / 5 = 0.1097.
  const Statistics s = describe({8, 9, 10, 11, 12});  // mean 10, sd 1.581
  std::vector<double> d = misfit_draws({s}, {10}, 20000, 7);
  EXPECT_EQ(d, misfit_draws({s}, {10}, 20000, 7));  // the same seed, the same draws
  EXPECT_NE(d, misfit_draws({s}, {10}, 20000, 8));
  std::nth_element(d.begin(), d.begin() + 10000, d.end());
  EXPECT_NEAR(d[10000], 0.7407 * 0.7407 / 5, 0.006);
  // far off its target, the draws centre on the misfit itself.
  std::vector<double> far = misfit_draws({s}, {20}, 20000, 7);
  std::nth_element(far.begin(), far.begin() + 10000, far.end());
  EXPECT_NEAR(far[10000], misfit({z_score(s, 20)}), 0.05 * misfit({z_score(s, 20)}));
  EXPECT_TRUE(std::isnan(misfit_draws({describe({1})}, {1}, 3, 7)[0]));
}

TEST(Misfit, ShareNotWorseComparesPairedDraws) {
  EXPECT_DOUBLE_EQ(share_not_worse({1, 2, 3, 4}, {2, 2, 2, 2}), 0.5);
  EXPECT_TRUE(std::isnan(share_not_worse({1, NAN}, {2, 2})));
  // two points alike: about half the draws put either first.
  const Statistics s = describe({8, 9, 10, 11, 12});
  const double share =
      share_not_worse(misfit_draws({s}, {11}, 4000, 1), misfit_draws({s}, {11}, 4000, 2));
  EXPECT_NEAR(share, 0.5, 0.05);
}

}  // namespace
}  // namespace talus::campaign
