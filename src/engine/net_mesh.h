#pragma once
// a flat wire net as its generators make it (hexagonal_net.h, square_net.h): nodes in the x-y
// plane from the origin, the wire's mass lumped at them, links between them by wire kind, and
// each edge's nodes in order along it (where a net is clamped). a World takes the nodes and
// links in the order given.
#include <cstdint>
#include <vector>

#include "engine/vec.h"

namespace talus {

// twist: a double twist of the mesh wire; single: the mesh wire; border: the border wire.
enum class NetWire : std::uint8_t { twist, single, border };

struct NetLink {
  std::uint32_t a, b;  // node indices
  double rest_length;  // unit: m, the nodes' distance in the flat net
  NetWire wire;
};

struct NetMesh {
  std::vector<Vec3> node;     // unit: m
  std::vector<double> mass;   // unit: kg, per node, the wire lumped at it
  std::vector<NetLink> link;  // in the generator's order
  // the nodes on each edge, in order along it: where a net is clamped.
  std::vector<std::uint32_t> left, right, bottom, top;
  double width = 0, height = 0;  // unit: m
};

// the wires' mass lumped at the nodes, half of each link's at either end: per link kind, the
// wire's cross-section (m^2) times its density (kg/m^3).
void lump_wire_mass(NetMesh& net, double mesh_area, double border_area, double density);

}  // namespace talus
