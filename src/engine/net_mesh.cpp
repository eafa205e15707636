#include "engine/net_mesh.h"

namespace talus {

void lump_wire_mass(NetMesh& net, double mesh_area, double border_area, double density) {
  net.mass.assign(net.node.size(), 0);
  for (const NetLink& l : net.link) {
    const double area = l.wire == NetWire::twist    ? 2 * mesh_area
                        : l.wire == NetWire::single ? mesh_area
                                                    : border_area;  // unit: m^2
    const double half = 0.5 * density * area * l.rest_length;       // unit: kg
    net.mass[l.a] += half;
    net.mass[l.b] += half;
  }
}

}  // namespace talus
