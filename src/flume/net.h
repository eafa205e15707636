#pragma once
// a wire net of [[flume.nets]] placed in the flume: the hexagonal mesh (engine/hexagonal_net.h)
// fitted to the flume's width and the net's height, laid on its face (the plane through its
// foot line at its inclination, as a barrier's), its edge nodes made anchors (the clamp) and
// the rest node spheres; the wires in three kinds, mesh, twist (the mesh wire's double twist)
// and border. its top edge is clamped too, or left free on its border wire (a support cable
// between the side walls' anchors). pure: add_net hands the pieces to a World.
#include <string>
#include <vector>

#include "engine/hexagonal_net.h"
#include "engine/model.h"
#include "engine/state.h"
#include "flume/spec.h"

namespace talus {
class World;
}

namespace talus::flume {

// the wires of a net, in Model::wires from first_net_wire on: mesh, twist, border.
enum NetWireKind { mesh_wire, twist_wire, border_wire, net_wire_kinds };

// the steel of yade's checkWirePM (Thoeni 2011): the strain-stress points after (0, 0), the
// defaults of a net's strain and stress.
std::vector<StrainStress> steel_wire_curve();

// the net's three wires from its keys.
std::vector<WireSpec> net_wires(const NetSpec& net);

struct NetAnchorLink {
  Index node;   // the free node (an index into PlacedNet::position)
  Index other;  // a free node, or an anchor when to_anchor
  bool to_anchor = false;
  Index wire = 0;          // NetWireKind
  double rest_length = 0;  // unit: m
};

struct PlacedNet {
  std::string name;
  std::string kind = "hexagonal";  // its mesh: "hexagonal" or "square"
  HexagonalNetSpec mesh;           // as fitted: opening, rise, columns, rows (square: the spacings
                                   // across and up, no twist)
  Vec3 foot{0, 0, 0};              // unit: m, a point of the foot line (y = 0)
  Vec3 up{0, 0, 1};                // unit vector up the face
  Vec3 normal{1, 0, 0};            // unit vector of the face's normal, downslope
  double face_length = 0;          // unit: m, foot to top edge along the face
  double node_diameter = 0;        // unit: m
  double young_modulus = 0;        // unit: Pa, of the nodes' contacts
  std::vector<Vec3> position;      // unit: m, the free nodes, in the flume's frame
  std::vector<double> mass;        // unit: kg, per free node, scaled
  double wire_mass = 0;            // unit: kg, the whole net's before scaling
  std::vector<Vec3> anchor;        // unit: m, the clamped edge nodes
  std::vector<std::string> anchor_edge;  // per anchor: "bottom", "left", "right" or "top"
  std::vector<NetAnchorLink> links;      // the mesh's links, those between two anchors left out
  int left_out = 0;                      // links between two anchors
};

// the net fitted and placed; std::invalid_argument naming the field (after "flume.nets[i].")
// when it cannot be made: fewer than 3 rows on its face, a node wider than the mesh.
PlacedNet place_net(const NetSpec& net, const FlumeSpec& flume, size_t i);

// every net of the spec, in order.
std::vector<PlacedNet> place_nets(const scenario::ScenarioSpec& spec);

// unit: s; the net's time scale for the step: min over free nodes of sqrt(m / (2 K + k_c)),
// K the sum of its links' initial stiffness (2 K / m bounds the net's highest frequency
// squared, by gershgorin) and k_c a grain's contact on it: the node's E d in series with
// grain_stiffness (N/m, the stiffest grain sphere's E d). `wires` as net_wires; the step is
// dt_factor times it, as for the grains' contacts.
double net_time_scale(const PlacedNet& net, const std::vector<WireSpec>& wires,
                      double grain_stiffness);

// the net's nodes (bodies of shape node_shape, at rest), anchors and links in `world`, whose
// model holds the net's wires from first_wire on. returns the first node's body id (the
// others follow); anchors are numbered from the world's anchor count before. (net_world.cpp)
Index add_net(World& world, const PlacedNet& net, Index node_shape, Index first_wire);

}  // namespace talus::flume
