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

}  // namespace talus
