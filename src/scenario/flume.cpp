#include "scenario/flume.h"

#include <cmath>
#include <numbers>

namespace talus::scenario {
namespace {

WallMaterial material(const ScenarioSpec& s, const SurfaceSpec& surface) {
  const double walls = s.walls.young_modulus.value_or(10 * s.grain.young_modulus);
  return {surface.young_modulus.value_or(walls), surface.friction_deg};
}

Wall make_wall(const char* name, Vec3 origin, Vec3 u, Vec3 v, WallMaterial m) {
  Wall w;
  w.name = name;
  w.origin = origin;
  w.edge_u = u;
  w.edge_v = v;
  w.material = m;
  return w;
}

std::vector<Wall> walls(const ScenarioSpec& s, double side_height, bool with_gate) {
  const double L = s.flume.length, W = s.flume.width, H = s.flume.height;
  // each normal u x v points into the flume.
  std::vector<Wall> out = {
      make_wall("base", {0, 0, 0}, {L, 0, 0}, {0, W, 0}, material(s, s.walls.base)),
      make_wall("side y=0", {0, 0, 0}, {0, 0, side_height}, {L, 0, 0}, material(s, s.walls.sides)),
      make_wall("side y=W", {0, W, 0}, {L, 0, 0}, {0, 0, side_height}, material(s, s.walls.sides)),
      make_wall("back", {0, 0, 0}, {0, W, 0}, {0, 0, side_height}, material(s, s.walls.back)),
      make_wall("end", {L, W, 0}, {0, -W, 0}, {0, 0, H}, material(s, s.walls.end)),
  };
  out[end_wall].sensor_bins = static_cast<int>(s.flume.segment_count);  // <= 1000, checked
  out[end_wall].sensor_bin_size = s.flume.segment_height;
  if (with_gate) {
    const double gate = s.sample.gate_position.value_or(s.sample.length);
    out.push_back(make_wall("gate", {gate, W, 0}, {0, -W, 0}, {0, 0, side_height},
                            material(s, s.walls.gate)));
  }
  return out;
}

}  // namespace

std::vector<Wall> flow_walls(const ScenarioSpec& s) {
  return walls(s, s.flume.height, false);
}

std::vector<Wall> settling_walls(const ScenarioSpec& s, double holding_height) {
  return walls(s, std::max(holding_height, s.flume.height), true);
}

Vec3 flume_gravity(const ScenarioSpec& s) {
  const double a = s.flume.slope_deg * std::numbers::pi / 180;
  return standard_gravity * Vec3(std::sin(a), 0, -std::cos(a));
}

Model flume_model(const ScenarioSpec& s) {
  Model m;
  m.gravity = flume_gravity(s);
  m.grain.density = s.grain.unit_weight / standard_gravity;
  m.grain.young_modulus = s.grain.young_modulus;
  m.grain.friction_deg = s.grain.friction_deg;
  m.contact.restitution = s.contact.restitution;
  m.contact.tangential_ratio = s.contact.kt_over_kn;
  m.contact.damping_mass =
      s.contact.damping_mass == "member" ? DampingMass::member : DampingMass::body;
  m.shapes = {s.grain.shape == "sphere" ? sphere_template() : dyad_template()};
  m.skin = s.run.skin;
  m.sort_interval = s.run.sort_interval;
  // contacts are sought over the flume and well above it; a grain thrown out over a side or
  // the end wall flies on alone.
  const double margin = 0.05;  // m, more than a grain
  m.domain_lower = Vec3(-margin, -margin, -margin);
  m.domain_upper = Vec3(s.flume.length + margin, s.flume.width + margin, 10.0);
  return m;
}

std::vector<double> segment_heights(const ScenarioSpec& s) {
  std::vector<double> h;
  for (int i = 0; i < s.flume.segment_count; ++i) h.push_back((i + 0.5) * s.flume.segment_height);
  return h;
}

}  // namespace talus::scenario
