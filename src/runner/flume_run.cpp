#include "runner/flume_run.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/divergence.h"
#include "engine/time_step.h"
#include "engine/world.h"
#include "runner/output_files.h"
#include "runner/progress.h"
#include "scenario/flume.h"
#include "scenario/keys.h"
#include "scenario/sample.h"
#include "scenario/test_name.h"

namespace talus::runner {
namespace {

using scenario::ScenarioSpec;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double fastest_speed(const State& s) {
  double fastest2 = 0;
  for (const Vec3& v : s.bodies.velocity) fastest2 = std::max(fastest2, v.squaredNorm());
  return std::sqrt(fastest2);
}

double momentum_x(const State& s) {
  double p = 0;
  for (size_t i = 0; i < s.bodies.size(); ++i) p += s.bodies.mass[i] * s.bodies.velocity[i].x();
  return p;
}

// the highest grain top in 1 cm bins of x behind the gate.
nlohmann::json surface_profile(const State& s, double gate) {
  const double bin = 0.01;
  const int bins = static_cast<int>(std::ceil(gate / bin - 1e-9));
  std::vector<double> top(bins, 0.0);
  for (size_t k = 0; k < s.spheres.size(); ++k) {
    const Vec3& x = s.spheres.position[k];
    const int b = std::clamp(static_cast<int>(std::floor(x.x() / bin)), 0, bins - 1);
    top[b] = std::max(top[b], x.z() + s.spheres.radius[k]);
  }
  std::vector<double> centre;
  for (int b = 0; b < bins; ++b) centre.push_back((b + 0.5) * bin);
  return {{"bin_width_m", bin}, {"x_m", centre}, {"top_m", top},
          {"max_m", *std::max_element(top.begin(), top.end())}};
}

// the flow-thickness window of the paper: grains 0.40-0.50 m upstream of the wall, every 5 ms.
constexpr double window_upstream_far = 0.50, window_upstream_near = 0.40;  // m
constexpr double window_interval = 0.005;                                  // s

// overlaps beyond this share of the smaller radius stop the run: impacts at 4 m/s reach ~3 %.
constexpr double overlap_limit = 0.2;

// when: "t = 0.1234 s" in the flow, "0.1234 s into settling" before it.
void guard(const State& state, const std::string& when, const scenario::ScenarioSpec& spec) {
  const Divergence d = check_divergence(state, overlap_limit);
  if (!d.found) return;
  throw DivergenceError(fmt::format(
      "diverged at {}: {}; rerun with a smaller time step (e.g. --set run.dt_factor={:g}) or "
      "check the stiffness keys", when,
      d.what, spec.run.dt_factor / 4));
}

std::string row(double t, const std::vector<double>& values) {
  std::string out = fmt::format("{:.9g}", t);
  for (double v : values) out += fmt::format(",{:.9g}", v);
  return out + "\n";
}

}  // namespace

RunResult run_flume(const ScenarioSpec& spec, const RunOptions& options) {
  const auto run_start = Clock::now();
  std::ostream* log = options.log;
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const int threads = omp_get_max_threads();

  RunResult result;
  result.test_name = scenario::test_name(spec);
  World world(scenario::flume_model(spec));
  const ClumpTemplate& shape = world.model().shapes[0];
  const scenario::Sample sample = scenario::build_sample(spec, shape.bounding_radius);
  for (const scenario::Grain& g : sample.grains) {
    BodyPose pose;  // at rest
    pose.position = g.position;
    pose.orientation = g.orientation;
    world.add_body(0, g.diameter, pose);
  }
  const State& state = world.state();
  result.grains = static_cast<long>(state.bodies.size());
  result.spheres = static_cast<long>(state.spheres.size());
  for (double m : state.bodies.mass) result.sample_mass += m;
  const double eq6_mass = spec.sample.length * spec.sample.height * spec.flume.width *
                          spec.sample.unit_weight / scenario::standard_gravity;

  // the time step from the smallest grain actually drawn, against every wall material.
  double smallest = sample.grains.front().diameter;
  for (const auto& g : sample.grains) smallest = std::min(smallest, g.diameter);
  std::vector<WallMaterial> materials;
  for (const Wall& w : scenario::flow_walls(spec)) materials.push_back(w.material);
  const TimeStep step = choose_time_step(
      contact_time_scale(world.model(), shape, smallest, materials), spec.run.dt_factor,
      spec.run.sampling_interval);
  world.set_time_step(step.dt);
  result.dt = step.dt;
  if (log) {
    *log << fmt::format(
        "talus {}: {} grains ({}), {} spheres; sample mass {:.3f} kg = {:.3f} x V_t gamma_t / g\n"
        "  dt = {:.4g} s ({} steps per {:g} s sample), {:.1f}x below the stability limit; {} threads\n",
        result.test_name, result.grains, spec.grain.shape, result.spheres, result.sample_mass,
        result.sample_mass / eq6_mass, step.dt, step.steps_per_interval,
        spec.run.sampling_interval, step.margin(), threads);
  }
  // only now, with the sample built, is the folder touched: bad input leaves nothing behind.
  prepare_output_folder(options.out, options.force);
  const double setup_seconds = seconds_since(run_start);

  // settling: against the closed gate, walls raised to hold the cloud, numerical damping.
  const auto settle_start = Clock::now();
  world.set_walls(scenario::settling_walls(spec, sample.cloud_top + 0.05));
  world.set_numerical_damping(spec.settling.damping);
  const long long max_settle_intervals =
      std::llround(std::ceil(spec.settling.max_time / spec.run.sampling_interval));
  long long settle_intervals = 0;
  Progress settling(log, "settling", 0, spec.settling.max_time);
  double settle_speed = fastest_speed(state);
  // the grains start at rest: the speed test counts only once the cloud's top could have
  // fallen onto the base, sqrt(2 top / g_z).
  const double fall_time = std::sqrt(2 * sample.cloud_top / std::abs(world.model().gravity.z()));
  while (settle_intervals < max_settle_intervals) {
    for (long s = 0; s < step.steps_per_interval; ++s) world.step();
    ++settle_intervals;
    guard(state, fmt::format("{:.4f} s into settling", settle_intervals * spec.run.sampling_interval), spec);
    settle_speed = fastest_speed(state);
    settling.update(settle_intervals * spec.run.sampling_interval, state.step);
    if (settle_intervals * spec.run.sampling_interval > fall_time &&
        settle_speed < spec.settling.speed_threshold)
      break;
  }
  const double settle_time = settle_intervals * spec.run.sampling_interval;
  settling.finish(settle_time, state.step);
  const double gate = spec.sample.gate_position.value_or(spec.sample.length);
  const nlohmann::json profile = surface_profile(state, gate);
  const double settle_seconds = seconds_since(settle_start);
  const long long settle_steps = state.step;

  // gate removal at t = 0: the flume's own walls, no numerical damping.
  const auto flow_start = Clock::now();
  world.set_walls(scenario::flow_walls(spec));
  world.set_numerical_damping(0);
  MomentumAccount& account = result.momentum;
  account.momentum_start = momentum_x(state);
  account.wall_impulse.assign(state.walls.size(), 0.0);
  for (const Wall& w : state.walls) account.wall_names.push_back(w.name);
  const std::vector<double> heights = scenario::segment_heights(spec);
  const int segments = spec.flume.segment_count;

  PartFile forces(options.out / "wall_forces.csv");
  PartFile energy(options.out / "energy.csv");
  PartFile window(options.out / "flow_window.csv");
  window.stream() << "t,grain,z,v_x\n";
  const long long window_every = std::max(1LL, std::llround(window_interval / spec.run.sampling_interval));
  const double window_far = spec.flume.length - window_upstream_far;
  const double window_near = spec.flume.length - window_upstream_near;
  std::string header = "t";
  for (int i = 1; i <= segments; ++i) header += fmt::format(",F{}", i);
  forces.stream() << header << ",F_total,M\n";
  energy.stream() << "t,E_translational,E_rotational\n";
  const long long intervals = std::llround(spec.run.flow_time / spec.run.sampling_interval);
  Progress flow(log, "flow", 0, spec.run.flow_time);
  std::vector<double> values(segments + 2);
  for (long long k = 1; k <= intervals; ++k) {
    for (long s = 0; s < step.steps_per_interval; ++s) world.step();
    SensorSums& sums = world.sensors();
    const double t = k * spec.run.sampling_interval;
    guard(state, fmt::format("t = {:.4f} s", t), spec);
    double total = 0, moment = 0;
    for (int i = 0; i < segments; ++i) {
      values[i] = sums.bin_load[scenario::end_wall][i] / (sums.steps * spec.flume.width);
      total += values[i];
      moment += values[i] * heights[i];
    }
    values[segments] = total;
    values[segments + 1] = moment;
    forces.stream() << row(t, values);
    for (size_t w = 0; w < sums.wall_force.size(); ++w)
      account.wall_impulse[w] -= sums.wall_force[w].x() * step.dt;  // the wall's push on grains
    sums.reset(state.walls);
    const KineticEnergy e = kinetic_energy(state);
    energy.stream() << row(t, {e.translational, e.rotational});
    if (k % window_every == 0) {
      for (size_t i = 0; i < state.bodies.size(); ++i) {
        const Vec3& x = state.bodies.position[i];
        if (x.x() >= window_far && x.x() <= window_near)
          window.stream() << fmt::format("{:.9g},{},{:.6g},{:.6g}\n", t, i, x.z(),
                                         state.bodies.velocity[i].x());
      }
    }
    result.peak_total = std::max(result.peak_total, total);
    result.final_total = total;
    flow.update(t, state.step - settle_steps);
  }
  flow.finish(intervals * spec.run.sampling_interval, state.step - settle_steps);
  account.momentum_end = momentum_x(state);
  account.gravity_impulse = result.sample_mass * world.model().gravity.x() *
                            (intervals * step.steps_per_interval) * step.dt;
  const double flow_seconds = seconds_since(flow_start);
  const long long flow_steps = state.step - settle_steps;

  // outputs: everything in run.json is reproducible; the clock goes to timing.json.
  const auto output_start = Clock::now();
  forces.finish();
  energy.finish();
  window.finish();
  nlohmann::json run = {
      {"talus_version", TALUS_VERSION},
      {"test", result.test_name},
      {"seed", spec.run.seed},
      {"grains", result.grains},
      {"spheres", result.spheres},
      {"sample_mass_kg", result.sample_mass},
      {"sample_mass_over_eq6", result.sample_mass / eq6_mass},
      {"d50_m", scenario::resolved_d50(spec)},
      {"dt_s", step.dt},
      {"dt_margin", step.margin()},
      {"steps_per_interval", step.steps_per_interval},
      {"settling", {{"time_s", settle_time}, {"fastest_grain_mps", settle_speed}, {"steps", settle_steps}}},
      {"settled_surface", profile},
      {"flow", {{"time_s", intervals * spec.run.sampling_interval}, {"steps", flow_steps}}},
      {"scenario", scenario::resolved_json(spec)},
  };
  write_file(options.out / "run.json", run.dump(2) + "\n");
  const double total_seconds = seconds_since(run_start);
  nlohmann::json stages = nlohmann::json::object();
  for (size_t s = 0; s < stage_names.size(); ++s)
    stages[std::string(stage_names[s])] = world.stage_seconds()[s];
  const double sphere_steps = static_cast<double>(state.step) * result.spheres;
  nlohmann::json timing = {
      {"threads", threads},
      {"wall_seconds",
       {{"setup", setup_seconds}, {"settling", settle_seconds}, {"flow", flow_seconds},
        {"output", seconds_since(output_start)}, {"total", total_seconds}}},
      {"engine_stage_seconds", stages},
      {"steps", state.step},
      {"steps_per_second", state.step / (settle_seconds + flow_seconds)},
      {"ns_per_sphere_step", 1e9 * (settle_seconds + flow_seconds) / sphere_steps},
      {"neighbour_builds", state.neighbour_builds},
  };
  write_file(options.out / "timing.json", timing.dump(2) + "\n");
  if (log) {
    *log << fmt::format(
        "  F_total peak {:.1f} N/m, final {:.1f} N/m; wall time {:.1f} s ({:.1f} ns per sphere-step)\n"
        "  results in {}\n",
        result.peak_total, result.final_total, total_seconds, 1e9 * (settle_seconds + flow_seconds) / sphere_steps,
        options.out.string());
  }
  return result;
}

}  // namespace talus::runner
