#include "engine/clump_template.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace talus {
namespace {

TEST(ClumpTemplate, DyadHasTheUnionVolumeOfItsGrain) {
  const ClumpTemplate dyad = dyad_template();
  const double R = std::cbrt(2.0 / 27.0);  // V = 9 pi R^3 / 4 = pi / 6
  ASSERT_EQ(dyad.member_radius.size(), 2u);
  EXPECT_NEAR(dyad.member_radius[0], R, 1e-12);
  EXPECT_NEAR(dyad.member_radius[1], R, 1e-12);
  EXPECT_NEAR(dyad.volume, std::numbers::pi / 6, 1e-14);
  // centres R apart, symmetric about the centre of mass, on the body z axis.
  EXPECT_NEAR(dyad.member_offset[1].z() - dyad.member_offset[0].z(), R, 1e-12);
  EXPECT_NEAR(dyad.member_offset[0].z() + dyad.member_offset[1].z(), 0, 1e-14);
  EXPECT_NEAR(dyad.bounding_radius, 1.5 * R, 1e-12);
}

TEST(ClumpTemplate, DyadPrincipalInertiasMatchTheClosedForm) {
  // integrating the solid of revolution by hand: I_axis = 17/40 M R^2, I_perp = 59/80 M R^2.
  const ClumpTemplate dyad = dyad_template();
  const double R = dyad.member_radius[0];
  const double mass_per_density = dyad.volume;
  EXPECT_NEAR(dyad.inertia_per_density.z() / (mass_per_density * R * R), 17.0 / 40.0, 1e-12);
  EXPECT_NEAR(dyad.inertia_per_density.x() / (mass_per_density * R * R), 59.0 / 80.0, 1e-12);
  EXPECT_NEAR(dyad.inertia_per_density.y(), dyad.inertia_per_density.x(), 1e-15);
}

TEST(ClumpTemplate, SphereIsTwoFifthsMrSquared) {
  const ClumpTemplate s = sphere_template();
  EXPECT_NEAR(s.member_radius[0], 0.5, 1e-14);
  const double m = std::numbers::pi / 6;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(s.inertia_per_density[c], 0.4 * m * 0.25, 1e-14);
}

TEST(ClumpTemplate, UnequalChainCountsOverlapsOnce) {
  // radii 1 and 2, centres 2 apart: lens volume by the two-sphere cap formula.
  const ClumpTemplate t = collinear_template("pear", {1.0, 2.0}, {0.0, 2.0});
  const double r1 = 1, r2 = 2, d = 2;
  const double lens = std::numbers::pi * std::pow(r1 + r2 - d, 2) *
                      (d * d + 2 * d * (r1 + r2) - 3 * (r1 - r2) * (r1 - r2)) / (12 * d);
  const double raw = 4.0 / 3.0 * std::numbers::pi * (1 + 8) - lens;
  const double scale = std::cbrt((std::numbers::pi / 6) / raw);
  EXPECT_NEAR(t.member_radius[1], 2 * scale, 1e-12);
}

TEST(ClumpTemplate, RejectsMembersThatDoNotTouch) {
  EXPECT_THROW(collinear_template("apart", {1.0, 1.0}, {0.0, 2.5}), std::invalid_argument);
}

}  // namespace
}  // namespace talus
