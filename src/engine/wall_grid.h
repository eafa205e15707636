#pragma once
// the walls binned in a uniform grid over the tracked spheres, for the neighbour build: a
// sphere tests only the walls of its cell, those whose bounding box grown by the largest reach
// (radius + skin) meets the cell, in ascending wall order. any wall whose box a sphere may reach
// is in the sphere's cell (the bounds are widened by the largest reach and mapped to cells by
// the spheres' own rounding; a wall out of reach of the spheres' box is in no cell), so the
// candidate pairs and their order are those of a test of every wall; a mesh of many facets costs a
// sphere the facets near it only. cost: a pass over the spheres for the grid's box and one over
// each wall's cells; the cells are at most about twice the tracked spheres.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/state.h"
#include "engine/wall_frames.h"

namespace talus {

struct WallGrid {
  double lower[3] = {0, 0, 0};  // unit: m, the grid's corner
  double cell = 1;              // unit: m, the cells' edge
  int dims[3] = {1, 1, 1};
  std::vector<std::uint32_t> begin;  // per cell and one: where its walls start in `walls`
  std::vector<std::uint32_t> walls;  // per cell, ascending

  // a coordinate's cell along axis k: monotone in it, the outside counted in the border cells.
  int index(double x, int k) const {
    const double at = std::floor((x - lower[k]) / cell);
    return static_cast<int>(std::clamp(at, 0.0, static_cast<double>(dims[k] - 1)));
  }
  std::uint32_t cell_of(const double x[3]) const {
    std::uint32_t c = 0;
    for (int k = 2; k >= 0; --k)
      c = c * static_cast<std::uint32_t>(dims[k]) + static_cast<std::uint32_t>(index(x[k], k));
    return c;
  }
  // the walls a sphere at x may reach, ascending.
  std::span<const std::uint32_t> candidates(const double x[3]) const {
    const std::uint32_t c = cell_of(x);
    return {walls.data() + begin[c], walls.data() + begin[c + 1]};
  }
};

// up to this many walls (a flume's own), one cell holds them all: no pass over the spheres.
inline constexpr size_t few_walls = 32;

// the grid over the tracked spheres (tracked[i] != 0), with every wall of `frames` binned.
WallGrid wall_grid(const WallFrames& frames, const SphereArrays& spheres,
                   const std::vector<char>& tracked, double skin);

}  // namespace talus
