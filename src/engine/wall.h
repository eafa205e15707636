#pragma once
// a fixed wall: one plane bounded to a rectangle (face, edge and corner contact), with its own
// material and, optionally, force-sensor bins along one of its edges.
#include <algorithm>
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
  int sensor_bins = 0;  // 0: no sensor; else bins of sensor_bin_size along edge_v from origin
  double sensor_bin_size = 0;  // unit: m

  // unit normal u x v (the sensor reads the load along minus this normal).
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

// the sensor bin that a contact point falls in, or -1 when outside every bin.
inline int sensor_bin(const Wall& wall, const Vec3& contact_point) {
  if (wall.sensor_bins == 0) return -1;
  const double along = (contact_point - wall.origin).dot(wall.edge_v.normalized());
  if (along < 0) return -1;
  const int bin = static_cast<int>(along / wall.sensor_bin_size);
  return bin < wall.sensor_bins ? bin : -1;
}

}  // namespace talus
