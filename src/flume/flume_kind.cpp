#include "flume/flume_kind.h"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "engine/spatial_sort.h"
#include "engine/time_step.h"
#include "flume/geometry.h"
#include "flume/measurements.h"
#include "flume/net.h"
#include "flume/net_records.h"
#include "flume/obstacles.h"
#include "flume/packing.h"
#include "flume/sample.h"
#include "flume/settled_sample.h"
#include "flume/spec.h"
#include "flume/test_name.h"
#include "runner/output_files.h"
#include "scenario/keys.h"

namespace talus::runner {

// beside the struct, where json's lookup finds it: the flume's checkpoint counters hold one.
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(MomentumAccount, momentum_start, momentum_end, gravity_impulse,
                                   wall_impulse, wall_names)

}  // namespace talus::runner

namespace talus::flume {
namespace {

using runner::MomentumAccount;
using runner::PartFile;
using runner::Phase;
using runner::RunResult;
using runner::ScenarioKind;
using runner::WallPatchLoads;
using scenario::ScenarioSpec;

// the files, in order; then one wall_forces_<name>.csv per barrier upstream of the end wall,
// then obstacles.csv where there are obstacles, then anchors.csv and net.csv where there is a
// net.
enum Part { wall_forces_part, energy_part, window_part, overflow_part, first_barrier_part };

std::string row(double t, const std::vector<double>& values) {
  std::string out = fmt::format("{:.9g}", t);
  for (double v : values) out += fmt::format(",{:.9g}", v);
  return out + "\n";
}

// the counters a resumed run continues from.
struct FlumeCounters {
  double holding_height = 0;  // m, of the settling walls
  double fall_time = 0;       // s, before the settling speed test counts
  double settle_speed = 0;    // m/s, the fastest grain at the last settling interval
  long long settle_intervals = 0, settle_steps = 0, flow_intervals = 0;
  nlohmann::json profile;  // the settled surface
  MomentumAccount account;
  double peak_total = 0, final_total = 0;  // N/m, raw F_total rows

  NLOHMANN_DEFINE_TYPE_INTRUSIVE(FlumeCounters, holding_height, fall_time, settle_speed,
                                 settle_intervals, settle_steps, flow_intervals, profile, account,
                                 peak_total, final_total)
};

class FlumeKind : public ScenarioKind {
 public:
  explicit FlumeKind(ScenarioSpec spec)
      : spec_(std::move(spec)),
        barriers_(barriers(spec_)),
        obstacles_(place_obstacles(spec_)),
        nets_(place_nets(spec_)) {}

  Model model() const override { return flume_model(spec_); }
  std::string test_name() const override { return flume::test_name(spec_); }

  std::vector<Phase> phases() const override {
    const double dt_sample = spec_.run.sampling_interval;
    // a packing is settled already: its settling phase holds no interval.
    const long long settling =
        sections(spec_).sample.packing.empty()
            ? std::llround(std::ceil(sections(spec_).settling.max_time / dt_sample))
            : 0;
    return {{"settling", settling, false},
            {"flow", std::llround(spec_.run.flow_time / dt_sample), true}};
  }

  nlohmann::json build(World& world, std::ostream* log) override {
    const ClumpTemplate& shape = world.model().shapes[0];
    double smallest = 1e300, mass = 0;
    if (sections(spec_).sample.packing.empty()) {
      const Sample sample = build_sample(spec_, shape.bounding_radius);
      for (const Grain& g : sample.grains) {
        BodyPose pose;  // at rest
        pose.position = g.position;
        pose.orientation = g.orientation;
        world.add_body(0, g.diameter, pose);
        smallest = std::min(smallest, g.diameter);
      }
      c_.holding_height = sample.cloud_top + wall_margin_m;
      c_.fall_time = std::sqrt(2 * sample.cloud_top / std::abs(world.model().gravity.z()));
    } else {
      smallest = add_packing(world);
    }
    for (double m : world.state().bodies.mass) mass += m;
    // the net after the grains: its nodes' ids follow theirs.
    double net_time = 1e300;  // unit: s
    for (const PlacedNet& net : nets_) {
      // the stiffest grain sphere: the largest member of the largest grain.
      double member = 0, largest = 0;
      for (double r : shape.member_radius) member = std::max(member, 2 * r);
      for (size_t i = 0; i < world.state().bodies.size(); ++i)
        largest = std::max(largest, world.state().bodies.diameter[i]);
      const double grain_k = world.model().grain.young_modulus * member * largest;  // unit: N/m
      net_time = std::min(net_time, net_time_scale(net, world.model().wires, grain_k));
      add_net(world, net, node_shape, 0);
    }
    // the time step from the smallest grain actually drawn, against every wall material, and
    // the net's nodes on their wires.
    std::vector<WallMaterial> materials;
    for (const Wall& w : flow_walls(spec_)) materials.push_back(w.material);
    const double grain_time = contact_time_scale(world.model(), shape, smallest, materials);
    const TimeStep step = choose_time_step(std::min(grain_time, net_time), spec_.run.dt_factor,
                                           spec_.run.sampling_interval);
    const double eq6_mass = sections(spec_).sample.length * sections(spec_).sample.height *
                            sections(spec_).flume.width * sections(spec_).sample.unit_weight /
                            scenario::standard_gravity;
    if (log) {
      *log << fmt::format(
          "talus {}: {} grains ({}), {} spheres; sample mass {:.3f} kg = {:.3f} x V_t gamma_t / g\n"
          "  dt = {:.4g} s ({} steps per {:g} s sample), {:.1f}x below the stability limit; {} "
          "threads\n",
          test_name(), world.state().bodies.size() - node_count(), spec_.grain.shape,
          world.state().spheres.size(), mass, mass / eq6_mass, step.dt, step.steps_per_interval,
          spec_.run.sampling_interval, step.margin(), omp_get_max_threads());
    }
    if (log && !nets_.empty())
      *log << fmt::format(
          "  net \"{}\": {} nodes, {} anchors, {} wires; its time scale {:.3g} s against the "
          "grains' {:.3g} s{}\n",
          nets_[0].name, nets_[0].position.size(), nets_[0].anchor.size(), nets_[0].links.size(),
          net_time, grain_time, net_time < grain_time ? " (it sets the step)" : "");
    nlohmann::json basics = {{"grains", world.state().bodies.size() - node_count()},
                             {"spheres", world.state().spheres.size()},
                             {"sample_mass_kg", mass},
                             {"sample_mass_over_eq6", mass / eq6_mass},
                             {"dt_s", step.dt},
                             {"dt_margin", step.margin()},
                             {"steps_per_interval", step.steps_per_interval},
                             {"flow_window",
                              {{"upstream_far_m", window_upstream_far},
                               {"upstream_near_m", window_upstream_near},
                               {"interval_s", window_interval}}}};
    if (!nets_.empty()) basics["net"] = net_json(nets_[0], net_time);
    return basics;
  }

  // the grains of sample.packing as they lie, moving as they moved; returns the smallest
  // diameter. each must weigh what the file says under this scenario's grain model.
  double add_packing(World& world) {
    const std::string& path = sections(spec_).sample.packing;
    double smallest = 1e300, top = 0;
    for (const PackedGrain& g : read_packing(path)) {
      const Index i = world.add_body(0, g.diameter,
                                     {g.position, g.orientation, g.velocity, g.angular_velocity});
      const double mass = world.state().bodies.mass[i];
      if (std::abs(mass - g.mass) > 1e-9 * g.mass)
        throw scenario::ScenarioError(
            fmt::format(
                "sample.packing = \"{}\": grain {} weighs {:.9g} kg there and {:.9g} kg as a "
                "{} of grain.unit_weight = {:g} N/m^3: read it with the grain model it "
                "was made with",
                path, g.id, g.mass, mass, spec_.grain.shape, spec_.grain.unit_weight),
            "sample.packing");
      smallest = std::min(smallest, g.diameter);
      top = std::max(top, g.position.z() + g.diameter);  // a member reaches < D from the centre
    }
    // the settling phase holds no step, but its walls are set up: above the packing, as ever.
    c_.holding_height = top + wall_margin_m;
    return smallest;
  }

  std::vector<std::pair<std::string, std::string>> part_files() const override {
    auto forces_header = [](const Barrier& b) {
      std::string header = "t";
      for (int i = 1; i <= b.segments; ++i) header += fmt::format(",F{}", i);
      return header + ",F_total,M";
    };
    std::string overflow = "t";
    for (const Barrier& b : barriers_) overflow += "," + b.name;
    std::vector<std::pair<std::string, std::string>> files = {
        {"wall_forces.csv", forces_header(barriers_.back())},
        {"energy.csv", "t,E_translational,E_rotational"},
        {"flow_window.csv", "t,grain,z,v_x"},
        {"overflow.csv", overflow}};
    for (size_t i = 0; i + 1 < barriers_.size(); ++i)
      files.emplace_back("wall_forces_" + barriers_[i].name + ".csv", forces_header(barriers_[i]));
    if (!obstacles_.empty()) files.emplace_back("obstacles.csv", obstacles_header(obstacles_));
    if (!nets_.empty()) {
      files.emplace_back("anchors.csv", anchors_header(nets_[0]));
      files.emplace_back("net.csv", net_header(nets_[0]));
    }
    return files;
  }

  void configure(World& world, const Phase& phase) override {
    if (phase.name == "settling") {
      // against the closed gate, walls raised to hold the cloud, numerical damping.
      std::vector<Wall> walls = settling_walls(spec_, c_.holding_height);
      std::vector<Sensor> sensors = sensors_of(walls);
      world.set_walls(std::move(walls), std::move(sensors));
      world.set_numerical_damping(sections(spec_).settling.damping);
    } else {
      // gate removal at t = 0: the flume's own walls, no numerical damping.
      std::vector<Wall> walls = flow_walls(spec_);
      std::vector<Sensor> sensors = sensors_of(walls);
      world.set_walls(std::move(walls), std::move(sensors));
      world.set_numerical_damping(0);
    }
  }

  bool record(World& world, const Phase& phase, long long k,
              std::vector<std::unique_ptr<PartFile>>& parts) override {
    if (phase.name == "settling") {
      const State& state = world.state();
      c_.settle_intervals = k;
      c_.settle_speed = fastest_speed(state);
      // the grains start at rest: the speed test counts once the cloud could have fallen.
      const double elapsed = k * spec_.run.sampling_interval;
      return elapsed > c_.fall_time && c_.settle_speed < sections(spec_).settling.speed_threshold;
    }
    record_flow(world, k, parts);
    return false;
  }

  Files end_phase(World& world, const Phase& phase) override {
    if (phase.name != "settling") return {};
    const State& state = world.state();
    const double gate =
        sections(spec_).sample.gate_position.value_or(sections(spec_).sample.length);
    c_.profile = surface_profile(state, gate);
    c_.settle_steps = state.step;
    c_.account.momentum_start = momentum_x(state);
    net_start_ = node_positions(state);  // the net's deflection counts from its sag
    const std::vector<Wall> flow = flow_walls(spec_);
    c_.account.wall_impulse.assign(flow.size(), 0.0);
    c_.account.wall_names.clear();
    for (const Wall& w : flow) c_.account.wall_names.push_back(w.name);
    if (!nets_.empty()) {
      c_.account.wall_impulse.push_back(0);
      c_.account.wall_names.push_back(nets_[0].name + " anchors");
    }
    // the sample as the gate opens: another code can start its flow from these grains.
    return {{"settled_grains.csv", settled_grains_csv(state)},
            {"settled_spheres.csv", settled_spheres_csv(state)}};
  }

  WallPatchLoads frame_loads(const World& world) const override {
    const SensorSums& sums = world.sensors();
    const double width = sections(spec_).flume.width;
    const double steps = static_cast<double>(std::max(1LL, sums.steps));
    WallPatchLoads loads;
    loads.sensors = sums.sensors;
    for (const SensorReading& reading : sums.reading) {
      loads.segment_force_per_width.emplace_back();
      for (double bin : reading.bin_load)
        loads.segment_force_per_width.back().push_back(bin / (steps * width));
    }
    for (const Vec3& f : sums.wall_force)
      loads.wall_force_per_width.push_back(f.norm() / (steps * width));
    return loads;
  }

  // a net's start positions only where there is a net: a run without one keeps its bytes.
  nlohmann::json progress_json() const override {
    nlohmann::json j = c_;
    if (!nets_.empty()) {
      nlohmann::json start = nlohmann::json::array();
      for (const Vec3& x : net_start_) start.push_back({x.x(), x.y(), x.z()});
      j["net_start"] = start;
    }
    return j;
  }
  void restore_progress(const nlohmann::json& progress) override {
    progress.get_to(c_);
    net_start_.clear();
    if (progress.contains("net_start"))
      for (const auto& x : progress.at("net_start"))
        net_start_.emplace_back(x.at(0).get<double>(), x.at(1).get<double>(),
                                x.at(2).get<double>());
  }

  void finish(const World& world, nlohmann::json& run, RunResult& result) override {
    const State& state = world.state();
    const long long flow_steps = state.step - c_.settle_steps;
    const double dt = run.at("dt_s");
    result.peak_total = c_.peak_total;
    result.final_total = c_.final_total;
    result.momentum = c_.account;
    result.momentum.momentum_end = momentum_x(state);
    double net_mass = 0;  // unit: kg, the nodes': they are bodies of the account too
    for (const PlacedNet& net : nets_)
      for (double m : net.mass) net_mass += m;
    result.momentum.gravity_impulse =
        (result.sample_mass + net_mass) * world.model().gravity.x() * flow_steps * dt;
    run["d50_m"] = resolved_d50(spec_);
    run["settling"] = {{"time_s", c_.settle_intervals * spec_.run.sampling_interval},
                       {"fastest_grain_mps", c_.settle_speed},
                       {"steps", c_.settle_steps}};
    run["settled_surface"] = c_.profile;
    nlohmann::json barriers = nlohmann::json::array();
    for (size_t i = 0; i < barriers_.size(); ++i) {
      const Barrier& b = barriers_[i];
      const bool end = i + 1 == barriers_.size();
      barriers.push_back({{"name", b.name},
                          {"x_m", b.x},
                          {"height_m", b.height},
                          {"inclination_deg", b.inclination_deg},
                          {"segments", b.segments},
                          {"segment_length_m", b.segment_length},
                          {"file", end ? "wall_forces.csv" : "wall_forces_" + b.name + ".csv"}});
    }
    run["barriers"] = barriers;
    if (!obstacles_.empty()) run["obstacles"] = obstacles_json(obstacles_);
    long outside = 0;  // grains thrown out of the flume
    for (size_t i = 0; i < state.bodies.size(); ++i)
      outside += state.bodies.shape[i] == grain_shape &&
                 !in_domain(world.model(), state.bodies.position[i]);
    run["flow"] = {{"time_s", c_.flow_intervals * spec_.run.sampling_interval},
                   {"steps", flow_steps},
                   {"grains_outside_flume", outside}};
  }

 private:
  ScenarioSpec spec_;
  std::vector<Barrier> barriers_;          // the end wall last; sensor i is barrier i's
  std::vector<PlacedObstacle> obstacles_;  // sensors 3 o .. 3 o + 2 after the barriers' are o's
  std::vector<PlacedNet> nets_;            // one at most; its anchors are the world's from 0
  std::vector<Vec3> net_start_;            // unit: m, its nodes as the flow began, in id order
  FlumeCounters c_;

  size_t node_count() const {
    size_t n = 0;
    for (const PlacedNet& net : nets_) n += net.position.size();
    return n;
  }

  // the barriers' sensors, then the obstacles' (their walls follow the barriers').
  std::vector<Sensor> sensors_of(const std::vector<Wall>& walls) const {
    std::vector<Sensor> sensors = barrier_sensors(spec_, walls);
    const Index first = static_cast<Index>(first_barrier + barriers_.size() - 1);
    for (Sensor& s : obstacle_sensors(obstacles_, first)) sensors.push_back(std::move(s));
    return sensors;
  }

  void record_flow(World& world, long long k, std::vector<std::unique_ptr<PartFile>>& parts) {
    const State& state = world.state();
    const double dt = world.time_step();
    const double window_far = sections(spec_).flume.length - window_upstream_far;
    const double window_near = sections(spec_).flume.length - window_upstream_near;
    const long long window_every =
        std::max(1LL, std::llround(window_interval / spec_.run.sampling_interval));
    const double t = k * spec_.run.sampling_interval;
    c_.flow_intervals = k;
    SensorSums& sums = world.sensors();
    const std::vector<double> values =
        barrier_row(sums, barriers_.size() - 1, barriers_.back(), sections(spec_).flume.width);
    const double total = values[values.size() - 2];
    parts[wall_forces_part]->stream() << row(t, values);
    for (size_t i = 0; i + 1 < barriers_.size(); ++i)
      parts[first_barrier_part + i]->stream()
          << row(t, barrier_row(sums, i, barriers_[i], sections(spec_).flume.width));
    for (size_t w = 0; w < sums.wall_force.size(); ++w)
      c_.account.wall_impulse[w] -= sums.wall_force[w].x() * dt;  // the wall's push on grains
    size_t part = first_barrier_part + barriers_.size() - 1;
    if (!obstacles_.empty())
      parts[part++]->stream() << row(t, obstacle_row(sums, barriers_.size(), obstacles_.size()));
    if (!nets_.empty()) {
      // the anchors' load as momentum the world lost to them, sampled at the interval's end.
      const std::vector<double> net_values =
          net_row(state, nets_[0], 0, net_start_, world.link_energies());
      c_.account.wall_impulse.back() -= net_values[1] * spec_.run.sampling_interval;
      parts[part++]->stream() << row(t, anchors_row(state, nets_[0], 0));
      parts[part++]->stream() << row(t, net_values);
    }
    sums.reset();
    const KineticEnergy e = kinetic_energy(state, grain_shape);
    parts[energy_part]->stream() << row(t, {e.translational, e.rotational});
    parts[overflow_part]->stream() << row(t, overflow(state, barriers_));
    if (k % window_every == 0)
      parts[window_part]->stream() << window_rows(state, t, window_far, window_near);
    c_.peak_total = std::max(c_.peak_total, total);
    c_.final_total = total;
  }
};

}  // namespace

std::unique_ptr<ScenarioKind> make_flume_kind(const ScenarioSpec& spec) {
  return std::make_unique<FlumeKind>(spec);
}

}  // namespace talus::flume
