#include "engine/wall_grid.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace talus {

WallGrid wall_grid(const WallFrames& frames, const SphereArrays& spheres,
                   const std::vector<char>& tracked, double skin) {
  WallGrid g;
  const size_t n = frames.type.size();
  if (n <= few_walls) {
    // one cell holding every wall: a few cost less than the grid's passes.
    g.begin = {0, static_cast<std::uint32_t>(n)};
    for (size_t w = 0; w < n; ++w) g.walls.push_back(static_cast<std::uint32_t>(w));
    return g;
  }
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  double reach = 0;  // unit: m, the largest radius + skin, rounded as the build rounds it
  size_t count = 0;
  for (size_t i = 0; i < spheres.size(); ++i) {
    if (!tracked[i]) continue;
    ++count;
    reach = std::max(reach, spheres.radius[i] + skin);
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(lo[k], spheres.position[i][k]);
      hi[k] = std::max(hi[k], spheres.position[i][k]);
    }
  }
  if (count == 0) {
    g.begin.assign(2, 0);  // one cell, no walls: no sphere asks
    return g;
  }
  // cells of a reach or larger, no more than about two a sphere.
  const double most = 2.0 * static_cast<double>(count) + 64;
  g.cell = std::max(reach, 1e-12);
  for (int pass = 0; pass < 64; ++pass) {
    double cells = 1;
    for (int k = 0; k < 3; ++k) cells *= std::floor((hi[k] - lo[k]) / g.cell) + 1;
    if (cells <= most) break;
    g.cell *= std::max(1.01, std::cbrt(cells / most));
  }
  size_t cells = 1;
  for (int k = 0; k < 3; ++k) {
    g.lower[k] = lo[k];
    g.dims[k] = static_cast<int>(std::floor((hi[k] - lo[k]) / g.cell)) + 1;
    cells *= static_cast<size_t>(g.dims[k]);
  }
  // each wall's range of cells, from its box grown by the largest reach.
  std::vector<std::array<int, 6>> range(n);
  g.begin.assign(cells + 1, 0);
  // a wall whose grown box misses the spheres' box is out of every sphere's reach: left out
  // (an empty range), so that a thin bed is not offered the far facets of its border cells.
  for (size_t w = 0; w < n; ++w) {
    bool apart = false;
    for (int k = 0; k < 3; ++k) {
      const double low = frames.lower[w][k] - reach, high = frames.upper[w][k] + reach;
      apart = apart || high < lo[k] || low > hi[k];
      range[w][k] = g.index(low, k);
      range[w][3 + k] = g.index(high, k);
    }
    if (apart) range[w] = {0, 0, 0, -1, -1, -1};
  }
  auto each_cell = [&](size_t w, auto&& visit) {
    const auto& r = range[w];
    for (int c = r[2]; c <= r[5]; ++c)
      for (int b = r[1]; b <= r[4]; ++b)
        for (int a = r[0]; a <= r[3]; ++a)
          visit((static_cast<size_t>(c) * g.dims[1] + b) * g.dims[0] + a);
  };
  for (size_t w = 0; w < n; ++w) each_cell(w, [&](size_t c) { ++g.begin[c + 1]; });
  for (size_t c = 0; c < cells; ++c) g.begin[c + 1] += g.begin[c];
  g.walls.resize(g.begin[cells]);
  std::vector<std::uint32_t> next(g.begin.begin(), g.begin.end() - 1);
  // walls in ascending order: each cell's list comes out ascending.
  for (size_t w = 0; w < n; ++w)
    each_cell(w, [&](size_t c) { g.walls[next[c]++] = static_cast<std::uint32_t>(w); });
  return g;
}

}  // namespace talus
