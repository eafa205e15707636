#include "engine/neighbours.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <set>

#include "scene.h"

namespace talus {
namespace {

using testing::dyad_shape;
using testing::end_wall;
using testing::floor_wall;
using testing::sphere_shape;
using testing::test_model;

TEST(Neighbours, VerletListEqualsBruteForceAndSkipsMembersOfOneClump) {
  Model model = test_model();
  model.skin = 0.002;
  World world(model);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 0.2);
  for (int i = 0; i < 400; ++i) {
    BodyPose pose;
    pose.position = Vec3(u(rng), u(rng), u(rng));
    pose.orientation = Quat(u(rng) - 0.1, u(rng) - 0.1, u(rng) - 0.1, u(rng) - 0.1).normalized();
    world.add_body(i % 3 == 0 ? sphere_shape : dyad_shape, 0.01 + 0.05 * u(rng), pose);
  }
  State& state = world.state();
  const double skin = model.skin;
  refresh_neighbours(state, model);
  const SphereArrays& s = state.spheres;
  std::vector<std::pair<Index, Index>> brute;
  for (Index a = 0; a < s.size(); ++a) {
    for (Index b = a + 1; b < s.size(); ++b) {
      const double reach = s.radius[a] + s.radius[b] + skin;
      if (s.body[a] != s.body[b] && (s.position[b] - s.position[a]).squaredNorm() < reach * reach)
        brute.emplace_back(a, b);
    }
  }
  ASSERT_EQ(state.pairs.size(), brute.size());
  for (size_t k = 0; k < brute.size(); ++k) {
    EXPECT_EQ(state.pairs.a[k], brute[k].first);
    EXPECT_EQ(state.pairs.b[k], brute[k].second);
  }
  EXPECT_GT(brute.size(), 100u);  // the scene is dense enough to mean something
}

// the rebuild rule: a drift shared by all closes no gap, a wall is reached at the whole skin,
// two spheres closing on each other call for a build when their approach could exceed it.
TEST(Neighbours, ASharedDriftClosesNoGapAndAWallIsReachedAtTheWholeSkin) {
  Model model = test_model();
  model.skin = 0.002;
  World world(model);
  world.set_walls({floor_wall()});
  BodyPose a, b, c;
  a.position = Vec3(0, 0, 0.1);
  b.position = Vec3(0.0251, 0, 0.1);  // r 5 mm each: a gap of 15.1 mm, not listed
  c.position = Vec3(0.2, 0, 0.1);
  for (const BodyPose& pose : {a, b, c}) world.add_body(sphere_shape, 0.01, pose);
  State& state = world.state();
  refresh_neighbours(state, model);
  const std::vector<Vec3> start = state.spheres.position;
  auto moved = [&](std::vector<Vec3> by) {
    for (size_t i = 0; i < by.size(); ++i) state.spheres.position[i] = start[i] + by[i];
    return neighbours_need_refresh(state, model);
  };
  const Vec3 x = Vec3::UnitX(), z = Vec3::UnitZ();
  const double skin = model.skin;
  EXPECT_FALSE(moved({0.4 * skin * x, 0.4 * skin * x, -0.4 * skin * z}));
  EXPECT_FALSE(moved({0.9 * skin * x, 0.9 * skin * x, 0.9 * skin * x}));  // all slide together
  EXPECT_TRUE(moved({1.1 * skin * x, 1.1 * skin * x, 1.1 * skin * x}));   // the floor's pairs
  EXPECT_TRUE(moved({Vec3::Zero(), Vec3::Zero(), -1.1 * skin * z}));
  // all drift by half a skin (more than the old bound lets by) while a and b close on each
  // other by 2 x 0.3 skins (no build), then by 2 x 0.55 (a build: they may touch).
  const Vec3 drift = 0.5 * skin * z;
  EXPECT_FALSE(moved({drift + 0.3 * skin * x, drift - 0.3 * skin * x, drift}));
  EXPECT_TRUE(moved({drift + 0.55 * skin * x, drift - 0.55 * skin * x, drift}));
}

// whenever the rule says no build is due, every pair that touches is a listed candidate: a
// lattice of spheres with gaps of 0 to 2 skins (some listed, some not), moved by a drift and a
// scatter about it, so that some clouds pass the rule just short of its bound and a laxer rule
// would let touching pairs through unlisted (one twice as lax fails here).
TEST(Neighbours, NoPairThatTouchesIsLeftOutWhileNoBuildIsDue) {
  Model model = test_model();
  model.skin = 0.002;
  const double skin = model.skin, r = 0.005;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  auto jitter = [&](double size) -> Vec3 { return size * Vec3(u(rng), u(rng), u(rng)); };
  int unbuilt = 0, touching_checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    World world(model);
    for (int i = 0; i < 125; ++i) {
      BodyPose pose;
      pose.position = (2 * r + skin) * Vec3(i % 5, (i / 5) % 5, i / 25) + jitter(skin);
      world.add_body(sphere_shape, 2 * r, pose);
    }
    State& state = world.state();
    refresh_neighbours(state, model);
    const Vec3 drift = jitter(0.6 * skin);
    const double scatter = 2 * skin * (u(rng) + 0.5);
    for (Vec3& p : state.spheres.position) p += drift + jitter(scatter);
    if (neighbours_need_refresh(state, model)) continue;
    ++unbuilt;
    const SphereArrays& s = state.spheres;
    std::set<std::pair<Index, Index>> listed;
    for (size_t k = 0; k < state.pairs.size(); ++k)
      listed.emplace(state.pairs.a[k], state.pairs.b[k]);
    for (Index i = 0; i < s.size(); ++i) {
      for (Index j = i + 1; j < s.size(); ++j) {
        const double reach = s.radius[i] + s.radius[j];
        if ((s.position[j] - s.position[i]).squaredNorm() >= reach * reach) continue;
        ++touching_checked;
        EXPECT_TRUE(listed.count({i, j})) << "trial " << trial << ": " << i << ", " << j;
      }
    }
  }
  EXPECT_GT(unbuilt, 30);  // the rule let enough moved clouds through to mean something
  EXPECT_GT(touching_checked, 50);
}

// `count` dyads in columns of ten, 5 x 2 across, each turned its own way.
void add_dyad_columns(World& world, int count) {
  for (int i = 0; i < count; ++i) {
    BodyPose pose;
    pose.position = Vec3(0.02 * (i % 5), 0.02 * ((i / 5) % 2), 0.011 + 0.02 * (i / 10));
    pose.orientation = Quat(Eigen::AngleAxisd(0.3 * i, Vec3(1, 0.5, 0.2).normalized()));
    world.add_body(dyad_shape, 0.015, pose);
  }
}

// a heap of dyads on a rough floor under gravity; rebuilding the lists every step or rarely
// must give the same bytes: springs survive rebuilds and non-touching pairs add nothing.
std::vector<Vec3> heap_positions(double skin) {
  Model model = test_model(0.3);
  model.gravity = Vec3(3.0, 0, -9.0);
  model.skin = skin;
  World world(model);
  world.set_walls({floor_wall(0.5, 25)});
  add_dyad_columns(world, 40);
  world.set_time_step(4e-6);
  for (int i = 0; i < 20000; ++i) world.step();
  EXPECT_GT(world.state().neighbour_builds, skin < 1e-4 ? 1000 : 0);
  return world.state().bodies.position;
}

TEST(Neighbours, TangentialHistorySurvivesRebuilds) {
  const auto often = heap_positions(1e-6);
  const auto rarely = heap_positions(0.004);
  ASSERT_EQ(often.size(), rarely.size());
  for (size_t i = 0; i < often.size(); ++i) {
    EXPECT_EQ(often[i].x(), rarely[i].x()) << i;
    EXPECT_EQ(often[i].z(), rarely[i].z()) << i;
  }
}

// columns of dyads collapsing against an end wall, soft (E = 1e7 Pa) for a long step; with
// `rebuild_each_step` the lists are rebuilt before every step, with a wide skin: a pair that
// parts is then still listed at a fresh build, holding the spring carried into it.
std::vector<Vec3> collapse_positions(bool rebuild_each_step) {
  Model model = test_model(0.3);
  model.gravity = Vec3(3.0, 0, -9.0);
  model.grain.young_modulus = 1e7;
  model.skin = 0.004;
  World world(model);
  world.set_walls({floor_wall(0.5, 25), end_wall(0.1)});
  add_dyad_columns(world, 60);
  world.set_time_step(1.2e-5);
  for (int i = 0; i < 15000; ++i) {
    if (rebuild_each_step) world.state().neighbours_stale = true;
    world.step();
  }
  return world.state().bodies.position;
}

TEST(Neighbours, APairThatPartsJustAfterARebuildForgetsItsSpring) {
  EXPECT_EQ(collapse_positions(true), collapse_positions(false));
}

TEST(Neighbours, SpinningClumpTriggersARebuildWithoutMovingItsCentre) {
  World world(test_model());
  BodyPose pose;
  pose.angular_velocity = Vec3(50, 0, 0);
  world.add_body(dyad_shape, 0.015, pose);
  world.set_time_step(1e-5);
  world.step();
  const long long builds = world.state().neighbour_builds;
  // members 3.2 mm from the centre at 50 rad/s turn 0.5 rad in 10 ms: they move 1.6 mm.
  for (int i = 0; i < 1000; ++i) world.step();
  EXPECT_GT(world.state().neighbour_builds, builds);
  EXPECT_LT(world.state().bodies.position[0].norm(), 1e-15);
}

// a build makes the walls' frames only after the walls changed (set_walls, or a restored state
// on this world's walls): else it carries the last build's, the very same arrays.
TEST(Neighbours, WallFramesAreMadeAgainOnlyWhenTheWallsChange) {
  Model model = test_model();
  model.skin = 0.002;
  World world(model);
  world.set_walls({floor_wall(1.0, 21)});
  BodyPose pose;
  pose.position = Vec3(0, 0, 0.006);  // r 5 mm: 1 mm above the floor, within the skin
  world.add_body(sphere_shape, 0.01, pose);
  State& state = world.state();
  refresh_neighbours(state, model);
  const State saved = state;
  ASSERT_EQ(state.wall_pairs.size(), 1u);
  ASSERT_EQ(state.wall_pairs.frames.rectangles.size(), 1u);
  const double tan21 = std::tan(21 * std::numbers::pi / 180);
  EXPECT_DOUBLE_EQ(state.wall_pairs.frames.rectangles[0].friction, tan21);
  const RectangleFrame* made = state.wall_pairs.frames.rectangles.data();
  refresh_neighbours(state, model);
  EXPECT_EQ(state.wall_pairs.frames.rectangles.data(), made);  // carried, not made again
  EXPECT_DOUBLE_EQ(state.wall_pairs.frames.rectangles[0].friction, tan21);

  world.set_walls({end_wall(0.3), floor_wall(1.0, 30)});
  refresh_neighbours(world.state(), model);
  const double tan30 = std::tan(30 * std::numbers::pi / 180);
  ASSERT_EQ(world.state().wall_pairs.frames.rectangles.size(), 2u);
  EXPECT_DOUBLE_EQ(world.state().wall_pairs.frames.rectangles[1].friction, tan30);
  ASSERT_EQ(world.state().wall_pairs.size(), 1u);
  EXPECT_EQ(world.state().wall_pairs.wall[0], 1u);  // the floor, now the second wall

  // the saved state's frames are of the one floor at 21 degrees: the build makes this world's.
  world.restore_state(saved);
  refresh_neighbours(world.state(), model);
  ASSERT_EQ(world.state().wall_pairs.frames.rectangles.size(), 2u);
  EXPECT_DOUBLE_EQ(world.state().wall_pairs.frames.rectangles[1].friction, tan30);
  EXPECT_EQ(world.state().wall_pairs.wall[0], 1u);
}

}  // namespace
}  // namespace talus

namespace talus {
namespace {

TEST(Neighbours, SpheresOutsideTheDomainAreLeftOutAndPickedUpWhenBack) {
  Model model = testing::test_model();
  model.domain_lower = Vec3(-0.1, -0.1, -0.1);
  model.domain_upper = Vec3(0.1, 0.1, 0.1);
  World world(model);
  BodyPose in, out, far;
  out.position = Vec3(0.5, 0, 0);  // outside, overlapping its partner below
  far.position = Vec3(0.51, 0, 0);
  world.add_body(testing::sphere_shape, 0.015, in);
  world.add_body(testing::sphere_shape, 0.015, out);
  world.add_body(testing::sphere_shape, 0.015, far);
  State& state = world.state();
  refresh_neighbours(state, model);
  EXPECT_EQ(state.pairs.size(), 0u);  // the pair outside is not sought
  EXPECT_FALSE(neighbours_need_refresh(state, model));
  state.spheres.position[1] = Vec3(0.0, 0.0, 0.014);  // back in, touching sphere 0
  EXPECT_TRUE(neighbours_need_refresh(state, model));
  refresh_neighbours(state, model);
  ASSERT_EQ(state.pairs.size(), 1u);
  EXPECT_EQ(state.pairs.b[0], 1u);
}

}  // namespace
}  // namespace talus
