#pragma once
// the geometry of a hexagonal double-twist wire net (a rockfall or debris-flow mesh), flat in
// the x-y plane from the origin: rows of twists along y, each twist two nodes one twist length
// apart joined by a double-twist link; in a row the twists stand one mesh opening apart, every
// other row shifted by half an opening; single wires climb from each twist's top to the
// bottoms of the two nearest twists of the row above (the hexagons' four slanted sides). a
// border wire runs along the four edges, node to node. the wire's mass is lumped at the nodes,
// half of each link's at either end. pure: a World takes the nodes and links (add_node,
// add_link) in the order given.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/net_mesh.h"

namespace talus {

struct HexagonalNetSpec {
  double mesh_opening = 0.08;       // unit: m, between two twists of a row (the hexagon's width)
  double twist_length = 0.04;       // unit: m, of a double twist (the hexagon's vertical sides)
  double rise = 0.04;               // unit: m, the height a single wire climbs between two rows
  double wire_diameter = 0.0027;    // unit: m, of the mesh's wires
  double border_diameter = 0.0034;  // unit: m, of the border wire
  double wire_density = 7850;       // unit: kg/m^3, steel
  int columns = 2;  // twists in the first row (>= 2); the shifted rows have one less
  int rows = 3;     // rows of twists, odd (>= 3): the first and the last are full
};

// "" when the net can be built, else a message naming the field (after `name`) and its value.
std::string hexagonal_net_error(const HexagonalNetSpec& spec, const std::string& name);

// throws std::invalid_argument for a spec hexagonal_net_error refuses.
NetMesh hexagonal_net(const HexagonalNetSpec& spec);

}  // namespace talus
