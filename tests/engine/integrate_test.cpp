// analytic trajectories: free fall, a dyad sliding down a rough slope, a dyad at rest below
// its friction angle, a free symmetric top precessing and a spinning ball; the owed second half
// (world.h) changes no byte, nor does a sample that mixes balls and dyads.
#include "engine/integrate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "engine/contact_law.h"
#include "engine/sensors.h"
#include "scene.h"

namespace talus {
namespace {

using testing::dyad_shape;
using testing::floor_wall;
using testing::radians;
using testing::sphere_shape;
using testing::test_model;

TEST(Integrate, FreeFallIsExact) {
  Model model = test_model();
  model.gravity = Vec3(0, 0, -9.81);
  World world(model);
  BodyPose pose;
  pose.position = Vec3(0.1, 0.2, 3.0);
  pose.velocity = Vec3(1.0, 0.0, 2.0);
  world.add_body(dyad_shape, 0.015, pose);
  const double dt = 1e-4;
  world.set_time_step(dt);
  for (int i = 0; i < 5000; ++i) world.step();
  const double t = 5000 * dt;
  const Vec3& x = world.state().bodies.position[0];
  EXPECT_NEAR(x.z(), 3.0 + 2.0 * t - 0.5 * 9.81 * t * t, 1e-9);
  EXPECT_NEAR(x.x(), 0.1 + 1.0 * t, 1e-12);
  EXPECT_NEAR(world.state().bodies.velocity[0].z(), 2.0 - 9.81 * t, 1e-10);
}

// a dyad lying along the slope on a base of friction angle phi, at slope alpha.
World dyad_on_slope(double slope_deg, double friction_deg) {
  Model model = test_model(0.3);
  const double a = radians(slope_deg);
  model.gravity = 9.81 * Vec3(std::sin(a), 0, -std::cos(a));
  World world(model);
  world.set_walls({floor_wall(5.0, friction_deg)});
  const ClumpTemplate& dyad = model.shapes[dyad_shape];
  const double D = 0.015, r = dyad.member_radius[0] * D;
  const double mass = model.grain.density * dyad.volume * D * D * D;
  const double kn = series_stiffness(1e8 * 2 * r, 1e9 * 2 * r);
  BodyPose pose;
  // axis (body z) turned onto the flume x axis; resting on both members at their static overlap.
  pose.orientation = Quat(Eigen::AngleAxisd(std::numbers::pi / 2, Vec3::UnitY()));
  pose.position = Vec3(0, 0, r - mass * 9.81 * std::cos(a) / (2 * kn));
  world.add_body(dyad_shape, D, pose);
  world.set_time_step(2e-6);
  return world;
}

TEST(Integrate, DyadSlidesDownARoughSlopeAtTheCoulombAcceleration) {
  World world = dyad_on_slope(30, 15);
  const double expected =
      9.81 * (std::sin(radians(30)) - std::cos(radians(30)) * std::tan(radians(15)));
  for (int i = 0; i < 25000; ++i) world.step();  // 0.05 s: the start-up transient
  const double v1 = world.state().bodies.velocity[0].x(), t1 = world.state().time;
  for (int i = 0; i < 50000; ++i) world.step();
  const double v2 = world.state().bodies.velocity[0].x(), t2 = world.state().time;
  EXPECT_NEAR((v2 - v1) / (t2 - t1), expected, 0.01 * expected);
  // it slid without tumbling: still lying on the base with its axis along x.
  const Vec3 axis = world.state().bodies.orientation[0] * Vec3::UnitZ();
  EXPECT_NEAR(std::abs(axis.x()), 1.0, 1e-3);
}

TEST(Integrate, DyadStaysAtRestBelowItsFrictionAngle) {
  World world = dyad_on_slope(10, 15);
  const Vec3 start = world.state().bodies.position[0];
  for (int i = 0; i < 100000; ++i) world.step();  // 0.2 s
  EXPECT_LT((world.state().bodies.position[0] - start).norm(), 1e-5);
  EXPECT_LT(world.state().bodies.velocity[0].norm(), 1e-4);
}

TEST(Integrate, FreeSymmetricTopPrecessesAtTheAnalyticRateAndKeepsItsEnergy) {
  World world(test_model());
  BodyPose pose;
  // spin mostly about the symmetry axis (body z), tilted: omega in the x-z plane.
  pose.angular_velocity = Vec3(3.0, 0.0, 20.0);
  world.add_body(dyad_shape, 0.015, pose);
  const auto& b = world.state().bodies;
  const Vec3 L = b.angular_momentum[0];
  const double I1 = b.inertia[0].x();
  const double rate = L.norm() / I1;  // rad/s of the symmetry axis about L
  const double energy0 = kinetic_energy(world.state()).rotational;
  const Vec3 e_L = L.normalized();
  const Vec3 ref = (Vec3::UnitZ() - e_L * e_L.z()).normalized();
  const Vec3 ref2 = e_L.cross(ref);
  const double dt = 1e-5;
  world.set_time_step(dt);
  double unwrapped = 0, previous = 0;
  const int steps = static_cast<int>(2 * 2 * std::numbers::pi / rate / dt);  // two turns
  for (int i = 0; i < steps; ++i) {
    world.step();
    const Vec3 axis = b.orientation[0] * Vec3::UnitZ();
    const double angle = std::atan2(axis.dot(ref2), axis.dot(ref));
    double delta = angle - previous;
    if (delta > std::numbers::pi) delta -= 2 * std::numbers::pi;
    if (delta < -std::numbers::pi) delta += 2 * std::numbers::pi;
    unwrapped += delta;
    previous = angle;
    // the cone angle about L is constant.
    ASSERT_NEAR(axis.dot(e_L), (Vec3::UnitZ()).dot(e_L), 1e-9);
  }
  EXPECT_NEAR(unwrapped / (steps * dt), rate, 1e-4 * rate);
  EXPECT_NEAR(kinetic_energy(world.state()).rotational, energy0, 1e-9 * energy0);
}

// a free ball turns about its fixed momentum at |L| / I: after t its orientation is the turn by
// omega t of the start. slow (the series) and fast (phi = 0.15 a half step: libm).
TEST(Integrate, FreeBallTurnsAtOmegaAndItsMemberIsItsCentre) {
  for (const double spin : {20.0, 300.0}) {
    World world(test_model());
    BodyPose pose;
    pose.position = Vec3(0.1, -0.2, 0.3);
    pose.velocity = Vec3(0.5, 0.25, -1.0);
    pose.orientation = Quat(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
    const Vec3 omega = spin * Vec3(0.3, -0.2, 0.9).normalized();
    pose.angular_velocity = omega;
    world.add_body(sphere_shape, 0.015, pose);
    const double dt = 1e-3;
    world.set_time_step(dt);
    const int steps = 500;
    for (int i = 0; i < steps; ++i) world.step();
    const auto& b = world.state().bodies;
    const auto& s = world.state().spheres;
    const double t = steps * dt;
    const Quat expected =
        Quat(Eigen::AngleAxisd(omega.norm() * t, omega.normalized())) * pose.orientation;
    EXPECT_LT(b.orientation[0].angularDistance(expected), 1e-11) << "spin " << spin;
    EXPECT_LT((b.angular_velocity[0] - omega).norm(), 1e-12 * spin) << "spin " << spin;
    EXPECT_LT((b.position[0] - (pose.position + t * pose.velocity)).norm(), 1e-12);
    EXPECT_EQ(s.position[0], b.position[0]);  // the member is the body, bit for bit
    EXPECT_EQ(s.velocity[0], b.velocity[0]);
  }
}

// 40 bodies far apart, spinning onto a rough floor (each touches the floor alone, and the spin
// enters its friction): balls and dyads in turn in one world, and each kind in a world of its
// own. every body's arithmetic is its own, whichever bodies share its block of the integrator,
// so each ends with the same bits in both, damped or not.
World spinning_onto_a_floor(bool balls, bool dyads, double damping) {
  Model model = test_model();
  model.gravity = Vec3(2.0, 0, -9.81);
  World world(model);
  world.set_walls({floor_wall(5.0, 25)});
  for (int i = 0; i < 40; ++i) {
    const bool ball = i % 2 == 0;
    if ((ball && !balls) || (!ball && !dyads)) continue;
    BodyPose pose;
    pose.position = Vec3(0.2 * (i % 8), 0.2 * (i / 8), 0.02);
    pose.orientation = Quat(Eigen::AngleAxisd(0.3 * i, Vec3(1, 0.2 * i, 0.5).normalized()));
    pose.velocity = Vec3(0.01 * i, -0.02, -0.5);
    pose.angular_velocity = Vec3(40.0 - 3 * i, 15.0 * i, 60.0);
    world.add_body(ball ? sphere_shape : dyad_shape, 0.012 + 0.0002 * i, pose);
  }
  world.set_time_step(2e-6);
  world.set_numerical_damping(damping);
  return world;
}

TEST(Integrate, BallsAndDyadsSideBySideEndWithTheBitsEachHasAlone) {
  for (const double damping : {0.0, 0.3}) {
    World mixed = spinning_onto_a_floor(true, true, damping);
    World balls = spinning_onto_a_floor(true, false, damping),
          dyads = spinning_onto_a_floor(false, true, damping);
    long touching = 0;  // floor contacts summed over the steps of the mixed world
    for (int i = 0; i < 30000; ++i) {
      mixed.step(), balls.step(), dyads.step();
      for (const std::uint8_t c : mixed.state().wall_pairs.touching) touching += c;
    }
    const BodyArrays& m = mixed.state().bodies;
    int compared = 0;
    for (const World* alone : {&balls, &dyads}) {
      const BodyArrays& a = alone->state().bodies;
      for (size_t k = 0; k < a.size(); ++k) {
        // the body added k-th to its own world was added 2k-th (balls) or 2k+1-th to the mixed
        const Index id = 2 * a.id[k] + (alone == &dyads ? 1 : 0);
        size_t j = 0;
        while (j < m.size() && m.id[j] != id) ++j;
        ASSERT_LT(j, m.size());
        EXPECT_EQ(m.position[j], a.position[k]) << "body " << id << " damping " << damping;
        EXPECT_EQ(m.velocity[j], a.velocity[k]) << "body " << id;
        EXPECT_EQ(m.angular_momentum[j], a.angular_momentum[k]) << "body " << id;
        EXPECT_EQ(m.angular_velocity[j], a.angular_velocity[k]) << "body " << id;
        EXPECT_EQ(m.orientation[j].coeffs(), a.orientation[k].coeffs()) << "body " << id;
        ++compared;
      }
    }
    EXPECT_EQ(compared, 40);
    // on average each body some 100 steps on the floor (an impact lasts ~25): the spins went
    // through friction and so into the trajectories
    EXPECT_GT(touching, 40 * 100) << "the bodies came down onto the floor";
  }
}

// eight tumbling dyads dropped in a pile on a floor, stepped with or without a look at the
// state after every step: a look completes the owed second half on its own, the next step
// then does its first half alone; without, the two halves share one pass. the bytes of every
// body array must not tell them apart, damped (settling) or not.
World tumbling_pile(double damping) {
  Model model = test_model(0.3);
  model.gravity = Vec3(3.0, 0, -9.0);
  World world(model);
  world.set_walls({floor_wall(2.0, 25)});
  for (int i = 0; i < 8; ++i) {
    BodyPose pose;
    pose.position = Vec3(0.012 * (i % 4), 0.011 * (i / 4), 0.008 + 0.013 * i);
    pose.orientation = Quat(Eigen::AngleAxisd(0.7 * i, Vec3(1, 0.3 * i, 0.5).normalized()));
    pose.velocity = Vec3(0.1 * i, -0.05, -0.2);
    pose.angular_velocity = Vec3(5.0 - i, 2.0 * i, 3.0);
    world.add_body(dyad_shape, 0.012 + 0.001 * i, pose);
  }
  world.set_time_step(2e-6);
  world.set_numerical_damping(damping);
  return world;
}

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

TEST(Integrate, LookingAtTheStateBetweenStepsChangesNoByte) {
  for (const double damping : {0.0, 0.3}) {
    World looked = tumbling_pile(damping), left = tumbling_pile(damping);
    double fastest = 0;
    for (int i = 0; i < 20000; ++i) {
      looked.step();
      for (const Vec3& v : looked.state().bodies.velocity) fastest = std::max(fastest, v.norm());
      left.step();
    }
    const BodyArrays &a = looked.state().bodies, &b = left.state().bodies;
    EXPECT_GT(fastest, 0.2);  // the pile moved: the kicks did something
    EXPECT_EQ(looked.state().step, left.state().step);
    EXPECT_TRUE(same_bytes(a.position, b.position)) << "damping " << damping;
    EXPECT_TRUE(same_bytes(a.velocity, b.velocity)) << "damping " << damping;
    EXPECT_TRUE(same_bytes(a.orientation, b.orientation)) << "damping " << damping;
    EXPECT_TRUE(same_bytes(a.angular_momentum, b.angular_momentum)) << "damping " << damping;
    EXPECT_TRUE(same_bytes(a.angular_velocity, b.angular_velocity)) << "damping " << damping;
    EXPECT_TRUE(same_bytes(a.force, b.force)) << "damping " << damping;
  }
}

}  // namespace
}  // namespace talus
