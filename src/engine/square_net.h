#pragma once
// the geometry of a square wire mesh (a chain-link or welded mesh), flat in the x-y plane from
// the origin: columns x rows nodes a grid apart, each joined to its right and upper neighbour
// by the mesh wire, the four edges' links of the border wire. pure, as hexagonal_net.h.
#include <string>

#include "engine/net_mesh.h"

namespace talus {

struct SquareNetSpec {
  double opening_x = 0.05;          // unit: m, between two nodes of a row
  double opening_y = 0.05;          // unit: m, between two rows
  double wire_diameter = 0.0027;    // unit: m, of the mesh's wires
  double border_diameter = 0.0034;  // unit: m, of the border wire
  double wire_density = 7850;       // unit: kg/m^3, steel
  int columns = 2;                  // nodes in a row (>= 2)
  int rows = 2;                     // rows (>= 2)
};

// "" when the net can be built, else a message naming the field (after `name`) and its value.
std::string square_net_error(const SquareNetSpec& spec, const std::string& name);

// throws std::invalid_argument for a spec square_net_error refuses. nodes row by row from the
// bottom; links: each row's (by row, then x), each column's (by column, then y); the edges'
// links are border wire, the others mesh wire (NetWire::single).
NetMesh square_net(const SquareNetSpec& spec);

}  // namespace talus
