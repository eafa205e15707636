#pragma once
// what the contact kernel needs of a rectangle wall, set once per neighbour build (walls
// change only then): no normalise, division or tan per wall pair and step.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/wall.h"

namespace talus {

struct RectangleFrame {
  double origin[3], u[3], v[3], normal[3];  // unit: m (normal: 1)
  double inverse_u2, inverse_v2;            // unit: 1/m^2
  double friction;                          // tan(phi_wall)
};

inline RectangleFrame rectangle_frame(const Wall& w) {
  RectangleFrame f;
  const Vec3 normal = w.normal();
  for (int c = 0; c < 3; ++c) {
    f.origin[c] = w.origin[c];
    f.u[c] = w.edge_u[c];
    f.v[c] = w.edge_v[c];
    f.normal[c] = normal[c];
  }
  f.inverse_u2 = 1 / w.edge_u.squaredNorm();
  f.inverse_v2 = 1 / w.edge_v.squaredNorm();
  f.friction = std::tan(w.material.friction_deg * std::numbers::pi / 180);
  return f;
}

// the point of the rectangle closest to x: clamped in its own frame. returns whether x lies
// inside the solid: never, a rectangle has none.
inline bool closest_point(const RectangleFrame& w, const double x[3], double out[3]) {
  const double d[3] = {x[0] - w.origin[0], x[1] - w.origin[1], x[2] - w.origin[2]};
  const double s =
      std::clamp((d[0] * w.u[0] + d[1] * w.u[1] + d[2] * w.u[2]) * w.inverse_u2, 0.0, 1.0);
  const double t =
      std::clamp((d[0] * w.v[0] + d[1] * w.v[1] + d[2] * w.v[2]) * w.inverse_v2, 0.0, 1.0);
  for (int c = 0; c < 3; ++c) out[c] = w.origin[c] + s * w.u[c] + t * w.v[c];
  return false;
}

// the contact normal for a centre on the rectangle itself, which has no direction to it.
inline void fallback_normal(const RectangleFrame& w, const double[3], double n[3]) {
  for (int c = 0; c < 3; ++c) n[c] = w.normal[c];
}

}  // namespace talus
