#include "runner/flume_run.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <nlohmann/json.hpp>

#include "engine/divergence.h"
#include "engine/spatial_sort.h"
#include "engine/time_step.h"
#include "engine/world.h"
#include "runner/checkpoint.h"
#include "runner/output_files.h"
#include "runner/progress.h"
#include "runner/vtk_output.h"
#include "scenario/flume.h"
#include "scenario/keys.h"
#include "scenario/sample.h"
#include "scenario/test_name.h"

namespace talus::runner {
namespace {

using scenario::ScenarioSpec;
using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

volatile std::sig_atomic_t pending_signal = 0;
extern "C" void remember_signal(int signal_number) {
  pending_signal = signal_number;
}

// the flow-thickness window of the paper: grains 0.40-0.50 m upstream of the wall, every 5 ms.
constexpr double window_upstream_far = 0.50, window_upstream_near = 0.40;  // m
constexpr double window_interval = 0.005;                                  // s
// overlaps beyond this share of the smaller radius stop the run: impacts at 4 m/s reach ~3 %.
constexpr double overlap_limit = 0.2;
const char* const part_names[] = {"wall_forces.csv", "energy.csv", "flow_window.csv"};

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

double fastest_speed(const State& s) {
  double fastest2 = 0;
  for (const Vec3& v : s.bodies.velocity) fastest2 = std::max(fastest2, v.squaredNorm());
  return std::sqrt(fastest2);
}

double momentum_x(const State& s) {
  double p = 0;  // in id order
  for (const Index i : index_by_id(s.bodies.id)) p += s.bodies.mass[i] * s.bodies.velocity[i].x();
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
  return {{"bin_width_m", bin},
          {"x_m", centre},
          {"top_m", top},
          {"max_m", *std::max_element(top.begin(), top.end())}};
}

std::string row(double t, const std::vector<double>& values) {
  std::string out = fmt::format("{:.9g}", t);
  for (double v : values) out += fmt::format(",{:.9g}", v);
  return out + "\n";
}

// the counters a resumed run continues from; all of it goes into the checkpoint.
struct Counters {
  std::string phase = "settling";  // settling, flow
  double holding_height = 0;       // m, of the settling walls
  double fall_time = 0;            // s, before the settling speed test counts
  long long settle_intervals = 0;
  double settle_speed = 0;
  long long settle_steps = 0;
  nlohmann::json profile;
  long long flow_intervals = 0;
  MomentumAccount account;
  double peak_total = 0, final_total = 0;
  nlohmann::json basics;  // counts, mass, dt: what run.json reports of the set-up
  std::vector<std::pair<double, std::string>> vtk_frames;  // (t, frame stem) written so far

  nlohmann::json to_json() const {
    return {{"phase", phase},
            {"holding_height", holding_height},
            {"fall_time", fall_time},
            {"settle_intervals", settle_intervals},
            {"settle_speed", settle_speed},
            {"settle_steps", settle_steps},
            {"profile", profile},
            {"flow_intervals", flow_intervals},
            {"momentum_start", account.momentum_start},
            {"wall_impulse", account.wall_impulse},
            {"wall_names", account.wall_names},
            {"peak_total", peak_total},
            {"final_total", final_total},
            {"basics", basics},
            {"vtk_frames", vtk_frames}};
  }
  static Counters from_json(const nlohmann::json& j) {
    Counters c;
    c.phase = j.at("phase");
    c.holding_height = j.at("holding_height");
    c.fall_time = j.at("fall_time");
    c.settle_intervals = j.at("settle_intervals");
    c.settle_speed = j.at("settle_speed");
    c.settle_steps = j.at("settle_steps");
    c.profile = j.at("profile");
    c.flow_intervals = j.at("flow_intervals");
    c.account.momentum_start = j.at("momentum_start");
    c.account.wall_impulse = j.at("wall_impulse").get<std::vector<double>>();
    c.account.wall_names = j.at("wall_names").get<std::vector<std::string>>();
    c.peak_total = j.at("peak_total");
    c.final_total = j.at("final_total");
    c.basics = j.at("basics");
    c.vtk_frames = j.at("vtk_frames").get<std::vector<std::pair<double, std::string>>>();
    return c;
  }
};

class FlumeRun {
 public:
  FlumeRun(ScenarioSpec spec, RunOptions options)
      : spec_(std::move(spec)), options_(std::move(options)), world_(scenario::flume_model(spec_)) {
    if (options_.threads > 0) omp_set_num_threads(options_.threads);
  }

  // a new run: sample, time step, then (and only then) the output folder.
  void start() {
    const auto began = Clock::now();
    const ClumpTemplate& shape = world_.model().shapes[0];
    const scenario::Sample sample = scenario::build_sample(spec_, shape.bounding_radius);
    double smallest = sample.grains.front().diameter, mass = 0;
    for (const scenario::Grain& g : sample.grains) {
      BodyPose pose;  // at rest
      pose.position = g.position;
      pose.orientation = g.orientation;
      world_.add_body(0, g.diameter, pose);
      smallest = std::min(smallest, g.diameter);
    }
    for (double m : world_.state().bodies.mass) mass += m;
    // the time step from the smallest grain actually drawn, against every wall material.
    std::vector<WallMaterial> materials;
    for (const Wall& w : scenario::flow_walls(spec_)) materials.push_back(w.material);
    const TimeStep step =
        choose_time_step(contact_time_scale(world_.model(), shape, smallest, materials),
                         spec_.run.dt_factor, spec_.run.sampling_interval);
    const double eq6_mass = spec_.sample.length * spec_.sample.height * spec_.flume.width *
                            spec_.sample.unit_weight / scenario::standard_gravity;
    c_.basics = {{"grains", world_.state().bodies.size()},
                 {"spheres", world_.state().spheres.size()},
                 {"sample_mass_kg", mass},
                 {"sample_mass_over_eq6", mass / eq6_mass},
                 {"dt_s", step.dt},
                 {"dt_margin", step.margin()},
                 {"steps_per_interval", step.steps_per_interval}};
    c_.holding_height = sample.cloud_top + 0.05;
    c_.fall_time = std::sqrt(2 * sample.cloud_top / std::abs(world_.model().gravity.z()));
    if (options_.log) {
      *options_.log << fmt::format(
          "talus {}: {} grains ({}), {} spheres; sample mass {:.3f} kg = {:.3f} x V_t gamma_t / g\n"
          "  dt = {:.4g} s ({} steps per {:g} s sample), {:.1f}x below the stability limit; {} "
          "threads\n",
          scenario::test_name(spec_), world_.state().bodies.size(), spec_.grain.shape,
          world_.state().spheres.size(), mass, mass / eq6_mass, step.dt, step.steps_per_interval,
          spec_.run.sampling_interval, step.margin(), omp_get_max_threads());
    }
    prepare_output_folder(options_.out, options_.force);  // bad input has left nothing behind
    configure_phase();
    open_parts({});
    setup_seconds_ = seconds_since(began);
  }

  // a resumed run: state and counters from the checkpoint, parts cut back to its lengths.
  void resume(Checkpoint checkpoint) {
    c_ = Counters::from_json(nlohmann::json::parse(checkpoint.progress_json));
    configure_phase();
    world_.restore_state(std::move(checkpoint.state));
    resumed_at_ = interval() * spec_.run.sampling_interval;
    open_parts(checkpoint.part_lengths);
    if (options_.log)
      *options_.log << fmt::format("talus {}: resumed {} at {:.4f} s of simulated time\n",
                                   scenario::test_name(spec_), c_.phase, resumed_at_);
  }

  RunResult run() {
    const auto began = Clock::now();
    steps_at_start_ = world_.state().step;
    if (c_.phase == "settling") settle();
    const double settle_seconds = seconds_since(began);
    const auto flow_began = Clock::now();
    flow();
    return finish(settle_seconds, seconds_since(flow_began), seconds_since(began));
  }

 private:
  ScenarioSpec spec_;
  RunOptions options_;
  World world_;
  Counters c_;
  std::vector<std::unique_ptr<PartFile>> parts_;
  double resumed_at_ = 0;
  long long steps_at_start_ = 0;
  double setup_seconds_ = 0;  // sample placement and set-up, wall s

  long steps_per_interval() const { return c_.basics.at("steps_per_interval"); }
  long long interval() const { return c_.settle_intervals + c_.flow_intervals; }

  void configure_phase() {
    world_.set_time_step(c_.basics.at("dt_s").get<double>());
    if (c_.phase == "settling") {
      // against the closed gate, walls raised to hold the cloud, numerical damping.
      world_.set_walls(scenario::settling_walls(spec_, c_.holding_height));
      world_.set_numerical_damping(spec_.settling.damping);
    } else {
      // gate removal at t = 0: the flume's own walls, no numerical damping.
      world_.set_walls(scenario::flow_walls(spec_));
      world_.set_numerical_damping(0);
    }
  }

  void open_parts(const std::vector<std::uint64_t>& lengths) {
    parts_.clear();
    for (size_t i = 0; i < std::size(part_names); ++i) {
      const fs::path path = options_.out / part_names[i];
      if (lengths.empty()) {
        parts_.push_back(std::make_unique<PartFile>(path));
      } else {
        parts_.push_back(std::make_unique<PartFile>(path, lengths.at(i)));
      }
    }
    if (lengths.empty()) {
      std::string header = "t";
      for (int i = 1; i <= spec_.flume.segment_count; ++i) header += fmt::format(",F{}", i);
      parts_[0]->stream() << header << ",F_total,M\n";
      parts_[1]->stream() << "t,E_translational,E_rotational\n";
      parts_[2]->stream() << "t,grain,z,v_x\n";
    }
  }

  // once per interval: the divergence guard, then a checkpoint when due or asked for.
  void after_interval(const std::string& when) {
    const Divergence d = check_divergence(world_.state(), overlap_limit);
    if (d.found) {
      // the state as it diverged, for a look; a periodic checkpoint.bin (the last good state)
      // is kept as it was.
      save_checkpoint(options_.out / "checkpoint-diverged.bin");
      throw DivergenceError(fmt::format(
          "diverged at {}: {}; the state is in checkpoint-diverged.bin; rerun with a smaller time "
          "step (e.g. --set run.dt_factor={:g}) or check the stiffness keys",
          when, d.what, spec_.run.dt_factor / 4));
    }
    const double every = options_.checkpoint_every;
    const long long every_intervals =
        every > 0 ? std::max(1LL, std::llround(every / spec_.run.sampling_interval)) : 0;
    const int signal_number = pending_signal;
    if (signal_number != 0 || (every_intervals > 0 && interval() % every_intervals == 0)) {
      save_checkpoint(options_.out / "checkpoint.bin");
    }
    if (signal_number != 0) throw Interrupted(signal_number);
  }

  void save_checkpoint(const fs::path& file) {
    Checkpoint c;
    c.scenario_json = scenario::resolved_json(spec_).dump();
    c.progress_json = c_.to_json().dump();
    for (auto& part : parts_) c.part_lengths.push_back(part->length());
    c.state = world_.state();
    write_checkpoint(file, c);
  }

  void settle() {
    const State& state = world_.state();
    const double dt_sample = spec_.run.sampling_interval;
    const long long max_intervals = std::llround(std::ceil(spec_.settling.max_time / dt_sample));
    Progress progress(options_.log, "settling", 0, spec_.settling.max_time);
    while (c_.settle_intervals < max_intervals) {
      for (long s = 0; s < steps_per_interval(); ++s) world_.step();
      ++c_.settle_intervals;
      c_.settle_speed = fastest_speed(state);
      const double elapsed = c_.settle_intervals * dt_sample;
      progress.update(elapsed, state.step);
      // the grains start at rest: the speed test counts once the cloud could have fallen.
      const bool settled =
          elapsed > c_.fall_time && c_.settle_speed < spec_.settling.speed_threshold;
      if (settled) break;
      after_interval(fmt::format("{:.4f} s into settling", elapsed));
    }
    progress.finish(c_.settle_intervals * dt_sample, state.step);
    const double gate = spec_.sample.gate_position.value_or(spec_.sample.length);
    c_.profile = surface_profile(state, gate);
    c_.settle_steps = state.step;
    c_.phase = "flow";
    configure_phase();
    c_.account.momentum_start = momentum_x(state);
    c_.account.wall_impulse.assign(state.walls.size(), 0.0);
    for (const Wall& w : state.walls) c_.account.wall_names.push_back(w.name);
  }

  // a paraview frame: particles and walls, and both time series rewritten to include it.
  void write_frame(double t, const WallPatchLoads& loads) {
    const std::string stem = fmt::format("{:06d}", c_.vtk_frames.size());
    fs::create_directories(options_.out / "vtk");
    write_particles_vtu(options_.out / "vtk" / ("particles_" + stem + ".vtu"), world_.state());
    write_walls_vtu(options_.out / "vtk" / ("walls_" + stem + ".vtu"), world_.state(),
                    scenario::end_wall, loads);
    c_.vtk_frames.emplace_back(t, stem);
    for (const char* kind : {"particles", "walls"}) {
      std::vector<std::pair<double, std::string>> frames;
      for (const auto& [time, name] : c_.vtk_frames)
        frames.emplace_back(time, fmt::format("vtk/{}_{}.vtu", kind, name));
      write_pvd(options_.out / (std::string(kind) + ".pvd"), frames);
    }
  }

  void flow() {
    const State& state = world_.state();
    const long long vtk_every =
        options_.vtk_every > 0
            ? std::max(1LL, std::llround(options_.vtk_every / spec_.run.sampling_interval))
            : 0;
    if (vtk_every > 0 && c_.flow_intervals == 0 && c_.vtk_frames.empty()) {
      write_frame(0, {std::vector<double>(spec_.flume.segment_count, 0.0),
                      std::vector<double>(state.walls.size(), 0.0)});
    }
    const std::vector<double> heights = scenario::segment_heights(spec_);
    const int segments = static_cast<int>(spec_.flume.segment_count);
    const double width = spec_.flume.width, dt = world_.time_step();
    const double window_far = spec_.flume.length - window_upstream_far;
    const double window_near = spec_.flume.length - window_upstream_near;
    const long long window_every =
        std::max(1LL, std::llround(window_interval / spec_.run.sampling_interval));
    const long long intervals = std::llround(spec_.run.flow_time / spec_.run.sampling_interval);
    Progress progress(options_.log, "flow", 0, spec_.run.flow_time);
    std::vector<double> values(segments + 2);
    while (c_.flow_intervals < intervals) {
      for (long s = 0; s < steps_per_interval(); ++s) world_.step();
      const long long k = ++c_.flow_intervals;
      const double t = k * spec_.run.sampling_interval;
      SensorSums& sums = world_.sensors();
      double total = 0, moment = 0;
      for (int i = 0; i < segments; ++i) {
        values[i] = sums.bin_load[scenario::end_wall][i] / (sums.steps * width);
        total += values[i];
        moment += values[i] * heights[i];
      }
      values[segments] = total;
      values[segments + 1] = moment;
      parts_[0]->stream() << row(t, values);
      for (size_t w = 0; w < sums.wall_force.size(); ++w)
        c_.account.wall_impulse[w] -= sums.wall_force[w].x() * dt;  // the wall's push on grains
      if (vtk_every > 0 && k % vtk_every == 0) {
        WallPatchLoads loads{std::vector<double>(values.begin(), values.begin() + segments), {}};
        for (const Vec3& f : sums.wall_force)
          loads.wall_force_per_width.push_back(f.norm() / (sums.steps * width));
        write_frame(t, loads);
      }
      sums.reset(state.walls);
      const KineticEnergy e = kinetic_energy(state);
      parts_[1]->stream() << row(t, {e.translational, e.rotational});
      if (k % window_every == 0) {
        for (const Index i : index_by_id(state.bodies.id)) {
          const Vec3& x = state.bodies.position[i];
          if (x.x() >= window_far && x.x() <= window_near)
            parts_[2]->stream() << fmt::format("{:.9g},{},{:.6g},{:.6g}\n", t, state.bodies.id[i],
                                               x.z(), state.bodies.velocity[i].x());
        }
      }
      c_.peak_total = std::max(c_.peak_total, total);
      c_.final_total = total;
      progress.update(t, state.step - c_.settle_steps);
      after_interval(fmt::format("t = {:.4f} s", t));
    }
    progress.finish(intervals * spec_.run.sampling_interval, state.step - c_.settle_steps);
  }

  RunResult finish(double settle_seconds, double flow_seconds, double total_seconds) {
    const State& state = world_.state();
    RunResult result;
    result.test_name = scenario::test_name(spec_);
    result.grains = c_.basics.at("grains");
    result.spheres = c_.basics.at("spheres");
    result.sample_mass = c_.basics.at("sample_mass_kg");
    result.dt = c_.basics.at("dt_s");
    result.peak_total = c_.peak_total;
    result.final_total = c_.final_total;
    result.resumed_at = resumed_at_;
    result.momentum = c_.account;
    result.momentum.momentum_end = momentum_x(state);
    const long long flow_steps = c_.flow_intervals * steps_per_interval();
    result.momentum.gravity_impulse =
        result.sample_mass * world_.model().gravity.x() * flow_steps * result.dt;

    // everything in run.json is reproducible; the clock goes to timing.json.
    for (auto& part : parts_) part->finish();
    nlohmann::json run = c_.basics;
    run["talus_version"] = TALUS_VERSION;
    run["test"] = result.test_name;
    run["seed"] = spec_.run.seed;
    run["d50_m"] = scenario::resolved_d50(spec_);
    run["settling"] = {{"time_s", c_.settle_intervals * spec_.run.sampling_interval},
                       {"fastest_grain_mps", c_.settle_speed},
                       {"steps", c_.settle_steps}};
    run["settled_surface"] = c_.profile;
    long outside = 0;  // grains thrown out of the flume
    for (const Vec3& x : state.bodies.position) outside += !in_domain(world_.model(), x);
    run["flow"] = {{"time_s", c_.flow_intervals * spec_.run.sampling_interval},
                   {"steps", flow_steps},
                   {"grains_outside_flume", outside}};
    run["scenario"] = scenario::resolved_json(spec_);
    write_file(options_.out / "run.json", run.dump(2) + "\n");
    nlohmann::json stages = nlohmann::json::object();
    for (size_t s = 0; s < stage_names.size(); ++s)
      stages[std::string(stage_names[s])] = world_.stage_seconds()[s];
    const double stepped = settle_seconds + flow_seconds;
    const double sphere_steps = static_cast<double>(state.step - steps_at_start_) * result.spheres;
    nlohmann::json timing = {
        {"threads", omp_get_max_threads()},
        {"resumed_at_s", resumed_at_},
        {"wall_seconds",
         {{"setup", setup_seconds_},
          {"settling", settle_seconds},
          {"flow", flow_seconds},
          {"total", setup_seconds_ + total_seconds}}},
        {"engine_stage_seconds", stages},
        {"steps", state.step},
        {"steps_per_second", stepped > 0 ? (state.step - steps_at_start_) / stepped : 0.0},
        {"ns_per_sphere_step", stepped > 0 ? 1e9 * stepped / sphere_steps : 0.0},
        {"neighbour_builds", state.neighbour_builds},
    };
    write_file(options_.out / "timing.json", timing.dump(2) + "\n");
    std::error_code ignore;
    fs::remove(options_.out / "checkpoint.bin", ignore);  // the run is whole: nothing to resume
    if (options_.log) {
      *options_.log << fmt::format(
          "  F_total peak {:.1f} N/m, final {:.1f} N/m (raw 1 ms means); wall time {:.1f} s\n"
          "  results in {}\n",
          result.peak_total, result.final_total, setup_seconds_ + total_seconds,
          options_.out.string());
    }
    return result;
  }
};

}  // namespace

void install_signal_handlers() {
  std::signal(SIGINT, remember_signal);
  std::signal(SIGTERM, remember_signal);
}

RunResult run_flume(const ScenarioSpec& spec, const RunOptions& options) {
  pending_signal = 0;
  FlumeRun run(spec, options);
  run.start();
  return run.run();
}

RunResult resume_flume(const RunOptions& options) {
  pending_signal = 0;
  Checkpoint checkpoint = read_checkpoint(options.out / "checkpoint.bin");
  const ScenarioSpec spec =
      scenario::spec_from_json(nlohmann::json::parse(checkpoint.scenario_json));
  FlumeRun run(spec, options);
  run.resume(std::move(checkpoint));
  return run.run();
}

}  // namespace talus::runner
