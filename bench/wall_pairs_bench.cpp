// the neighbour build's sphere-wall search under a bed of spheres lying on a flat mesh, for a
// mesh of ~10^2 facets and one of ~10^5 over the same square: with the facets binned in cells
// (engine/wall_grid.h) the build's cost follows the facets near the spheres, not the mesh's
// size. run `build/bench/wall_pairs_bench`.
#include <benchmark/benchmark.h>

#include <memory>

#include "engine/neighbours.h"
#include "engine/world.h"

namespace {

using namespace talus;

constexpr double side = 0.5;  // unit: m, the square the mesh and the bed cover
constexpr double d = 0.01;    // unit: m, the spheres' diameter

// the square z = 0 as 2 n^2 triangles of one mesh.
std::vector<Wall> flat_mesh(int n) {
  std::vector<Wall> walls;
  const double h = side / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 a(i * h, j * h, 0), b((i + 1) * h, j * h, 0), c((i + 1) * h, (j + 1) * h, 0),
          e(i * h, (j + 1) * h, 0);
      walls.push_back(triangle_wall("mesh", a, b, c, 1, {}));
      walls.push_back(triangle_wall("mesh", a, c, e, 1, {}));
    }
  return walls;
}

// one layer of spheres resting on the mesh, 2500 of them, on a square lattice.
std::unique_ptr<World> bed_on(int n) {
  Model model;
  model.shapes = {sphere_template()};
  model.skin = 0.001;
  auto out = std::make_unique<World>(model);
  World& world = *out;
  world.set_walls(flat_mesh(n));
  const int per_side = static_cast<int>(side / d);
  for (int i = 0; i < per_side; ++i)
    for (int j = 0; j < per_side; ++j) {
      BodyPose pose;
      pose.position = Vec3((i + 0.5) * d, (j + 0.5) * d, 0.5 * d);
      world.add_body(0, d, pose);
    }
  return out;
}

// arg: facets per side n (2 n^2 facets): 7 -> 98, 224 -> 100352.
void BM_wall_pair_build(benchmark::State& state) {
  const std::unique_ptr<World> bed = bed_on(static_cast<int>(state.range(0)));
  World& world = *bed;
  for (auto _ : state) {
    refresh_neighbours(world.state(), world.model());
    benchmark::DoNotOptimize(world.state().wall_pairs.size());
  }
  state.counters["facets"] = static_cast<double>(world.state().walls.size());
  state.counters["wall_pairs"] = static_cast<double>(world.state().wall_pairs.size());
  state.counters["ns_per_sphere"] = benchmark::Counter(
      static_cast<double>(world.state().spheres.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_wall_pair_build)->Arg(7)->Arg(224)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
