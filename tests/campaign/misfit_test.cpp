// the misfit of a calibration point: z against the seeds' spread (the point's own or pooled),
// the mean of z^2, and draws of it that follow the mean's t distribution.
#include "campaign/misfit.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace talus::campaign {
namespace {

double own_z(const Statistics& s, double target) {
  return z_score(s.mean, own_spread(s), target);
}

std::vector<double> own_draws(const Statistics& s, double target, int draws, std::uint64_t seed) {
  return misfit_draws({s}, {own_spread(s)}, {target}, draws, seed);
}

TEST(Misfit, ZIsTheGapInSeedSpreadsAndTheMisfitItsMeanSquare) {
  const Statistics s = describe({9, 11, 10, 12});  // mean 10.5, sd 1.291
  EXPECT_NEAR(own_z(s, 8), 2.5 / std::sqrt(5.0 / 3.0), 1e-12);
  EXPECT_EQ(own_spread(s).dof, 3u);
  EXPECT_TRUE(std::isnan(own_z(describe({10}), 8)));      // one seed: no spread
  EXPECT_TRUE(std::isnan(own_z(describe({10, 10}), 8)));  // no spread either
  EXPECT_DOUBLE_EQ(misfit({1, -2, 3}), 14.0 / 3);
  EXPECT_TRUE(std::isnan(misfit({1, NAN})));
  EXPECT_TRUE(std::isnan(misfit({})));
}

TEST(Misfit, ThePooledSpreadWeighsEachPointByItsDegreesOfFreedom) {
  // sd 1 over 4 seeds (3 dof), sd 2 over 2 seeds (1 dof); a point of one seed adds nothing.
  const Statistics a = describe({-1.5, -0.5, 0.5, 1.5}), b = describe({0, 2.0 * std::sqrt(2.0)});
  ASSERT_NEAR(a.sd, std::sqrt(5.0 / 3.0), 1e-12);
  ASSERT_NEAR(b.sd, 2.0, 1e-12);
  const Spread p = pooled_spread({a, b, describe({7})});
  EXPECT_EQ(p.dof, 4u);
  EXPECT_NEAR(p.sd, std::sqrt((3 * 5.0 / 3.0 + 1 * 4.0) / 4), 1e-12);
  EXPECT_TRUE(std::isnan(pooled_spread({describe({7})}).sd));
}

TEST(Misfit, DrawsFollowTheMeansTDistributionAndRepeat) {
  // one metric, n = 5 seeds, on its target: z* = t(4) / sqrt(5), so the misfit drawn is
  // t^2 / 5, whose median is t(4)'s 75 % quantile squared over 5: 0.7407^2 / 5 = 0.1097.
  const Statistics s = describe({8, 9, 10, 11, 12});  // mean 10, sd 1.581
  std::vector<double> d = own_draws(s, 10, 20000, 7);
  EXPECT_EQ(d, own_draws(s, 10, 20000, 7));  // the same seed, the same draws
  EXPECT_NE(d, own_draws(s, 10, 20000, 8));
  std::nth_element(d.begin(), d.begin() + 10000, d.end());
  EXPECT_NEAR(d[10000], 0.7407 * 0.7407 / 5, 0.006);
  // far off its target, the draws centre on the misfit itself.
  std::vector<double> far = own_draws(s, 20, 20000, 7);
  std::nth_element(far.begin(), far.begin() + 10000, far.end());
  EXPECT_NEAR(far[10000], misfit({own_z(s, 20)}), 0.05 * misfit({own_z(s, 20)}));
  EXPECT_TRUE(std::isnan(own_draws(describe({1}), 1, 3, 7)[0]));
  // with many degrees of freedom, t is a normal: the median of z^2 / ... is 0.6745^2 / 5.
  std::vector<double> wide = misfit_draws({s}, {Spread{s.sd, 1000}}, {10}, 20000, 7);
  std::nth_element(wide.begin(), wide.begin() + 10000, wide.end());
  EXPECT_NEAR(wide[10000], 0.6745 * 0.6745 / 5, 0.006);
}

TEST(Misfit, ShareNotWorseComparesPairedDraws) {
  EXPECT_DOUBLE_EQ(share_not_worse({1, 2, 3, 4}, {2, 2, 2, 2}), 0.5);
  EXPECT_TRUE(std::isnan(share_not_worse({1, NAN}, {2, 2})));
  // two points alike: about half the draws put either first.
  const Statistics s = describe({8, 9, 10, 11, 12});
  EXPECT_NEAR(share_not_worse(own_draws(s, 11, 4000, 1), own_draws(s, 11, 4000, 2)), 0.5, 0.05);
}

}  // namespace
}  // namespace talus::campaign
