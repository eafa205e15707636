#pragma once
// what the contact kernel needs of a triangle wall (one facet of a mesh), set once per
// neighbour build. closest point: the projection on the plane when it falls inside the
// triangle, else the nearest point of its three edges (a vertex where an edge's clamp ends).
// two-sided and without a solid: a mesh of a closed body pushes a sphere out only while its
// centre is outside.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/wall.h"

namespace talus {

// how near (unit: m) a point must be to count as lying on a triangle, or as on its boundary:
// the seam rule (contacts.cpp) compares closest points of neighbouring facets with it.
constexpr double seam_tolerance = 1e-9;

enum class TriangleRegion : std::uint8_t {
  face,      // the closest point lies inside, farther than seam_tolerance from every edge
  boundary,  // on (or within seam_tolerance of) an edge or a vertex
};

struct TriangleFrame {
  double a[3], ab[3], ac[3], bc[3];  // unit: m; corner a and the edges a->b, a->c, b->c
  double normal[3];                  // unit normal ab x ac (0 for a degenerate triangle)
  double ab2, ab_ac, ac2;            // unit: m^2, the dot products of the plane's 2x2 system
  double inverse_det;                // unit: 1/m^4; 0 for a degenerate triangle
  double inverse_ab2, inverse_ac2, inverse_bc2;  // unit: 1/m^2, for the edge clamps
  // distance of each corner (a, b, c) to its opposite edge: barycentric coordinate times it is
  // the distance of a point from that edge. unit: m
  double height[3];
  std::uint32_t mesh;
  double friction;  // tan(phi_wall)
};

inline TriangleFrame triangle_frame(const Wall& w) {
  TriangleFrame f;
  const Vec3 ab = w.vertex[1] - w.vertex[0], ac = w.vertex[2] - w.vertex[0], bc = ac - ab;
  const Vec3 cross = ab.cross(ac);
  const double twice_area = cross.norm();
  const Vec3 normal = twice_area > 0 ? Vec3(cross / twice_area) : Vec3::Zero();
  for (int c = 0; c < 3; ++c) {
    f.a[c] = w.vertex[0][c];
    f.ab[c] = ab[c];
    f.ac[c] = ac[c];
    f.bc[c] = bc[c];
    f.normal[c] = normal[c];
  }
  f.ab2 = ab.squaredNorm();
  f.ab_ac = ab.dot(ac);
  f.ac2 = ac.squaredNorm();
  const double det = f.ab2 * f.ac2 - f.ab_ac * f.ab_ac;
  f.inverse_det = twice_area > 0 && det > 0 ? 1 / det : 0;
  f.inverse_ab2 = f.ab2 > 0 ? 1 / f.ab2 : 0;
  f.inverse_ac2 = f.ac2 > 0 ? 1 / f.ac2 : 0;
  f.inverse_bc2 = bc.squaredNorm() > 0 ? 1 / bc.squaredNorm() : 0;
  const double lengths[3] = {bc.norm(), ac.norm(), ab.norm()};  // opposite a, b, c
  for (int i = 0; i < 3; ++i) f.height[i] = lengths[i] > 0 ? twice_area / lengths[i] : 0;
  f.mesh = w.mesh;
  f.friction = std::tan(w.material.friction_deg * std::numbers::pi / 180);
  return f;
}

namespace triangle_detail {
// the point of segment start + s edge, s in [0, 1], closest to x; its squared distance.
inline double segment_point(const double start[3], const double edge[3], double inverse_edge2,
                            const double x[3], double out[3]) {
  const double d[3] = {x[0] - start[0], x[1] - start[1], x[2] - start[2]};
  const double s =
      std::clamp((d[0] * edge[0] + d[1] * edge[1] + d[2] * edge[2]) * inverse_edge2, 0.0, 1.0);
  double dist2 = 0;
  for (int c = 0; c < 3; ++c) {
    out[c] = start[c] + s * edge[c];
    dist2 += (x[c] - out[c]) * (x[c] - out[c]);
  }
  return dist2;
}
}  // namespace triangle_detail

// the point of the triangle closest to x, and which region of it that point lies in.
inline TriangleRegion triangle_closest_point(const TriangleFrame& w, const double x[3],
                                             double out[3]) {
  const double d[3] = {x[0] - w.a[0], x[1] - w.a[1], x[2] - w.a[2]};
  const double d_ab = d[0] * w.ab[0] + d[1] * w.ab[1] + d[2] * w.ab[2];
  const double d_ac = d[0] * w.ac[0] + d[1] * w.ac[1] + d[2] * w.ac[2];
  // the projection a + s ab + t ac on the plane, from the 2x2 normal equations.
  const double s = (w.ac2 * d_ab - w.ab_ac * d_ac) * w.inverse_det;
  const double t = (w.ab2 * d_ac - w.ab_ac * d_ab) * w.inverse_det;
  const double r = 1 - s - t;
  if (w.inverse_det > 0 && s >= 0 && t >= 0 && r >= 0) {
    for (int c = 0; c < 3; ++c) out[c] = w.a[c] + s * w.ab[c] + t * w.ac[c];
    const double from_edge =
        std::min({r * w.height[0], s * w.height[1], t * w.height[2]});  // unit: m
    return from_edge > seam_tolerance ? TriangleRegion::face : TriangleRegion::boundary;
  }
  // outside: the closest point of a convex polygon to a point off it lies on its boundary.
  const double b[3] = {w.a[0] + w.ab[0], w.a[1] + w.ab[1], w.a[2] + w.ab[2]};
  double on_ac[3], on_bc[3];
  double best = triangle_detail::segment_point(w.a, w.ab, w.inverse_ab2, x, out);
  const double to_ac = triangle_detail::segment_point(w.a, w.ac, w.inverse_ac2, x, on_ac);
  const double to_bc = triangle_detail::segment_point(b, w.bc, w.inverse_bc2, x, on_bc);
  if (to_ac < best) best = to_ac, std::copy(on_ac, on_ac + 3, out);
  if (to_bc < best) std::copy(on_bc, on_bc + 3, out);
  return TriangleRegion::boundary;
}

// the kernel's form: no solid, so never inside.
inline bool closest_point(const TriangleFrame& w, const double x[3], double out[3]) {
  triangle_closest_point(w, x, out);
  return false;
}

// the contact normal for a centre on the triangle itself: its face normal.
inline void fallback_normal(const TriangleFrame& w, const double[3], double n[3]) {
  for (int c = 0; c < 3; ++c) n[c] = w.normal[c];
}

}  // namespace talus
