#include "flume/geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "engine/world.h"

namespace talus::flume {
namespace {

using scenario::ScenarioSpec;
using scenario::standard_gravity;

double radians(double degrees) {
  return degrees * std::numbers::pi / 180;
}

// one dyad lying axis-downslope on the flume's base, from rest: its downslope acceleration
// between 0.1 and 0.3 s (m/s^2), with the flume's own walls and model.
double sliding_acceleration(const ScenarioSpec& spec) {
  World world(flume_model(spec));
  world.set_walls(flow_walls(spec));
  const double d = 0.015, r = d * std::cbrt(2.0 / 27.0);  // the dyad's member radius
  BodyPose pose;
  pose.position = Vec3(0.5, 0.5 * sections(spec).flume.width, r);
  pose.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));  // z -> x
  world.add_body(0, d, pose);
  const double dt = 1e-5;  // s: some 40 steps a contact period against the base
  world.set_time_step(dt);
  double v1 = 0;
  for (int i = 1; i <= 30000; ++i) {
    world.step();
    if (i == 10000) v1 = world.state().bodies.velocity[0].x();
  }
  return (world.state().bodies.velocity[0].x() - v1) / 0.2;
}

// one default for each contact setting: a scenario that names none runs the engine's own.
TEST(Flume, TheScenariosContactDefaultsAreTheEnginesOwn) {
  const Model m = flume_model(ScenarioSpec{});
  const ContactSettings engine;
  EXPECT_EQ(m.contact.dashpot, engine.dashpot);
  EXPECT_EQ(m.contact.damping_mass, engine.damping_mass);
  EXPECT_EQ(m.contact.restitution, engine.restitution);
  EXPECT_EQ(m.contact.tangential_ratio, engine.tangential_ratio);
}

TEST(Flume, MinRuleGivesTheBaseTheGrainsAngleWhenItIsTheSmaller) {
  ScenarioSpec spec;
  sections(spec).flume.slope_deg = 40;
  spec.grain.friction_deg = 18;
  const double g = standard_gravity, a = radians(40);
  spec.contact.friction_rule = "min";
  EXPECT_NEAR(sliding_acceleration(spec), g * (std::sin(a) - std::cos(a) * std::tan(radians(18))),
              1e-3 * g);
  spec.contact.friction_rule = "own";  // the base's 25 degrees
  EXPECT_NEAR(sliding_acceleration(spec), g * (std::sin(a) - std::cos(a) * std::tan(radians(25))),
              1e-3 * g);
}

TEST(Flume, MinRuleTakesTheSmallerAngleOfEachWall) {
  ScenarioSpec spec;
  spec.grain.friction_deg = 18;
  spec.contact.friction_rule = "min";
  const std::vector<Wall> walls = flow_walls(spec);
  EXPECT_EQ(walls[base_wall].material.friction_deg, 18);       // 25 in the flume
  EXPECT_EQ(walls[near_side_wall].material.friction_deg, 15);  // below the grain's
  EXPECT_EQ(walls[end_wall].material.friction_deg, 18);        // 21 in the flume
  spec.contact.friction_rule = "own";
  EXPECT_EQ(flow_walls(spec)[base_wall].material.friction_deg, 25);
}

}  // namespace
}  // namespace talus::flume
