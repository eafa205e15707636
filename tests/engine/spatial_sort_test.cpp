#include "engine/spatial_sort.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "engine/sensors.h"
#include "scene.h"

namespace talus {
namespace {

using testing::dyad_shape;
using testing::end_wall;
using testing::floor_wall;
using testing::sphere_shape;
using testing::test_model;

TEST(SpatialSort, OrderFollowsTheCurveAndPutsGrainsOutsideTheDomainLast) {
  Model model = test_model();
  model.domain_lower = Vec3(-1, -1, -1);
  model.domain_upper = Vec3(1, 1, 1);
  World world(model);
  // a row along x added from its far end, and one body outside the domain first of all.
  BodyPose out;
  out.position = Vec3(0, 0, 5);
  world.add_body(sphere_shape, 0.01, out);
  for (int i = 0; i < 10; ++i) {
    BodyPose pose;
    pose.position = Vec3(0.5 - 0.05 * i, 0, 0);
    world.add_body(sphere_shape, 0.01, pose);
  }
  const std::vector<Index> order = spatial_order(world.state(), model);
  const std::vector<Index> expected = {10, 9, 8, 7, 6, 5, 4, 3, 2, 1, 0};
  EXPECT_EQ(order, expected);
}

TEST(SpatialSort, ReorderKeepsEachBodyWithItsMembersAndItsIds) {
  World world(test_model());
  for (int i = 0; i < 6; ++i) {
    BodyPose pose;
    pose.position = Vec3(0.1 * (6 - i), 0, 0);
    world.add_body(i % 2 ? sphere_shape : dyad_shape, 0.02, pose);
  }
  State& state = world.state();
  const std::vector<Vec3> before = state.spheres.position;
  reorder_bodies(state, {5, 4, 3, 2, 1, 0});
  const BodyArrays& b = state.bodies;
  const SphereArrays& s = state.spheres;
  EXPECT_EQ(b.id, (std::vector<Index>{5, 4, 3, 2, 1, 0}));
  EXPECT_EQ(b.sphere_count, (std::vector<Index>{1, 2, 1, 2, 1, 2}));
  for (Index k = 0; k < s.size(); ++k) {
    const Index owner = s.body[k];
    EXPECT_GE(k, b.first_sphere[owner]);
    EXPECT_LT(k, b.first_sphere[owner] + b.sphere_count[owner]);
    EXPECT_EQ(s.position[k], before[s.id[k]]);  // the sphere's own data came with it
  }
  EXPECT_EQ(index_by_id(b.id), (std::vector<Index>{5, 4, 3, 2, 1, 0}));
}

struct HeapRun {
  std::vector<Vec3> position, velocity, angular_momentum;  // by body id
  KineticEnergy energy;
  Vec3 floor_force, end_force;
  std::vector<Index> final_ids;
  int touching = 0;  // sphere pairs in contact at the end
};

// columns of dyads and spheres, added in a shuffled order, collapse into a heap against an end
// wall, as behind the flume's: contacts open and close, springs build up and rebuilds happen
// between sorts. soft grains (E = 1e7 Pa) for a long step.
HeapRun run_heap(long long sort_interval) {
  Model model = test_model(0.3);
  model.gravity = Vec3(3.0, 0, -9.0);
  model.grain.young_modulus = 1e7;
  model.sort_interval = sort_interval;
  World world(model);
  world.set_walls({floor_wall(0.5, 25), end_wall(0.1)});
  std::vector<int> slot(80);
  std::iota(slot.begin(), slot.end(), 0);
  std::shuffle(slot.begin(), slot.end(), std::mt19937_64(3));
  for (int i : slot) {
    BodyPose pose;
    pose.position = Vec3(0.02 * (i % 5), 0.02 * ((i / 5) % 2), 0.011 + 0.02 * (i / 10));
    pose.orientation = Quat(Eigen::AngleAxisd(0.3 * i, Vec3(1, 0.5, 0.2).normalized()));
    world.add_body(i % 4 == 0 ? sphere_shape : dyad_shape, 0.015 - 0.00002 * i, pose);
  }
  world.set_time_step(1.2e-5);
  for (int i = 0; i < 25000; ++i) world.step();
  const State& state = world.state();
  HeapRun r;
  for (const std::uint8_t t : state.pairs.touching) r.touching += t;
  for (const Index i : index_by_id(state.bodies.id)) {
    r.position.push_back(state.bodies.position[i]);
    r.velocity.push_back(state.bodies.velocity[i]);
    r.angular_momentum.push_back(state.bodies.angular_momentum[i]);
  }
  r.energy = kinetic_energy(state);
  r.floor_force = world.sensors().wall_force[0];
  r.end_force = world.sensors().wall_force[1];
  r.final_ids = state.bodies.id;
  return r;
}

TEST(SpatialSort, ResultsDoNotDependOnTheStorageOrder) {
  const HeapRun unsorted = run_heap(0), sorted = run_heap(97);
  std::vector<Index> identity(unsorted.final_ids.size());
  std::iota(identity.begin(), identity.end(), Index{0});
  ASSERT_EQ(unsorted.final_ids, identity);
  ASSERT_NE(sorted.final_ids, identity);           // the sorts did move bodies in memory
  EXPECT_GT(unsorted.energy.translational, 1e-6);  // still moving: contacts are live
  EXPECT_GT(unsorted.touching, 20);                // a heap, not grains side by side
  // bit for bit: each sum and each pair's sense go by stable ids, whatever the storage order.
  EXPECT_EQ(sorted.position, unsorted.position);
  EXPECT_EQ(sorted.velocity, unsorted.velocity);
  EXPECT_EQ(sorted.angular_momentum, unsorted.angular_momentum);
  EXPECT_EQ(sorted.energy.translational, unsorted.energy.translational);
  EXPECT_EQ(sorted.energy.rotational, unsorted.energy.rotational);
  EXPECT_EQ(sorted.floor_force, unsorted.floor_force);
  EXPECT_EQ(sorted.end_force, unsorted.end_force);
  EXPECT_NE(unsorted.floor_force.z(), 0.0);
  EXPECT_NE(unsorted.end_force.x(), 0.0);
}

}  // namespace
}  // namespace talus
