// the energy the contacts dissipate (World::set_energy_tracking, dissipation.h): the law's
// step_dissipation alone, then counted through the whole step against what the bodies lose.
#include "engine/dissipation.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <string>

#include "engine/contact_law.h"
#include "engine/integrate.h"
#include "engine/sensors.h"
#include "one_thread.h"
#include "scene.h"

namespace talus {
namespace {

using testing::floor_wall;
using testing::sphere_shape;
using testing::test_model;

using testing::OneThread;

double kinetic(const World& world) {
  const KineticEnergy k = kinetic_energy(world.state());
  return k.translational + k.rotational;
}

// the pure function: a sticking spring dissipates nothing, a sliding one f |u_t| dt, and the
// dashpot c v_n^2 dt (k overlap - f_n = c v_n).
TEST(Dissipation, TheLawsTermsAreTheDashpotsWorkAndTheSlipWork) {
  const double n[3] = {0, 0, 1}, u_stick[3] = {1e-4, 0, -0.1};
  const ContactParams p{1e6, 2e5, 50, 0.5};
  const double dt = 1e-6, overlap = 1e-5;
  double spring[3] = {0, 0, 0}, force[3], lost = -1;
  contact_force_in_place<true>(n, overlap, u_stick, p, dt, spring, force, &lost);
  const double dashpot = p.normal_damping * 0.1 * 0.1 * dt;  // unit: J
  EXPECT_NEAR(lost, dashpot, 1e-12 * dashpot);               // the spring sticks: the dashpot alone
  // at the limit and sliding on: coulomb's force times the slip at |u_t|.
  const double fn = p.normal_stiffness * overlap + p.normal_damping * 0.1;
  double sliding[3] = {-p.friction * fn, 0, 0};
  const double u_slide[3] = {2.0, 0, -0.1};
  contact_force_in_place<true>(n, overlap, u_slide, p, dt, sliding, force, &lost);
  EXPECT_NEAR(lost, dashpot + p.friction * fn * 2.0 * dt, 1e-12 * lost);
  // the dashpot holding f_n at 0 (separating faster than the spring pushes): the spring's
  // energy over the step, k overlap v_n dt, is lost.
  const double u_off[3] = {0, 0, 1.0};
  double none[3] = {0, 0, 0};
  contact_force_in_place<true>(n, overlap, u_off, p, dt, none, force, &lost);
  EXPECT_EQ(force[2], 0.0);
  EXPECT_NEAR(lost, p.normal_stiffness * overlap * 1.0 * dt, 1e-15);
}

struct HeadOn {
  double counted;   // unit: J, contact_dissipation()
  double lost;      // unit: J, kinetic energy lost
  double relative;  // unit: J, 1/2 m_eff v^2 before
  double rebound;   // the normal relative speed after over before
};

// two spheres head-on at 0.5 m/s, no friction, no gravity, dt = dt_factor / omega0.
HeadOn head_on(double eps, double dt_factor) {
  const OneThread one;
  Model m = test_model(eps);
  m.grain.friction_deg = 0;
  World world(m);
  world.set_energy_tracking(true);
  const double d = 0.015, v = 0.5;  // unit: m, m/s
  BodyPose left, right;
  left.velocity = Vec3(v / 2, 0, 0);
  right.position = Vec3(d + 1e-4, 0, 0);
  right.velocity = Vec3(-v / 2, 0, 0);
  world.add_body(sphere_shape, d, left);
  world.add_body(sphere_shape, d, right);
  const State& s = world.state();
  const double kn = series_stiffness(s.spheres.stiffness[0], s.spheres.stiffness[1]);
  const double m_eff = s.bodies.mass[0] / 2;
  world.set_time_step(dt_factor / std::sqrt(kn / m_eff));
  const double before = kinetic(world);
  bool touched = false;
  for (long i = 0; i < 1000000; ++i) {
    world.step();
    const bool touching = world.state().pairs.size() > 0 && world.state().pairs.touching[0];
    if (touched && !touching) break;
    touched = touched || touching;
  }
  const auto& u = world.state().bodies.velocity;
  return {world.contact_dissipation(), before - kinetic(world), 0.5 * m_eff * v * v,
          (u[1].x() - u[0].x()) / v};
}

// dissipated = (1 - e^2) of the relative kinetic energy (the centre of mass keeps its own).
// the count against the energy the bodies lost: high by about half omega0 dt of it at e = 0.3
// (step_dissipation's dashpot term, first order in dt), +0.50 % at omega0 dt = 0.01 and
// +2.6 % at 0.05, measured. against (1 - e^2) with e the nominal restitution: the plain
// dashpot's rebound drifts with dt too (0.2992 and 0.2904), +0.55 % and +3.2 %.
TEST(Dissipation, AHeadOnCollisionDissipatesOneMinusESquaredOfTheRelativeEnergy) {
  const double eps = 0.3;
  for (const double h : {0.01, 0.05}) {
    const HeadOn c = head_on(eps, h);
    std::printf(
        "omega0 dt %.2f: counted %.6e J, lost %.6e J (%+.3f %%), (1 - e^2) E %.6e J, "
        "rebound %.5f\n",
        h, c.counted, c.lost, 100 * (c.counted / c.lost - 1), (1 - eps * eps) * c.relative,
        c.rebound);
    const double e = c.rebound;
    EXPECT_NEAR(c.lost, (1 - e * e) * c.relative, 1e-9 * c.relative);  // the bodies' own
    EXPECT_GT(c.counted, (1 + 0.4 * h) * c.lost);
    EXPECT_LT(c.counted, (1 + 0.6 * h) * c.lost);
    EXPECT_NEAR(c.counted, (1 - eps * eps) * c.relative, (0.01 + 0.5 * h) * c.relative);
  }
}

// a ball set sliding on a floor (friction 30 degrees, gravity) with the backspin that stops it
// with its slide (omega = -5 v / 2r: no angular momentum about the contact): it travels
// v^2 / (2 mu g), slips 7/2 of that at its contact point, and friction takes all its kinetic
// energy, mu m g times the slip.
TEST(Dissipation, ABallSlidingToAStopLosesToFrictionMuMGTimesItsSlip) {
  const OneThread one;
  Model m = test_model(0.3);
  m.gravity = Vec3(0, 0, -9.81);
  World world(m);
  world.set_walls({floor_wall(1.0, 30)});
  world.set_energy_tracking(true);
  const double d = 0.015, r = d / 2, v = 0.3;  // unit: m, m, m/s
  BodyPose pose;
  pose.velocity = Vec3(v, 0, 0);
  pose.angular_velocity = Vec3(0, -2.5 * v / r, 0);
  world.add_body(sphere_shape, d, pose);
  const double mass = world.state().bodies.mass[0];
  const double kn = series_stiffness(world.state().spheres.stiffness[0], 1e9 * d);
  // resting on the floor at the overlap that carries its weight: no bounce to damp.
  world.state().bodies.position[0] = Vec3(0, 0, r - mass * 9.81 / kn);
  place_members(world.state());
  world.set_time_step(0.05 / std::sqrt(kn / mass));
  const double mu = std::tan(testing::radians(30));
  const double before = kinetic(world);
  const double stop = v / (mu * 9.81);  // unit: s
  while (world.state().time < 1.2 * stop) world.step();
  const double travel = world.state().bodies.position[0].x();
  const double lost = before - kinetic(world);
  const double counted = world.contact_dissipation();
  std::printf(
      "travel %.6e m (analytic %.6e), counted %.6e J, lost %.6e J, mu m g 7/2 d %.6e J, "
      "left %.3e m/s\n",
      travel, v * v / (2 * mu * 9.81), counted, lost, mu * mass * 9.81 * 3.5 * travel,
      world.state().bodies.velocity[0].norm());
  EXPECT_LT(world.state().bodies.velocity[0].norm(), 1e-3 * v);
  EXPECT_NEAR(travel, v * v / (2 * mu * 9.81), 2e-4 * travel);  // 5e-5 of it, measured
  EXPECT_NEAR(before, 1.75 * mass * v * v, 1e-9 * before);      // 1/2 m v^2 + 1/2 (2/5 m r^2) w^2
  EXPECT_NEAR(counted, lost, 1e-4 * lost);                      // 1.3e-6 of it, measured
  EXPECT_NEAR(counted, mu * mass * 9.81 * 3.5 * travel, 5e-4 * counted);  // 5e-5
}

struct HeapRun {
  std::string bytes;  // the bodies' poses and velocities
  double dissipated;  // unit: J
};

// a heap of 27 balls dropped on a floor with friction: sphere and wall pairs, sliding and
// sticking.
HeapRun heap(int threads, bool track) {
  const int was = omp_get_max_threads();
  omp_set_num_threads(threads);
  Model m = test_model(0.3);
  m.gravity = Vec3(0, 0, -9.81);
  World world(m);
  world.set_walls({floor_wall(1.0, 30)});
  world.set_energy_tracking(track);
  world.set_time_step(2e-6);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        BodyPose pose;
        pose.position = Vec3(0.0155 * i + 0.001 * k, 0.0155 * j - 0.0007 * k, 0.008 + 0.0155 * k);
        pose.velocity = Vec3(0.1 * (j - 1), 0.05 * (i - 1), -0.3);
        world.add_body(sphere_shape, 0.015, pose);
      }
  for (int i = 0; i < 6000; ++i) world.step();
  const State& s = world.state();
  std::string out;
  for (size_t i = 0; i < s.bodies.size(); ++i) {
    out.append(reinterpret_cast<const char*>(s.bodies.position[i].data()), 3 * sizeof(double));
    out.append(reinterpret_cast<const char*>(s.bodies.velocity[i].data()), 3 * sizeof(double));
  }
  omp_set_num_threads(was);
  return {out, world.contact_dissipation()};
}

// the count is the same bytes on 1 and 2 threads, and counting changes nothing of the run.
TEST(Dissipation, TheSameCountForAnyThreadCountAndTheSameRunWithout) {
  const HeapRun one = heap(1, true);
  const HeapRun two = heap(2, true);
  EXPECT_GT(one.dissipated, 0.0);
  EXPECT_EQ(std::memcmp(&one.dissipated, &two.dissipated, sizeof(double)), 0)
      << one.dissipated << " " << two.dissipated;
  EXPECT_EQ(one.bytes, two.bytes);
  const HeapRun off = heap(1, false);
  EXPECT_EQ(off.bytes, one.bytes);
  EXPECT_EQ(off.dissipated, 0.0);
}

}  // namespace
}  // namespace talus
