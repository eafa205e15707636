#pragma once
// every wall's kernel frame, grouped by type, so that each type's pairs run through a kernel
// of their own (templated on the frame) with no switch over types inside a loop.
#include <cstdint>
#include <type_traits>
#include <vector>

#include "engine/box_frame.h"
#include "engine/rectangle_frame.h"
#include "engine/triangle_frame.h"
#include "engine/wall.h"

namespace talus {

struct WallFrames {
  std::vector<RectangleFrame> rectangles;
  std::vector<BoxFrame> boxes;
  std::vector<TriangleFrame> triangles;
  std::vector<WallType> type;        // per wall
  std::vector<std::uint32_t> index;  // per wall: its place in its type's list
  // per wall, unit: m: an axis-aligned box around it, for the neighbour build to skip walls
  // out of reach with six compares instead of a closest point (a mesh has many facets).
  std::vector<Vec3> lower, upper;

  // whether x is within `reach` (m) of wall w's bounding box: false only for walls out of reach.
  bool may_reach(std::uint32_t w, const double x[3], double reach) const {
    return (x[0] > lower[w][0] - reach) & (x[0] < upper[w][0] + reach) &
           (x[1] > lower[w][1] - reach) & (x[1] < upper[w][1] + reach) &
           (x[2] > lower[w][2] - reach) & (x[2] < upper[w][2] + reach);
  }

  template <class Frame>
  const std::vector<Frame>& of() const {
    if constexpr (std::is_same_v<Frame, RectangleFrame>) return rectangles;
    if constexpr (std::is_same_v<Frame, BoxFrame>) return boxes;
    if constexpr (std::is_same_v<Frame, TriangleFrame>) return triangles;
  }
  // wall w's closest point (a switch over its type, for code outside the kernels: the
  // neighbour build's candidate test, tests). returns whether x lies inside a solid.
  bool closest_point(std::uint32_t w, const double x[3], double out[3]) const {
    switch (type[w]) {
      case WallType::box:
        return talus::closest_point(boxes[index[w]], x, out);
      case WallType::triangle:
        return talus::closest_point(triangles[index[w]], x, out);
      case WallType::rectangle:
        break;
    }
    return talus::closest_point(rectangles[index[w]], x, out);
  }
};

inline WallFrames wall_frames(const std::vector<Wall>& walls) {
  WallFrames f;
  // sized once: a mesh of many facets would otherwise regrow each list some twenty times.
  size_t of_type[wall_type_count] = {0, 0, 0};
  for (const Wall& w : walls) ++of_type[static_cast<int>(w.type)];
  f.rectangles.reserve(of_type[static_cast<int>(WallType::rectangle)]);
  f.boxes.reserve(of_type[static_cast<int>(WallType::box)]);
  f.triangles.reserve(of_type[static_cast<int>(WallType::triangle)]);
  f.type.reserve(walls.size());
  f.index.reserve(walls.size());
  f.lower.reserve(walls.size());
  f.upper.reserve(walls.size());
  for (const Wall& w : walls) {
    f.type.push_back(w.type);
    Vec3 lower = Vec3::Zero(), upper = Vec3::Zero();  // every type sets both: for gcc
    switch (w.type) {
      case WallType::rectangle:
        f.index.push_back(static_cast<std::uint32_t>(f.rectangles.size()));
        f.rectangles.push_back(rectangle_frame(w));
        lower = w.origin.cwiseMin(w.origin + w.edge_u).cwiseMin(w.origin + w.edge_v);
        lower = lower.cwiseMin(w.origin + w.edge_u + w.edge_v);
        upper = w.origin.cwiseMax(w.origin + w.edge_u).cwiseMax(w.origin + w.edge_v);
        upper = upper.cwiseMax(w.origin + w.edge_u + w.edge_v);
        break;
      case WallType::box: {
        f.index.push_back(static_cast<std::uint32_t>(f.boxes.size()));
        f.boxes.push_back(box_frame(w));
        Vec3 half = Vec3::Zero();  // of the bounding box: sum of |axis| * half extent
        for (int i = 0; i < 3; ++i) half += w.axes[i].cwiseAbs() * w.half_extent[i];
        lower = w.centre - half;
        upper = w.centre + half;
        break;
      }
      case WallType::triangle:
        f.index.push_back(static_cast<std::uint32_t>(f.triangles.size()));
        f.triangles.push_back(triangle_frame(w));
        lower = w.vertex[0].cwiseMin(w.vertex[1]).cwiseMin(w.vertex[2]);
        upper = w.vertex[0].cwiseMax(w.vertex[1]).cwiseMax(w.vertex[2]);
        break;
    }
    // a margin of rounding: the test must never drop a wall the closest point would keep.
    const Vec3 margin = Vec3::Constant(1e-9) + 1e-12 * lower.cwiseAbs().cwiseMax(upper.cwiseAbs());
    f.lower.push_back(lower - margin);
    f.upper.push_back(upper + margin);
  }
  return f;
}

// wall w's closest point to x, for callers with a Wall at hand (tests, output).
inline Vec3 closest_point_of(const Wall& w, const Vec3& x, bool* inside = nullptr) {
  const WallFrames f = wall_frames({w});
  Vec3 out;
  const bool in = f.closest_point(0, x.data(), out.data());
  if (inside) *inside = in;
  return out;
}

}  // namespace talus
