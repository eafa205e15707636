#include "engine/restitution.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace talus {

TEST(Restitution, SolverRoundTripsInAllThreeRegimes) {
  // 0.9, 0.6, 0.3: under-damped; exp(-2): critical; 0.1, 0.05: over-damped.
  for (double eps : {0.9, 0.6, 0.3, std::exp(-2.0), 0.1, 0.05}) {
    const double zeta = damping_ratio_for_restitution(eps);
    EXPECT_NEAR(clamped_collision(zeta).restitution, eps, 1e-10) << eps;
  }
  EXPECT_LT(damping_ratio_for_restitution(0.3), 1 / std::sqrt(2.0));
  EXPECT_GT(damping_ratio_for_restitution(0.1), 1.0);
  EXPECT_NEAR(damping_ratio_for_restitution(std::exp(-2.0)), 1.0, 1e-6);
}

TEST(Restitution, ClampMakesTheTextbookFormulaOvershoot) {
  // the textbook eps = exp(-zeta pi / sqrt(1 - zeta^2)) ignores the clamp: damping solved
  // from it for 0.3 rebounds at about 0.40 under the clamp (DESIGN 1).
  const double log_eps = std::log(0.3);
  const double textbook_zeta =
      -log_eps / std::sqrt(std::numbers::pi * std::numbers::pi + log_eps * log_eps);
  EXPECT_NEAR(clamped_collision(textbook_zeta).restitution, 0.40, 0.01);
  EXPECT_GT(damping_ratio_for_restitution(0.3), textbook_zeta);  // the clamp needs more damping
}

TEST(Restitution, DurationIsShorterThanHalfPeriodAndContinuousAcrossCritical) {
  const double below = clamped_collision(1 - 1e-5).duration;
  const double above = clamped_collision(1 + 1e-5).duration;
  EXPECT_NEAR(below, 2.0, 1e-3);
  EXPECT_NEAR(above, 2.0, 1e-3);
  EXPECT_LT(clamped_collision(0.3).duration, std::numbers::pi);
  EXPECT_DOUBLE_EQ(clamped_collision(0).duration, std::numbers::pi);
}

TEST(Restitution, RejectsOutOfRange) {
  EXPECT_THROW(damping_ratio_for_restitution(0), std::invalid_argument);
  EXPECT_THROW(damping_ratio_for_restitution(1.2), std::invalid_argument);
  EXPECT_DOUBLE_EQ(damping_ratio_for_restitution(1), 0);
}

TEST(SteppedRestitution, TendsToTheClampedCollisionAsTheStepShrinks) {
  // the stepped collision's error is first order in h = omega0 dt: 2.3 % at eps 0.3, h 0.1.
  for (double eps : {0.1, 0.3, 0.9}) {
    const double zeta = damping_ratio_for_restitution(eps);
    EXPECT_NEAR(stepped_restitution(zeta, 1e-3), eps, 2e-3 * eps) << eps;
    EXPECT_LT(stepped_restitution(zeta, 0.1), eps) << eps;  // the half-step velocity lags
  }
}

TEST(SteppedRestitution, TheSolvedRatioReboundsAtEpsilonOnAverageAndNearItAtEveryPhase) {
  // measured spread over 32 phases with the entry weight: +-0.15 % of eps at h 0.1, -0.6 to
  // +0.7 % at h 0.2 (eps 0.3); without the weight it is -21 % to +3 % at eps 0.1, h 0.1.
  for (double eps : {0.1, 0.3, 0.5, 0.9}) {
    for (double h : {0.05, 0.1, 0.2}) {
      const double zeta = stepped_damping_ratio(eps, h);
      EXPECT_NEAR(stepped_restitution(zeta, h), eps, 1e-9) << eps << " " << h;
      EXPECT_LT(zeta, damping_ratio_for_restitution(eps)) << eps << " " << h;
      for (int i = 0; i < 32; ++i) {
        const double phase = (i + 0.25) / 32;
        EXPECT_NEAR(stepped_restitution(zeta, h, phase), eps, (h < 0.15 ? 0.003 : 0.02) * eps)
            << eps << " " << h << " " << phase;
      }
    }
  }
}

TEST(SteppedRestitution, TheTableInterpolatesTheSolvedRatio) {
  const DampingTable stepped = damping_table(0.3, true);
  for (double h : {0.0137, 0.137, 0.3}) {
    EXPECT_NEAR(stepped.at(h), stepped_damping_ratio(0.3, h), 5e-4 * stepped.at(h)) << h;
  }
  EXPECT_EQ(stepped.at(0), damping_ratio_for_restitution(0.3));
  EXPECT_EQ(stepped.at(5.0), stepped.at(DampingTable::h_top));  // held above the top node
  // the continuous table is the clamped collision's ratio to the last bit at any h: a run
  // under contact.dashpot = "continuous" is the law before the stepped dashpot.
  const DampingTable continuous = damping_table(0.3, false);
  for (double h : {0.0, 0.0137, 0.137, 0.9})
    EXPECT_EQ(continuous.at(h), damping_ratio_for_restitution(0.3)) << h;
}

}  // namespace talus
