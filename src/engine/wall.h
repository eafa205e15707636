#pragma once
// a fixed wall, of one of three types, each with its own closest point (wall_frames.h):
// - rectangle: one plane bounded to a rectangle (face, edge and corner contact), the flume's
//   walls.
// - box: a finite solid oriented box (an obstacle, a plate with a thickness).
// - triangle: one triangle of a mesh (an stl file); the mesh id tells one mesh's triangles from
//   another's, so that a sphere on a seam between two of them is loaded once (contacts.cpp).
// each wall has its own material. force sensors are objects of their own (sensors.h), attached
// to walls by index.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>

#include "engine/vec.h"

namespace talus {

struct WallMaterial {
  double young_modulus = 1e9;  // unit: Pa; contact stiffness E_wall * d of the touching sphere
  double friction_deg = 21;    // unit: degree; grain-wall coulomb angle
};

// how a grain-wall contact's coulomb angle follows from the two materials' angles.
enum class FrictionRule {
  own,  // the wall's own angle, whatever the grain's
  min,  // the smaller of the two, as yade combines two materials (its Ip2 functors)
};

// unit: degree. a pure function of the two angles: the scenario applies it to each wall.
inline double contact_friction_deg(FrictionRule rule, double grain_deg, double wall_deg) {
  return rule == FrictionRule::min ? std::min(grain_deg, wall_deg) : wall_deg;
}

enum class WallType : std::uint8_t { rectangle, box, triangle };
constexpr int wall_type_count = 3;

struct Wall {
  std::string name;
  WallType type = WallType::rectangle;
  // rectangle only.
  Vec3 origin{0, 0, 0};  // unit: m; a corner of the rectangle
  Vec3 edge_u{1, 0, 0};  // unit: m; first edge from the corner
  Vec3 edge_v{0, 1, 0};  // unit: m; second edge, orthogonal to the first; sensor bins run along it
  // box only: the solid {centre + sum_i s_i axes[i], |s_i| <= half_extent[i]}.
  Vec3 centre{0, 0, 0};                                                   // unit: m
  std::array<Vec3, 3> axes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  // orthonormal
  Vec3 half_extent{0, 0, 0};  // unit: m, along each axis
  // triangle only: its corners and the mesh it belongs to. two-sided: a sphere may touch either
  // face.
  std::array<Vec3, 3> vertex{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY()};  // unit: m
  std::uint32_t mesh = 0;
  WallMaterial material;

  // a rectangle's unit normal u x v.
  Vec3 normal() const { return edge_u.cross(edge_v).normalized(); }
};

// a solid box; `axes` are orthonormalised here (gram-schmidt, the first kept as given).
inline Wall box_wall(std::string name, const Vec3& centre, const std::array<Vec3, 3>& axes,
                     const Vec3& half_extent, const WallMaterial& material) {
  Wall w;
  w.name = std::move(name);
  w.type = WallType::box;
  w.centre = centre;
  const Vec3 a = axes[0].normalized();
  const Vec3 b = (axes[1] - axes[1].dot(a) * a).normalized();
  w.axes = {a, b, a.cross(b)};
  w.half_extent = half_extent;
  w.material = material;
  return w;
}

// an axis-aligned solid box from its lower and upper corners.
inline Wall box_wall(std::string name, const Vec3& lower, const Vec3& upper,
                     const WallMaterial& material) {
  return box_wall(std::move(name), 0.5 * (lower + upper),
                  {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}, 0.5 * (upper - lower), material);
}

inline Wall triangle_wall(std::string name, const Vec3& a, const Vec3& b, const Vec3& c,
                          std::uint32_t mesh, const WallMaterial& material) {
  Wall w;
  w.name = std::move(name);
  w.type = WallType::triangle;
  w.vertex = {a, b, c};
  w.mesh = mesh;
  w.material = material;
  return w;
}

// the point of the wall rectangle closest to x (the rectangle type only; wall_frames.h has
// every type's).
inline Vec3 closest_point(const Wall& wall, const Vec3& x) {
  const Vec3 d = x - wall.origin;
  const double lu = wall.edge_u.squaredNorm(), lv = wall.edge_v.squaredNorm();
  const double s = std::clamp(d.dot(wall.edge_u) / lu, 0.0, 1.0);
  const double t = std::clamp(d.dot(wall.edge_v) / lv, 0.0, 1.0);
  return wall.origin + s * wall.edge_u + t * wall.edge_v;
}

}  // namespace talus
