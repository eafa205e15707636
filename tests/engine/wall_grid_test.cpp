#include "engine/wall_grid.h"

#include <gtest/gtest.h>

#include <random>

#include "engine/neighbours.h"
#include "scene.h"

namespace talus {
namespace {

using testing::floor_wall;
using testing::sphere_shape;
using testing::test_model;

// a wavy sheet of 2 n^2 triangles over [0, 0.5]^2, a box and two rectangles: walls of every type,
// small and large.
std::vector<Wall> mixed_walls(int n) {
  std::vector<Wall> walls = {floor_wall(0.6)};
  auto height = [](double x, double y) { return 0.02 * std::sin(20 * x) * std::cos(15 * y); };
  const double h = 0.5 / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a(i * h, j * h, height(i * h, j * h)),
          b((i + 1) * h, j * h, height((i + 1) * h, j * h)),
          c((i + 1) * h, (j + 1) * h, height((i + 1) * h, (j + 1) * h)),
          d(i * h, (j + 1) * h, height(i * h, (j + 1) * h));
      walls.push_back(triangle_wall("sheet", a, b, c, 1, {}));
      walls.push_back(triangle_wall("sheet", a, c, d, 1, {}));
    }
  walls.push_back(box_wall("box", Vec3(0.1, 0.1, 0.02), Vec3(0.2, 0.3, 0.08), {}));
  walls.push_back(testing::end_wall(0.45));
  return walls;
}

// what the build found before the grid: every sphere against every wall, ascending.
std::vector<std::pair<Index, Index>> every_wall_pairs(const State& state, double skin) {
  const WallFrames frames = wall_frames(state.walls);
  std::vector<std::pair<Index, Index>> out;
  for (Index i = 0; i < state.spheres.size(); ++i) {
    const double reach = state.spheres.radius[i] + skin;
    const double* x = state.spheres.position[i].data();
    for (Index w = 0; w < state.walls.size(); ++w) {
      if (!frames.may_reach(w, x, reach)) continue;
      double touch[3];
      const bool inside = frames.closest_point(w, x, touch);
      const double d[3] = {x[0] - touch[0], x[1] - touch[1], x[2] - touch[2]};
      if (inside || d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < reach * reach) out.emplace_back(i, w);
    }
  }
  return out;
}

TEST(WallGrid, TheBuildsPairsAreThoseOfATestOfEveryWallInTheirOrder) {
  Model model = test_model();
  model.skin = 0.002;
  World world(model);
  world.set_walls(mixed_walls(40));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.05, 0.55), z(-0.03, 0.1), d(0.004, 0.02);
  for (int i = 0; i < 1500; ++i) {
    BodyPose pose;
    pose.position = Vec3(u(rng), u(rng), z(rng));
    world.add_body(sphere_shape, d(rng), pose);
  }
  State& state = world.state();
  refresh_neighbours(state, model);
  const auto expected = every_wall_pairs(state, model.skin);
  ASSERT_EQ(state.wall_pairs.size(), expected.size());
  for (size_t k = 0; k < expected.size(); ++k) {
    ASSERT_EQ(state.wall_pairs.sphere[k], expected[k].first) << k;
    ASSERT_EQ(state.wall_pairs.wall[k], expected[k].second) << k;
  }
  EXPECT_GT(expected.size(), 1000u);  // most spheres near some wall
}

TEST(WallGrid, ASphereIsOfferedTheFacetsNearItNotTheWholeMesh) {
  const std::vector<Wall> walls = mixed_walls(100);  // 20000 facets
  SphereArrays spheres;
  for (int i = 0; i < 100; ++i) {
    spheres.position.push_back(Vec3(0.005 * i, 0.25, 0.015));  // within reach of the crests
    spheres.radius.push_back(0.005);
  }
  const std::vector<char> tracked(100, 1);
  const WallGrid grid = wall_grid(wall_frames(walls), spheres, tracked, 0.001);
  size_t most = 0;
  for (const Vec3& x : spheres.position) most = std::max(most, grid.candidates(x.data()).size());
  // a cell of a few mm holds a few dozen facets of 5 mm, the floor and the end wall.
  EXPECT_LT(most, 200u);
  EXPECT_GT(most, 2u);
}

}  // namespace
}  // namespace talus
