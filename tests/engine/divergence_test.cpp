#include "engine/divergence.h"

#include <gtest/gtest.h>

#include <limits>

#include "engine/neighbours.h"
#include "scene.h"

namespace talus {
namespace {

TEST(Divergence, FindsNonFiniteBodiesAndDeepOverlaps) {
  World world(testing::test_model());
  BodyPose a, b;
  b.position = Vec3(0.014, 0, 0);  // 1 mm overlap of two 15 mm spheres: 13 % of a radius
  world.add_body(testing::sphere_shape, 0.015, a);
  world.add_body(testing::sphere_shape, 0.015, b);
  refresh_neighbours(world.state(), world.model());
  EXPECT_FALSE(check_divergence(world.state(), 0.2).found);
  const Divergence deep = check_divergence(world.state(), 0.1);
  EXPECT_TRUE(deep.found);
  EXPECT_NEAR(deep.overlap_ratio, 0.001 / 0.0075, 1e-9);
  world.state().bodies.velocity[1].x() = std::numeric_limits<double>::quiet_NaN();
  const Divergence nan = check_divergence(world.state(), 0.2);
  EXPECT_TRUE(nan.found);
  EXPECT_EQ(nan.body, 1u);
}

}  // namespace
}  // namespace talus
