#include "engine/gather.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>
#include <vector>

namespace talus {
namespace {

// bodies of 1 to 3 members, each member with 0 to 9 slots (a sphere with none among them),
// slot values of mixed sign and size, some exact zeros (slots of pairs apart) and minus zeros.
State random_loads(std::mt19937& random, int bodies) {
  State s;
  std::uniform_int_distribution<int> members(1, 3), slots(0, 9), zero(0, 4);
  std::uniform_real_distribution<double> value(-1, 1), position(-0.5, 0.5), mass(0.001, 0.02);
  std::uniform_int_distribution<int> scale(-12, 3);
  s.loads.begin.push_back(0);
  for (int i = 0; i < bodies; ++i) {
    BodyArrays& b = s.bodies;
    b.first_sphere.push_back(static_cast<Index>(s.spheres.position.size()));
    const int count = members(random);
    b.sphere_count.push_back(count);
    b.mass.push_back(mass(random));
    b.position.emplace_back(position(random), position(random), position(random));
    b.force.emplace_back(Vec3::Zero());
    b.torque.emplace_back(Vec3::Zero());
    for (int k = 0; k < count; ++k) {
      s.spheres.position.push_back(b.position.back() +
                                   0.01 * Vec3(value(random), value(random), value(random)));
      const int n = slots(random);
      for (int q = 0; q < n; ++q) {
        Load load;
        for (int c = 0; c < 3; ++c) {
          const int z = zero(random);
          load.force[c] = z == 0 ? 0.0 : z == 1 ? -0.0 : std::ldexp(value(random), scale(random));
          load.torque[c] = z == 0 ? 0.0 : std::ldexp(value(random), scale(random) - 3);
        }
        s.loads.slot.push_back(load);
      }
      s.loads.begin.push_back(static_cast<Index>(s.loads.slot.size()));
    }
  }
  return s;
}

// the gather against the sums written out one sphere and one slot at a time, in the order the
// gather promises (state.h): bit for bit, for teams of 1, 2 and 3 and counts of bodies that
// the threads' ranges split unevenly (three passes, so that the split moves between them).
TEST(Gather, SumsEachSpheresSlotsInOrderForAnyTeam) {
  std::mt19937 random(11);
  const Vec3 gravity(1.5, -0.25, -9.81);
  const int before = omp_get_max_threads();
  for (const int bodies : {1, 5, 37, 400}) {
    const State start = random_loads(random, bodies);
    State expected = start;
    BodyArrays& b = expected.bodies;
    SphereArrays& s = expected.spheres;
    std::vector<Load> sphere_sums(s.position.size());
    for (int i = 0; i < bodies; ++i) {
      Vec3 body_force = b.mass[i] * gravity, body_torque = Vec3::Zero();
      for (Index k = b.first_sphere[i]; k < b.first_sphere[i] + b.sphere_count[i]; ++k) {
        Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
        for (Index q = expected.loads.begin[k]; q < expected.loads.begin[k + 1]; ++q) {
          for (int c = 0; c < 3; ++c) force[c] += expected.loads.slot[q].force[c];
          for (int c = 0; c < 3; ++c) torque[c] += expected.loads.slot[q].torque[c];
        }
        const Vec3 arm = s.position[k] - b.position[i];
        const Vec3 moment(arm[1] * force[2] - arm[2] * force[1],
                          arm[2] * force[0] - arm[0] * force[2],
                          arm[0] * force[1] - arm[1] * force[0]);
        sphere_sums[k] = {force, torque};
        for (int c = 0; c < 3; ++c) {
          body_force[c] += force[c];
          body_torque[c] += torque[c] + moment[c];
        }
      }
      b.force[i] = body_force;
      b.torque[i] = body_torque;
    }
    for (const int team : {1, 2, 3}) {
      omp_set_num_threads(team);
      State got = start;
      for (int pass = 0; pass < 3; ++pass) gather_forces(got, gravity);
      for (size_t k = 0; k < sphere_sums.size(); ++k) {
        const Load load = sphere_load(got, static_cast<Index>(k));
        for (int c = 0; c < 3; ++c) {
          // bits: a reordered sum would differ in the last place somewhere among these.
          EXPECT_EQ(load.force[c], sphere_sums[k].force[c]) << "sphere " << k << ", team " << team;
          EXPECT_EQ(load.torque[c], sphere_sums[k].torque[c]) << "sphere " << k;
        }
      }
      for (int i = 0; i < bodies; ++i)
        for (int c = 0; c < 3; ++c) {
          EXPECT_EQ(got.bodies.force[i][c], b.force[i][c]) << "body " << i << ", team " << team;
          EXPECT_EQ(got.bodies.torque[i][c], b.torque[i][c]) << "body " << i;
        }
    }
  }
  omp_set_num_threads(before);
}

}  // namespace
}  // namespace talus
