#pragma once
// what the contact kernel needs of a solid box wall, set once per neighbour build.
// closest point on the solid: x clamped in the box's frame. a centre INSIDE the box (an overlap
// deeper than the radius: a grain shot through a face, a step too large, a box set over grains)
// is pushed out through the nearest face: its point is the centre's projection on that face, the
// normal that face's outward one, and the overlap r + depth, so the force grows with depth
// rather than flipping sign at the centre.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/wall.h"

namespace talus {

struct BoxFrame {
  double centre[3];   // unit: m
  double axes[3][3];  // axes[i]: unit vector of the box's i-th axis
  double half[3];     // unit: m, half extents along the axes
  double friction;    // tan(phi_wall)
};

inline BoxFrame box_frame(const Wall& w) {
  BoxFrame f;
  for (int c = 0; c < 3; ++c) {
    f.centre[c] = w.centre[c];
    f.half[c] = w.half_extent[c];
    for (int i = 0; i < 3; ++i) f.axes[i][c] = w.axes[i][c];
  }
  f.friction = std::tan(w.material.friction_deg * std::numbers::pi / 180);
  return f;
}

namespace box_detail {
inline void local(const BoxFrame& w, const double x[3], double out[3]) {
  const double d[3] = {x[0] - w.centre[0], x[1] - w.centre[1], x[2] - w.centre[2]};
  for (int i = 0; i < 3; ++i)
    out[i] = d[0] * w.axes[i][0] + d[1] * w.axes[i][1] + d[2] * w.axes[i][2];
}
// the axis whose face is nearest to a point inside (or on) the box.
inline int nearest_face_axis(const BoxFrame& w, const double local[3]) {
  int axis = 0;
  double least = w.half[0] - std::abs(local[0]);
  for (int i = 1; i < 3; ++i) {
    const double depth = w.half[i] - std::abs(local[i]);
    if (depth < least) least = depth, axis = i;
  }
  return axis;
}
}  // namespace box_detail

// the point of the solid box closest to x, or of its surface for x inside; returns whether x
// lies strictly inside.
inline bool closest_point(const BoxFrame& w, const double x[3], double out[3]) {
  double local[3], q[3];
  bool inside = true;
  box_detail::local(w, x, local);
  for (int i = 0; i < 3; ++i) {
    q[i] = std::clamp(local[i], -w.half[i], w.half[i]);
    inside &= std::abs(local[i]) < w.half[i];
  }
  if (inside) {
    const int axis = box_detail::nearest_face_axis(w, local);
    q[axis] = local[axis] < 0 ? -w.half[axis] : w.half[axis];
  }
  for (int c = 0; c < 3; ++c)
    out[c] = w.centre[c] + q[0] * w.axes[0][c] + q[1] * w.axes[1][c] + q[2] * w.axes[2][c];
  return inside;
}

// the contact normal for a centre on the surface: the outward normal of its nearest face.
inline void fallback_normal(const BoxFrame& w, const double x[3], double n[3]) {
  double local[3];
  box_detail::local(w, x, local);
  const int axis = box_detail::nearest_face_axis(w, local);
  const double sign = local[axis] < 0 ? -1.0 : 1.0;
  for (int c = 0; c < 3; ++c) n[c] = sign * w.axes[axis][c];
}

}  // namespace talus
