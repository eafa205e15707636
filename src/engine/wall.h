#pragma once
// a fixed wall: one plane bounded to a rectangle (face, edge and corner contact), with its own
// material. force sensors are objects of their own (sensors.h), attached to walls by index.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "engine/vec.h"

namespace talus {

struct WallMaterial {
  double young_modulus = 1e9;  // unit: Pa; contact stiffness E_wall * d of the touching sphere
  double friction_deg = 21;    // unit: degree; grain-wall coulomb angle
};

struct Wall {
  std::string name;
  Vec3 origin{0, 0, 0};  // unit: m; a corner of the rectangle
  Vec3 edge_u{1, 0, 0};  // unit: m; first edge from the corner
  Vec3 edge_v{0, 1, 0};  // unit: m; second edge, orthogonal to the first; sensor bins run along it
  WallMaterial material;

  // unit normal u x v.
  Vec3 normal() const { return edge_u.cross(edge_v).normalized(); }
};

// the point of the wall rectangle closest to x.
inline Vec3 closest_point(const Wall& wall, const Vec3& x) {
  const Vec3 d = x - wall.origin;
  const double lu = wall.edge_u.squaredNorm(), lv = wall.edge_v.squaredNorm();
  const double s = std::clamp(d.dot(wall.edge_u) / lu, 0.0, 1.0);
  const double t = std::clamp(d.dot(wall.edge_v) / lv, 0.0, 1.0);
  return wall.origin + s * wall.edge_u + t * wall.edge_v;
}

// what the contact kernel needs of a wall, set once per neighbour build (walls change only
// then): no normalise, division or tan per wall pair and step.
struct WallFrame {
  Vec3 origin, u, v, normal;
  double inverse_u2, inverse_v2;  // unit: 1/m^2
  double friction;                // tan(phi_wall)
};

inline WallFrame wall_frame(const Wall& w) {
  return {w.origin,
          w.edge_u,
          w.edge_v,
          w.normal(),
          1 / w.edge_u.squaredNorm(),
          1 / w.edge_v.squaredNorm(),
          std::tan(w.material.friction_deg * std::numbers::pi / 180)};
}

// closest_point() over components with the frame's reciprocals, for the kernel.
inline void closest_point(const WallFrame& w, const double x[3], double out[3]) {
  const double d[3] = {x[0] - w.origin[0], x[1] - w.origin[1], x[2] - w.origin[2]};
  const double s =
      std::clamp((d[0] * w.u[0] + d[1] * w.u[1] + d[2] * w.u[2]) * w.inverse_u2, 0.0, 1.0);
  const double t =
      std::clamp((d[0] * w.v[0] + d[1] * w.v[1] + d[2] * w.v[2]) * w.inverse_v2, 0.0, 1.0);
  for (int c = 0; c < 3; ++c) out[c] = w.origin[c] + s * w.u[c] + t * w.v[c];
}

}  // namespace talus
