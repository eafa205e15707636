// sensor bins on a wall and the force balance of a settled pile.
#include "engine/sensors.h"

#include <gtest/gtest.h>

#include <cmath>

#include "scene.h"

namespace talus {
namespace {

using testing::dyad_shape;
using testing::floor_wall;
using testing::radians;
using testing::sphere_shape;
using testing::test_model;

// an end wall x = 0.5 facing -x, 0.3 wide and 0.35 tall, with six 5 cm bins up z.
Wall end_wall() {
  Wall w;
  w.name = "end";
  w.origin = Vec3(0.5, 0.3, 0);
  w.edge_u = Vec3(0, -0.3, 0);
  w.edge_v = Vec3(0, 0, 0.35);
  return w;
}

// a sphere pressed onto the end wall by gravity along +x, centred at height z.
struct SeamResult {
  int loaded_bin = -1;
  double load = 0;    // N, mean over the last steps
  double weight = 0;  // N
  int contacts = 0;
};

SeamResult sphere_on_seam(double z) {
  Model model = test_model(0.3);
  model.gravity = Vec3(9.81, 0, 0);
  World world(model);
  world.set_walls({end_wall()}, {rectangle_sensor("end", 0, end_wall(), 6, 0.05)});
  const double D = 0.015;
  BodyPose pose;
  pose.position = Vec3(0.5 - D / 2 + 1e-6, 0.15, z);
  world.add_body(sphere_shape, D, pose);
  world.set_time_step(2e-6);
  for (int i = 0; i < 50000; ++i) world.step();
  world.sensors().reset();
  for (int i = 0; i < 10000; ++i) world.step();
  SeamResult r;
  r.weight = world.state().bodies.mass[0] * 9.81;
  const auto& bins = world.sensors().reading[0].bin_load;
  for (int b = 0; b < 6; ++b) {
    if (bins[b] != 0) {
      EXPECT_EQ(r.loaded_bin, -1) << "two bins loaded";
      r.loaded_bin = b;
      r.load = bins[b] / world.sensors().steps;
    }
  }
  const auto& pairs = world.state().wall_pairs;
  for (size_t k = 0; k < pairs.size(); ++k) r.contacts += pairs.force[k].norm() > 0;
  return r;
}

TEST(Sensors, SphereAcrossASeamLoadsOnlyTheSegmentHoldingItsContactPoint) {
  const SeamResult above = sphere_on_seam(0.0501);
  EXPECT_EQ(above.contacts, 1);
  EXPECT_EQ(above.loaded_bin, 1);
  EXPECT_NEAR(above.load, above.weight, 1e-3 * above.weight);
  const SeamResult below = sphere_on_seam(0.0499);
  EXPECT_EQ(below.loaded_bin, 0);
  EXPECT_NEAR(below.load, below.weight, 1e-3 * below.weight);
}

TEST(Sensors, SettledPileIsInForceBalance) {
  Model model = test_model(0.3);
  model.grain.young_modulus = 1e7;  // softer grains: a larger step, a shorter test
  const double a = radians(30);
  model.gravity = 9.81 * Vec3(std::sin(a), 0, -std::cos(a));
  World world(model);
  // a 10 x 10 cm box: floor, four sides.
  auto side = [](Vec3 origin, Vec3 u, Vec3 v) { return testing::rectangle_wall(origin, u, v, 15); };
  world.set_walls({floor_wall(0.05, 25), side({-0.05, -0.05, 0}, {0, 0.1, 0}, {0, 0, 0.3}),
                   side({0.05, 0.05, 0}, {0, -0.1, 0}, {0, 0, 0.3}),
                   side({0.05, -0.05, 0}, {-0.1, 0, 0}, {0, 0, 0.3}),
                   side({-0.05, 0.05, 0}, {0.1, 0, 0}, {0, 0, 0.3})});
  for (int i = 0; i < 64; ++i) {
    BodyPose pose;
    pose.position =
        Vec3(-0.035 + 0.023 * (i % 4), -0.035 + 0.023 * ((i / 4) % 4), 0.012 + 0.022 * (i / 16));
    pose.orientation = Quat(Eigen::AngleAxisd(0.7 * i, Vec3(0.3, 1, 0.1).normalized()));
    world.add_body(dyad_shape, 0.012 + 0.0005 * (i % 7), pose);
  }
  world.set_time_step(1.2e-5);
  world.set_numerical_damping(0.3);
  for (int i = 0; i < 100000; ++i) world.step();  // 1.2 s
  world.set_numerical_damping(0.0);
  for (int i = 0; i < 2000; ++i) world.step();
  const State& s = world.state();
  Vec3 weight = Vec3::Zero();
  for (size_t i = 0; i < s.bodies.size(); ++i) weight += s.bodies.mass[i] * model.gravity;
  Vec3 walls = Vec3::Zero();
  for (size_t k = 0; k < s.wall_pairs.size(); ++k) walls += s.wall_pairs.force[k];
  double fastest = 0;
  for (const Vec3& v : s.bodies.velocity) fastest = std::max(fastest, v.norm());
  EXPECT_LT(fastest, 0.01);
  EXPECT_LT((walls + weight).norm(), 0.01 * weight.norm());
}

}  // namespace
}  // namespace talus
