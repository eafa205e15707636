#pragma once
// a rigid body's shape: member spheres in its principal frame, with the mass properties of
// their UNION (overlaps counted once). templates are made for a unit grain diameter and scaled
// per body: lengths by D, volume by D^3, inertia by D^5.
#include <string>
#include <vector>

#include "engine/vec.h"

namespace talus {

struct ClumpTemplate {
  std::string name;
  std::vector<double> member_radius;  // per unit grain diameter
  std::vector<Vec3> member_offset;    // from the centre of mass, principal frame, per unit D
  double volume = 0;                  // of the union, per unit D^3
  Vec3 inertia_per_density{0, 0, 0};  // principal moments / density, per unit D^5
  double bounding_radius = 0;         // farthest member surface from the centre, per unit D
  // false: two bodies of this shape never touch (a net's nodes: their wires hold them apart).
  // a flag of the shape, so that a sphere carries nothing more.
  bool touches_own_shape = true;
};

// a sphere of diameter 1.
ClumpTemplate sphere_template();

// a net's node: a sphere of diameter 1 that touches no other node.
ClumpTemplate node_template();

// the paper's dyad: two equal spheres of radius R, centres R apart (aspect ratio 3/2), with the
// union's volume 9 pi R^3 / 4 equal to that of the grain of diameter 1 it replaces:
// R = (2/27)^(1/3). symmetry axis = body z.
ClumpTemplate dyad_template();

// member spheres on one axis (body z) given by radius and centre coordinate (any units); the
// union's mass properties come from integrating the solid of revolution piecewise with
// gauss-legendre (relative error < 1e-12 for the dyad, tested), and the result is rescaled so
// that the union has the volume of a sphere of diameter 1. throws if members do not overlap.
ClumpTemplate collinear_template(std::string name, const std::vector<double>& radius,
                                 const std::vector<double>& axis_position);

}  // namespace talus
