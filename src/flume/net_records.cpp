#include "flume/net_records.h"

#include <fmt/format.h>

#include <algorithm>

#include "engine/spatial_sort.h"
#include "flume/geometry.h"

namespace talus::flume {
namespace {

constexpr const char* edges[] = {"bottom", "left", "right", "top"};

}  // namespace

std::string anchors_header(const PlacedNet& net) {
  std::string header = "t";
  for (size_t k = 0; k < net.anchor.size(); ++k)
    for (const char* c : {"Fx", "Fy", "Fz"}) header += fmt::format(",{}_a{}_{}", net.name, k, c);
  return header;
}

std::vector<double> anchors_row(const State& s, const PlacedNet& net, Index first_anchor) {
  std::vector<double> values;
  for (size_t k = 0; k < net.anchor.size(); ++k) {
    const Vec3& f = s.links.anchor_force[first_anchor + k];
    values.insert(values.end(), {f.x(), f.y(), f.z()});
  }
  return values;
}

std::string net_header(const PlacedNet& net) {
  std::string header = "t";
  const std::string& n = net.name;
  for (const char* c : {"deflection_m", "Fx", "Fy", "Fz"}) header += fmt::format(",{}_{}", n, c);
  for (const char* e : edges) header += fmt::format(",{}_F_{}", n, e);
  for (const char* c : {"E_elastic", "E_plastic", "E_broken"})
    header += fmt::format(",{}_{}", n, c);
  return header + fmt::format(",{}_broken_wires,{}_mass_past_kg", n, n);
}

std::vector<Vec3> node_positions(const State& s) {
  std::vector<Vec3> out;
  for (const Index i : index_by_id(s.bodies.id))
    if (s.bodies.shape[i] == node_shape) out.push_back(s.bodies.position[i]);
  return out;
}

std::vector<double> net_row(const State& s, const PlacedNet& net, Index first_anchor,
                            const std::vector<Vec3>& start, const LinkEnergies& energies) {
  double deflection = 0, reach = 0;  // unit: m, from the start; of the farthest node's plane
  size_t k = 0;
  for (const Index i : index_by_id(s.bodies.id)) {
    if (s.bodies.shape[i] != node_shape) continue;
    const Vec3& x = s.bodies.position[i];
    if (k < start.size()) deflection = std::max(deflection, (x - start[k]).dot(net.normal));
    reach = std::max(reach, (x - net.foot).dot(net.normal));
    ++k;
  }
  Vec3 total = Vec3::Zero();
  Vec3 by_edge[4] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (size_t a = 0; a < net.anchor.size(); ++a) {
    const Vec3& f = s.links.anchor_force[first_anchor + a];
    total += f;
    for (int e = 0; e < 4; ++e)
      if (net.anchor_edge[a] == edges[e]) by_edge[e] += f;
  }
  double past = 0;  // unit: kg, in id order
  for (const Index i : index_by_id(s.bodies.id))
    if (s.bodies.shape[i] == grain_shape &&
        (s.bodies.position[i] - net.foot).dot(net.normal) > reach)
      past += s.bodies.mass[i];
  const long broken = std::count(s.links.broken.begin(), s.links.broken.end(), std::uint8_t{1});
  std::vector<double> values = {deflection, total.x(), total.y(), total.z()};
  for (const Vec3& f : by_edge) values.push_back(f.norm());
  values.insert(values.end(), {energies.elastic, energies.plastic, energies.broken,
                               static_cast<double>(broken), past});
  return values;
}

nlohmann::json net_json(const PlacedNet& net, double time_scale_s) {
  const HexagonalNetSpec& m = net.mesh;
  double mass = 0;
  for (double x : net.mass) mass += x;
  return {{"name", net.name},
          {"mesh", net.kind},
          {"foot_x_m", net.foot.x()},
          {"face_length_m", net.face_length},
          {"normal", {net.normal.x(), net.normal.y(), net.normal.z()}},
          {"mesh_opening_m", m.mesh_opening},
          {"twist_length_m", m.twist_length},
          {"rise_m", m.rise},
          {"columns", m.columns},
          {"rows", m.rows},
          {"nodes", net.position.size()},
          {"anchors", net.anchor.size()},
          {"wires", net.links.size()},
          {"wires_between_anchors_left_out", net.left_out},
          {"node_diameter_m", net.node_diameter},
          {"node_young_modulus_pa", net.young_modulus},
          {"wire_mass_kg", net.wire_mass},
          {"node_mass_kg", mass},
          {"time_scale_s", time_scale_s},
          {"anchor_edges", net.anchor_edge},
          {"files", {"anchors.csv", "net.csv"}}};
}

}  // namespace talus::flume
