// micro-benchmarks of each stage of the step on a heap of dyads in a box, in the state a flume
// sample reaches after settling: run `build/bench/stages_bench`.
#include <benchmark/benchmark.h>

#include "engine/gather.h"
#include "engine/integrate.h"
#include "engine/neighbours.h"
#include "engine/world.h"
#include "flume/geometry.h"
#include "flume/sample.h"

namespace {

using namespace talus;

// a 0.20 x 0.10 sample (1,730 dyads) settled for 0.4 s behind the gate: a dense heap.
World& settled_heap() {
  static World* world = [] {
    scenario::ScenarioSpec spec;
    flume::sections(spec).sample.length = 0.20;
    flume::sections(spec).sample.height = 0.10;
    auto* w = new World(flume::flume_model(spec));
    const auto sample = flume::build_sample(spec, w->model().shapes[0].bounding_radius);
    for (const auto& g : sample.grains) {
      BodyPose pose;
      pose.position = g.position;
      pose.orientation = g.orientation;
      w->add_body(0, g.diameter, pose);
    }
    w->set_walls(flume::settling_walls(spec, sample.cloud_top + 0.05));
    w->set_time_step(4e-6);
    w->set_numerical_damping(0.3);
    for (int i = 0; i < 100000; ++i) w->step();
    return w;
  }();
  return *world;
}

void per_sphere(benchmark::State& state, const World& world) {
  state.counters["ns_per_sphere"] = benchmark::Counter(
      static_cast<double>(world.state().spheres.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_step(benchmark::State& state) {
  World& world = settled_heap();
  for (auto _ : state) world.step();
  per_sphere(state, world);
}
// the step with the contacts' dissipation counted (World::set_energy_tracking): its cost
// against BM_step's.
void BM_step_counting_dissipation(benchmark::State& state) {
  World& world = settled_heap();
  world.set_energy_tracking(true);
  for (auto _ : state) world.step();
  world.set_energy_tracking(false);
  per_sphere(state, world);
}
void BM_integrate_first_half(benchmark::State& state) {
  World& world = settled_heap();
  // a real dt so the rotor does its work; the heap drifts by < 3 cm over the iterations.
  for (auto _ : state) integrate_first_half(world.state(), world.time_step(), 0.0);
  per_sphere(state, world);
}
void BM_integrate_second_half(benchmark::State& state) {
  World& world = settled_heap();
  for (auto _ : state) integrate_second_half(world.state(), world.time_step(), 0.0);
  per_sphere(state, world);
}
// the pass a step makes when the last one left its second half owed (world.h): both halves.
void BM_integrate_second_and_first_half(benchmark::State& state) {
  World& world = settled_heap();
  for (auto _ : state) integrate_second_and_first_half(world.state(), world.time_step(), 0.0);
  per_sphere(state, world);
}
void BM_neighbour_rebuild(benchmark::State& state) {
  World& world = settled_heap();
  for (auto _ : state) {
    refresh_neighbours(world.state(), world.model());
    set_pair_constants<ViscoElasticLaw>(world.state(), world.law<ViscoElasticLaw>());
  }
  per_sphere(state, world);
}
// the rebuild check of every step: the heap moved by a few half skins, so that it measures
// the displacements about a middle too, as the flow does between builds.
void BM_refresh_check(benchmark::State& state) {
  World& world = settled_heap();
  State& s = world.state();
  const std::vector<Vec3> saved = s.spheres.position;
  for (size_t i = 0; i < saved.size(); ++i)
    s.spheres.position[i] = s.spheres.position_at_build[i] + Vec3(0.7 * world.model().skin, 0, 0);
  for (auto _ : state) benchmark::DoNotOptimize(neighbours_need_refresh(s, world.model()));
  s.spheres.position = saved;
  per_sphere(state, world);
}
void BM_sphere_sphere(benchmark::State& state) {
  World& world = settled_heap();
  for (auto _ : state)
    sphere_sphere_forces<ViscoElasticLaw>(world.state(), world.law<ViscoElasticLaw>(), 0.0);
  per_sphere(state, world);
}
void BM_sphere_wall(benchmark::State& state) {
  World& world = settled_heap();
  for (auto _ : state)
    sphere_wall_forces<ViscoElasticLaw>(world.state(), world.law<ViscoElasticLaw>(), 0.0);
  per_sphere(state, world);
}
void BM_gather(benchmark::State& state) {
  World& world = settled_heap();
  for (auto _ : state) {
    gather_forces(world.state(), world.model().gravity);
  }
  per_sphere(state, world);
}

BENCHMARK(BM_step);
BENCHMARK(BM_step_counting_dissipation);
BENCHMARK(BM_integrate_first_half);
BENCHMARK(BM_integrate_second_half);
BENCHMARK(BM_integrate_second_and_first_half);
BENCHMARK(BM_neighbour_rebuild);
BENCHMARK(BM_refresh_check);
BENCHMARK(BM_sphere_sphere);
BENCHMARK(BM_sphere_wall);
BENCHMARK(BM_gather);

}  // namespace

BENCHMARK_MAIN();
