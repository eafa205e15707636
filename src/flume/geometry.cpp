#include "flume/geometry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "flume/net.h"
#include "flume/obstacles.h"

namespace talus::flume {

using scenario::ScenarioSpec;
using scenario::standard_gravity;

namespace {

WallMaterial material(const ScenarioSpec& s, const SurfaceSpec& surface) {
  const double walls = sections(s).walls.young_modulus.value_or(10 * s.grain.young_modulus);
  const FrictionRule rule =
      s.contact.friction_rule == "min" ? FrictionRule::min : FrictionRule::own;
  return {surface.young_modulus.value_or(walls),
          contact_friction_deg(rule, s.grain.friction_deg, surface.friction_deg)};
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

double inclination_deg(const ScenarioSpec& s, size_t i) {
  return sections(s).flume.barriers.inclination_deg.empty()
             ? 90
             : sections(s).flume.barriers.inclination_deg[i];
}

std::vector<Wall> walls(const ScenarioSpec& s, double side_height, bool with_gate) {
  const double L = sections(s).flume.length, W = sections(s).flume.width,
               H = sections(s).flume.height;
  // each normal u x v points into the flume (the end wall's and the barriers': upslope).
  std::vector<Wall> out = {
      make_wall("base", {0, 0, 0}, {L, 0, 0}, {0, W, 0}, material(s, sections(s).walls.base)),
      make_wall("side y=0", {0, 0, 0}, {0, 0, side_height}, {L, 0, 0},
                material(s, sections(s).walls.sides)),
      make_wall("side y=W", {0, W, 0}, {L, 0, 0}, {0, 0, side_height},
                material(s, sections(s).walls.sides)),
      make_wall("back", {0, 0, 0}, {0, W, 0}, {0, 0, side_height},
                material(s, sections(s).walls.back)),
      make_wall("end", {L, W, 0}, {0, -W, 0}, {0, 0, H}, material(s, sections(s).walls.end)),
  };
  const BarriersSpec& b = sections(s).flume.barriers;
  for (size_t i = 0; i < b.x.size(); ++i) {
    // the face from the foot at x up to the top at height, leaning by its inclination.
    const double a = inclination_deg(s, i) * std::numbers::pi / 180;
    const Vec3 face = b.height[i] / std::sin(a) * Vec3(std::cos(a), 0, std::sin(a));
    out.push_back(make_wall(fmt::format("barrier{}", i + 1).c_str(), {b.x[i], W, 0}, {0, -W, 0},
                            face, material(s, sections(s).walls.barrier)));
  }
  // the obstacles after the barriers, before the gate: their walls keep their indices (and
  // springs) from settling into the flow.
  for (Wall& w : obstacle_walls(place_obstacles(s))) out.push_back(std::move(w));
  if (with_gate) {
    const double gate = sections(s).sample.gate_position.value_or(sections(s).sample.length);
    out.push_back(make_wall("gate", {gate, W, 0}, {0, -W, 0}, {0, 0, side_height},
                            material(s, sections(s).walls.gate)));
  }
  return out;
}

}  // namespace

std::vector<Barrier> barriers(const ScenarioSpec& s) {
  std::vector<Barrier> out;
  const BarriersSpec& b = sections(s).flume.barriers;
  const double segment = sections(s).flume.segment_height;
  for (size_t i = 0; i < b.x.size(); ++i) {
    Barrier r;
    r.name = fmt::format("barrier{}", i + 1);
    r.wall = static_cast<Index>(first_barrier + i);
    r.x = b.x[i];
    r.height = b.height[i];
    r.inclination_deg = inclination_deg(s, i);
    const double face = b.height[i] / std::sin(inclination_deg(s, i) * std::numbers::pi / 180);
    // unset: the whole segments the face holds; a face shorter than one is one segment.
    const int fit = static_cast<int>(std::floor(face / segment + 1e-9));
    r.segments = b.segment_count.empty() ? std::max(1, fit) : static_cast<int>(b.segment_count[i]);
    r.segment_length = fit == 0 && b.segment_count.empty() ? face : segment;
    out.push_back(r);
  }
  Barrier end;
  end.name = "end";
  end.wall = end_wall;
  end.x = sections(s).flume.length;
  end.height = sections(s).flume.height;
  end.segments = static_cast<int>(sections(s).flume.segment_count);  // <= 1000, checked
  end.segment_length = segment;
  out.push_back(end);
  for (Barrier& r : out)
    for (int i = 0; i < r.segments; ++i) r.segment_heights.push_back((i + 0.5) * r.segment_length);
  return out;
}

std::vector<Sensor> barrier_sensors(const ScenarioSpec& s, const std::vector<Wall>& walls) {
  std::vector<Sensor> out;
  for (const Barrier& b : barriers(s))
    out.push_back(rectangle_sensor(b.name, b.wall, walls.at(b.wall), b.segments, b.segment_length));
  return out;
}

std::vector<Wall> flow_walls(const ScenarioSpec& s) {
  return walls(s, sections(s).flume.height, false);
}

std::vector<Wall> settling_walls(const ScenarioSpec& s, double holding_height) {
  return walls(s, std::max(holding_height, sections(s).flume.height), true);
}

Vec3 flume_gravity(const ScenarioSpec& s) {
  const double a = sections(s).flume.slope_deg * std::numbers::pi / 180;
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
  m.contact.dashpot =
      s.contact.dashpot == "continuous" ? DashpotStep::continuous : DashpotStep::stepped;
  m.shapes = {s.grain.shape == "sphere" ? sphere_template() : dyad_template()};
  // a net's nodes and wires after the grain's shape (one net at most: its rules).
  if (!sections(s).flume.nets.empty()) {
    m.shapes.push_back(node_template());
    m.wires = net_wires(sections(s).flume.nets.front());
  }
  m.skin = s.run.skin;
  m.sort_interval = s.run.sort_interval;
  // contacts are sought over the flume and well above it; a grain thrown out over a side or
  // the end wall flies on alone.
  const double margin = wall_margin_m;
  m.domain_lower = Vec3(-margin, -margin, -margin);
  m.domain_upper = Vec3(sections(s).flume.length + margin, sections(s).flume.width + margin, 10.0);
  return m;
}

}  // namespace talus::flume
