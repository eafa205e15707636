#include "flume/net.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "engine/square_net.h"
#include "engine/wire_law.h"

namespace talus::flume {

std::vector<StrainStress> steel_wire_curve() {
  return {{0.0019230769, 250e6}, {0.0192, 321.95e6}, {0.05, 382.92e6}, {0.15, 512.19e6},
          {0.25, 558.54e6},      {0.3, 565.85e6},    {0.35, 565.85e6}};
}

std::vector<WireSpec> net_wires(const NetSpec& net) {
  WireSpec mesh;
  if (net.strain.empty() && net.stress.empty()) {
    mesh.curve = steel_wire_curve();
  } else {
    for (size_t j = 0; j < std::min(net.strain.size(), net.stress.size()); ++j)
      mesh.curve.push_back({net.strain[j], net.stress[j]});
  }
  mesh.diameter = net.wire_diameter;
  mesh.twist = {net.lambda_eps, net.lambda_k, net.poisson};
  WireSpec twist = mesh;
  twist.double_twist = true;
  WireSpec border = mesh;
  border.diameter = net.border_diameter;
  return {mesh, twist, border};
}

namespace {

std::string field(size_t i, const char* leaf) {
  return fmt::format("flume.nets[{}].{}", i, leaf);
}

// the hexagonal mesh fitted to the flume's width and the net's face (p.mesh), checked.
NetMesh fitted_hexagonal(const NetSpec& n, const FlumeSpec& flume, PlacedNet& p, double a,
                         size_t i) {
  // across: the twists the width holds at the nominal opening, the opening fitted to the sides.
  HexagonalNetSpec& m = p.mesh;
  m.columns = std::max(2, static_cast<int>(std::lround(flume.width / n.mesh_opening)) + 1);
  m.mesh_opening = flume.width / (m.columns - 1);
  // up: the rows the face holds (odd: a full row at either edge), the rise fitted to the top.
  m.twist_length = n.twist_length;
  const double pitch = n.twist_length + n.rise;
  int rows = static_cast<int>(std::floor((p.face_length - n.twist_length) / pitch + 1e-9)) + 1;
  if (rows % 2 == 0) --rows;
  if (rows < 3)
    throw std::invalid_argument(fmt::format(
        "{} = {:g} m: its face ({:.4g} m) holds fewer than 3 rows of twists at twist_length {:g} "
        "m and rise {:g} m",
        field(i, "height"), n.height, p.face_length, n.twist_length, n.rise));
  m.rows = rows;
  m.rise = (p.face_length - n.twist_length) / (rows - 1) - n.twist_length;
  m.wire_diameter = n.wire_diameter;
  m.border_diameter = n.border_diameter;
  m.wire_density = n.wire_density;
  // a node must clear its neighbours' and the walls' planes: the base under the first twists'
  // tops, the sides beside the shifted rows' ends.
  const double clear = std::min({m.mesh_opening, n.twist_length * std::sin(a)});
  if (!(n.node_diameter < clear))
    throw std::invalid_argument(fmt::format(
        "{} = {:g} m: the node spheres must be smaller than the mesh (its fitted opening {:.4g} m "
        "and its twist length x sin(inclination) {:.4g} m)",
        field(i, "node_diameter"), n.node_diameter, m.mesh_opening, n.twist_length * std::sin(a)));
  return hexagonal_net(m);
}

// the square mesh: as many nodes across and up as the width and the face hold at the nominal
// opening, the spacings fitted to both; p.mesh holds them (mesh_opening across, rise up).
NetMesh fitted_square(const NetSpec& n, const FlumeSpec& flume, PlacedNet& p, double a, size_t i) {
  SquareNetSpec q;
  q.columns = std::max(2, static_cast<int>(std::lround(flume.width / n.mesh_opening)) + 1);
  q.rows = std::max(2, static_cast<int>(std::lround(p.face_length / n.mesh_opening)) + 1);
  q.opening_x = flume.width / (q.columns - 1);
  q.opening_y = p.face_length / (q.rows - 1);
  q.wire_diameter = n.wire_diameter;
  q.border_diameter = n.border_diameter;
  q.wire_density = n.wire_density;
  const double clear = std::min(q.opening_x, q.opening_y * std::sin(a));
  if (!(n.node_diameter < clear))
    throw std::invalid_argument(fmt::format(
        "{} = {:g} m: the node spheres must be smaller than the mesh (its fitted openings {:.4g} "
        "m across and {:.4g} m up its face x sin(inclination))",
        field(i, "node_diameter"), n.node_diameter, q.opening_x, q.opening_y * std::sin(a)));
  p.mesh.columns = q.columns;
  p.mesh.rows = q.rows;
  p.mesh.mesh_opening = q.opening_x;
  p.mesh.rise = q.opening_y;
  p.mesh.twist_length = 0;
  return square_net(q);
}

}  // namespace

PlacedNet place_net(const NetSpec& n, const FlumeSpec& flume, size_t i) {
  PlacedNet p;
  p.name = n.name;
  p.kind = n.mesh;
  const double a = n.inclination_deg * std::numbers::pi / 180;
  p.up = Vec3(std::cos(a), 0, std::sin(a));
  p.normal = Vec3(std::sin(a), 0, -std::cos(a));
  p.foot = Vec3(n.x.value_or(0), 0, 0);
  p.face_length = n.height / std::sin(a);
  const NetMesh net =
      n.mesh == "square" ? fitted_square(n, flume, p, a, i) : fitted_hexagonal(n, flume, p, a, i);
  p.node_diameter = n.node_diameter;
  const std::vector<WireSpec> wires = net_wires(n);
  p.young_modulus =
      n.young_modulus.value_or(wires[0].curve.front().stress / wires[0].curve.front().strain);
  // the edge nodes become anchors, in the order bottom, left, right, top (a corner once); a
  // cable top leaves its nodes free but for the corners, which the sides hold.
  std::vector<long> anchor_of(net.node.size(), -1);
  auto to_flume = [&](const Vec3& q) {
    return Vec3(p.foot + q.x() * Vec3::UnitY() + q.y() * p.up);
  };
  for (auto [edge, name] : {std::pair{&net.bottom, "bottom"},
                            {&net.left, "left"},
                            {&net.right, "right"},
                            {&net.top, "top"}}) {
    if (edge == &net.top && n.top == "cable") continue;
    for (const std::uint32_t k : *edge) {
      if (anchor_of[k] >= 0) continue;
      anchor_of[k] = static_cast<long>(p.anchor.size());
      p.anchor.push_back(to_flume(net.node[k]));
      p.anchor_edge.emplace_back(name);
    }
  }
  std::vector<long> free_of(net.node.size(), -1);
  for (size_t k = 0; k < net.node.size(); ++k) {
    p.wire_mass += net.mass[k];
    if (anchor_of[k] >= 0) continue;
    free_of[k] = static_cast<long>(p.position.size());
    p.position.push_back(to_flume(net.node[k]));
    p.mass.push_back(net.mass[k] * n.node_mass_scale);
  }
  for (const NetLink& l : net.link) {
    const Index wire = l.wire == NetWire::twist    ? twist_wire
                       : l.wire == NetWire::single ? mesh_wire
                                                   : border_wire;
    const long fa = free_of[l.a], fb = free_of[l.b];
    if (fa < 0 && fb < 0) {
      ++p.left_out;
      continue;
    }
    NetAnchorLink out;
    out.node = static_cast<Index>(fa >= 0 ? fa : fb);
    const std::uint32_t other = fa >= 0 ? l.b : l.a;
    out.to_anchor = free_of[other] < 0;
    out.other = static_cast<Index>(out.to_anchor ? anchor_of[other] : free_of[other]);
    out.wire = wire;
    out.rest_length = l.rest_length;
    p.links.push_back(out);
  }
  return p;
}

std::vector<PlacedNet> place_nets(const scenario::ScenarioSpec& spec) {
  std::vector<PlacedNet> out;
  const FlumeSpec& flume = sections(spec).flume;
  for (size_t i = 0; i < flume.nets.size(); ++i) out.push_back(place_net(flume.nets[i], flume, i));
  return out;
}

double net_time_scale(const PlacedNet& net, const std::vector<WireSpec>& wires,
                      double grain_stiffness) {
  std::vector<double> stiffness(net.position.size(), 0.0);  // unit: N/m, K per free node
  for (const NetAnchorLink& l : net.links) {
    const WireSpec& w = wires.at(l.wire);
    const double modulus = w.curve.front().stress / w.curve.front().strain;  // unit: Pa
    const double k = wire_force_area(w, l.rest_length) * modulus / l.rest_length;
    stiffness[l.node] += k;
    if (!l.to_anchor) stiffness[l.other] += k;
  }
  const double node = net.young_modulus * net.node_diameter;                 // unit: N/m
  const double contact = node * grain_stiffness / (node + grain_stiffness);  // in series
  double scale = 1e300;
  for (size_t k = 0; k < net.position.size(); ++k)
    scale = std::min(scale, std::sqrt(net.mass[k] / (2 * stiffness[k] + contact)));
  return scale;
}

}  // namespace talus::flume
