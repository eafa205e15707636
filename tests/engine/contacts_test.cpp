// head-on impacts through the whole step: the rebound at epsilon and the contact duration of
// the clamped law (DESIGN 1), sphere-sphere, sphere-wall and a dyad axis-first on a wall.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/contact_kernels.h"
#include "engine/contact_law.h"
#include "engine/gather.h"
#include "engine/integrate.h"
#include "engine/neighbours.h"
#include "engine/restitution.h"
#include "engine/time_step.h"
#include "scene.h"

namespace talus {
namespace {

using testing::dyad_shape;
using testing::floor_wall;
using testing::sphere_shape;
using testing::test_model;

constexpr double diameter = 0.015;  // m
constexpr double speed = 0.5;       // m/s, approach

struct Impact {
  double restitution;
  double duration;  // s, force non-zero
  double dt;        // s
  double omega0;    // rad/s of the contact, sqrt(k_n / m_eff)
};

constexpr double gap = 1e-4;  // m, closed at the approach speed: the first touch is at gap / speed

// how an impact is stepped: the world's own step (its model's law) by default.
using Stepper = void (*)(World&);
void world_step(World& world) {
  world.step();
}

// World::step's stages (sensors aside) with a law of the caller's choice: the real kernels
// built for a law that ContactLawKind does not list. the bodies start apart and gravity is
// zero, so the first step needs no zero-dt pass for the initial forces.
template <class Law>
void law_step(World& world) {
  State& s = world.state();
  const double dt = world.time_step();
  typename Law::Constants law = Law::constants(world.model());  // as a world makes its own
  law.dt = dt;
  integrate_first_half(s, dt, 0);
  if (neighbours_need_refresh(s, world.model())) {
    refresh_neighbours(s, world.model());
    set_pair_constants<Law>(s, law);
  }
  sphere_sphere_forces<Law>(s, law, dt);
  sphere_wall_forces<Law>(s, law, dt);
  gather_forces(s, world.model().gravity);
  integrate_second_half(s, dt, 0);
  ++s.step;
  s.time += dt;
}

// steps until the bodies separate; returns rebound/approach of the normal relative speed and
// the duration from the exact first touch to the middle of the step bracketing the last force.
Impact run_impact(World& world, double omega0, double dt_factor, bool against_wall, Stepper step) {
  const double dt = dt_factor / omega0;
  world.set_time_step(dt);
  auto relative_speed = [&] {
    const auto& v = world.state().bodies.velocity;
    return against_wall ? v[0].z() : v[1].x() - v[0].x();
  };
  const double before = relative_speed();
  double last_force_time = 0;
  bool touched = false;
  for (long i = 0; i < 200000; ++i) {
    step(world);
    const auto& s = world.state();
    if (sphere_load(s, 0).force.norm() > 0) {
      touched = true;
      last_force_time = s.time;
    } else if (touched) {
      break;
    }
  }
  const double duration = last_force_time + 0.5 * dt - gap / speed;
  return {-relative_speed() / before, duration, dt, omega0};
}

Impact sphere_pair_impact(double eps, double dt_factor, Stepper step = world_step) {
  World world(test_model(eps));
  BodyPose left, right;
  left.position = Vec3(0, 0, 0);
  left.velocity = Vec3(speed / 2, 0, 0);
  right.position = Vec3(diameter + gap, 0, 0);
  right.velocity = Vec3(-speed / 2, 0, 0);
  world.add_body(sphere_shape, diameter, left);
  world.add_body(sphere_shape, diameter, right);
  const auto& s = world.state();
  const double kn = series_stiffness(s.spheres.stiffness[0], s.spheres.stiffness[1]);
  const double m_eff = s.bodies.mass[0] / 2;
  return run_impact(world, std::sqrt(kn / m_eff), dt_factor, false, step);
}

Impact sphere_wall_impact(double eps, double dt_factor, Stepper step = world_step) {
  World world(test_model(eps));
  world.set_walls({floor_wall()});
  BodyPose pose;
  pose.position = Vec3(0, 0, diameter / 2 + 1e-4);
  pose.velocity = Vec3(0, 0, -speed);
  world.add_body(sphere_shape, diameter, pose);
  const auto& s = world.state();
  const double kn = series_stiffness(s.spheres.stiffness[0], 1e9 * diameter);
  return run_impact(world, std::sqrt(kn / s.bodies.mass[0]), dt_factor, true, step);
}

Impact dyad_wall_impact(double eps, DampingMass damping, double dt_factor) {
  World world(test_model(eps, damping));
  world.set_walls({floor_wall()});
  BodyPose pose;  // identity orientation: the dyad's axis is z, axis-first onto the floor
  const ClumpTemplate& dyad = world.model().shapes[dyad_shape];
  pose.position = Vec3(0, 0, dyad.bounding_radius * diameter + 1e-4);
  pose.velocity = Vec3(0, 0, -speed);
  world.add_body(dyad_shape, diameter, pose);
  const auto& s = world.state();
  const double kn = series_stiffness(s.spheres.stiffness[0], 1e9 * 2 * s.spheres.radius[0]);
  return run_impact(world, std::sqrt(kn / s.bodies.mass[0]), dt_factor, true, world_step);
}

class Epsilon : public ::testing::TestWithParam<double> {};

// the law sees half-step velocities: its dashpot lags the overlap by dt/2, which shortens the
// contact by a number of STEPS that does not shrink with dt and grows as epsilon falls
// (measured at C_dt 0.002: -0.8 steps at 0.3, -1.2 sphere-sphere and -1.7 sphere-wall at 0.1).
// within one step from 0.3 up; two steps at 0.1.
double duration_tolerance_steps(double eps) {
  return eps < 0.2 ? 2.0 : 1.0;
}

TEST_P(Epsilon, SphereSphereReboundsAtEpsilonAndLastsTheClosedForm) {
  const double eps = GetParam();
  const Impact fine = sphere_pair_impact(eps, 0.002);
  EXPECT_NEAR(fine.restitution, eps, 0.01 * eps);
  const double closed =
      clamped_collision(damping_ratio_for_restitution(eps)).duration / fine.omega0;
  EXPECT_NEAR(fine.duration, closed, duration_tolerance_steps(eps) * fine.dt);
  std::printf("sphere-sphere eps %.2f: duration %+.2f steps from the closed form\n", eps,
              (fine.duration - closed) / fine.dt);
  const Impact coarse = sphere_pair_impact(eps, 0.1);
  std::printf("sphere-sphere eps %.2f: %.4f at C_dt 0.002, %.4f (%+.2f %%) at the default 0.1\n",
              eps, fine.restitution, coarse.restitution, 100 * (coarse.restitution / eps - 1));
}

TEST_P(Epsilon, SphereWallReboundsAtEpsilonAndLastsTheClosedForm) {
  const double eps = GetParam();
  const Impact fine = sphere_wall_impact(eps, 0.002);
  EXPECT_NEAR(fine.restitution, eps, 0.01 * eps);
  const double closed =
      clamped_collision(damping_ratio_for_restitution(eps)).duration / fine.omega0;
  EXPECT_NEAR(fine.duration, closed, duration_tolerance_steps(eps) * fine.dt);
  std::printf("sphere-wall eps %.2f: duration %+.2f steps from the closed form\n", eps,
              (fine.duration - closed) / fine.dt);
  const Impact coarse = sphere_wall_impact(eps, 0.1);
  std::printf("sphere-wall eps %.2f: %.4f at C_dt 0.002, %.4f (%+.2f %%) at the default 0.1\n", eps,
              fine.restitution, coarse.restitution, 100 * (coarse.restitution / eps - 1));
}

INSTANTIATE_TEST_SUITE_P(Impacts, Epsilon, ::testing::Values(0.1, 0.3, 0.6, 0.9));

TEST(DyadImpact, BodyDampingMassReboundsAtEpsilon) {
  EXPECT_NEAR(dyad_wall_impact(0.3, DampingMass::body, 0.002).restitution, 0.3, 0.003);
}

TEST(DyadImpact, MemberDampingMassReboundsHigherAsInYade) {
  // yade 2023.02a gives 0.378 for this fall onto a massive box (DESIGN 1).
  EXPECT_NEAR(dyad_wall_impact(0.3, DampingMass::member, 0.002).restitution, 0.377, 0.00377);
}

// a law of the test's own (law.h): a linear spring, no dashpot, no tangential spring, no
// friction. elastic, so a head-on collision rebounds at 1 whatever the model's restitution.
struct ElasticLaw {
  struct Constants : LawShared {};
  static Constants constants(const Model&) { return {}; }
  struct Pair {
    double normal_stiffness;  // unit: N/m
  };
  static Pair pair(double k_a, double k_b, double, const Constants&) {
    return {series_stiffness(k_a, k_b)};
  }
  static void force(const double n[3], double overlap, const double[3], const Pair& pair,
                    const Constants&, double, double, double spring[3], double force[3]) {
    const double fn = std::max(0.0, pair.normal_stiffness * overlap);
    for (int c = 0; c < 3; ++c) {
      spring[c] = 0;
      force[c] = fn * n[c];
    }
  }
};
static_assert(ContactLawType<ElasticLaw>);

// the seam: the same kernels, stepped by law_step, rebound at epsilon with the visco-elastic
// law (so law_step is World::step) and at 1 with the elastic one.
TEST(LawSeam, ElasticLawReboundsAtOneThroughTheKernels) {
  EXPECT_NEAR(sphere_pair_impact(0.3, 0.002, law_step<ViscoElasticLaw>).restitution, 0.3, 0.003);
  EXPECT_NEAR(sphere_wall_impact(0.3, 0.002, law_step<ViscoElasticLaw>).restitution, 0.3, 0.003);
  const double pair = sphere_pair_impact(0.3, 0.002, law_step<ElasticLaw>).restitution;
  const double wall = sphere_wall_impact(0.3, 0.002, law_step<ElasticLaw>).restitution;
  EXPECT_NEAR(pair, 1.0, 1e-3);
  EXPECT_NEAR(wall, 1.0, 1e-3);
  std::printf("elastic law: rebound %.6f sphere-sphere, %.6f sphere-wall\n", pair, wall);
}

TEST(LawSeam, LawStepIsTheWorldsStep) {
  // byte for byte: the same stages in the same order as World::step for the model's law.
  const Impact world = sphere_pair_impact(0.3, 0.1);
  const Impact seam = sphere_pair_impact(0.3, 0.1, law_step<ViscoElasticLaw>);
  EXPECT_EQ(world.restitution, seam.restitution);
  EXPECT_EQ(world.duration, seam.duration);
}

TEST(ContactLaw, CoulombLimitCapsTheSpringAndKeepsItsDirection) {
  const ContactParams p{1000, 300, 0, 0.5};
  const ContactGeometry g{Vec3(0, 0, 1), 0.001, Vec3(2, 0, 0)};  // sliding along +x
  const ContactForce f = contact_force(g, p, Vec3::Zero(), 0.01);
  EXPECT_NEAR(f.force.z(), 1.0, 1e-12);   // k_n overlap
  EXPECT_NEAR(f.force.x(), -0.5, 1e-12);  // capped at tan(phi) F_n, against the motion
}

TEST(ContactLaw, SpringRotatesIntoTheNewTangentPlaneKeepingItsSize) {
  const ContactParams p{1000, 300, 0, 10};
  const ContactGeometry g{Vec3(0, std::sin(0.1), std::cos(0.1)), 0.001, Vec3::Zero()};
  const ContactForce f = contact_force(g, p, Vec3(0, 0.2, 0), 0.01);
  EXPECT_NEAR(f.spring.norm(), 0.2, 1e-12);
  EXPECT_NEAR(f.spring.dot(g.normal), 0.0, 1e-12);
}

TEST(ContactLaw, NoAttractionWhileSeparatingFast) {
  const ContactParams p{1000, 300, 50, 0.5};
  const ContactGeometry g{Vec3(0, 0, 1), 0.001, Vec3(0, 0, 1.0)};  // k d = 1 < gamma v = 50
  EXPECT_EQ(contact_force(g, p, Vec3::Zero(), 0.01).force.z(), 0.0);
}

}  // namespace
}  // namespace talus
