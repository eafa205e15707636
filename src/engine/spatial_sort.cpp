#include "engine/spatial_sort.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "engine/links.h"

namespace talus {
namespace {

// the low 21 bits of v spread to every third bit of a 63-bit key.
std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

template <class T>
void permute(std::vector<T>& v, const std::vector<Index>& from) {
  std::vector<T> out(from.size());
  for (size_t i = 0; i < from.size(); ++i) out[i] = v[from[i]];
  v = std::move(out);
}

// a pair list's keys and springs re-sorted by (first, second), as the rebuild's merge walk
// reads them.
void sort_by_keys(std::vector<Index>& first, std::vector<Index>& second,
                  std::vector<Vec3>& spring) {
  std::vector<Index> order(first.size());
  std::iota(order.begin(), order.end(), Index{0});
  std::sort(order.begin(), order.end(), [&](Index x, Index y) {
    return first[x] != first[y] ? first[x] < first[y] : second[x] < second[y];
  });
  permute(first, order), permute(second, order), permute(spring, order);
}

}  // namespace

std::vector<Index> spatial_order(const State& state, const Model& model) {
  const BodyArrays& b = state.bodies;
  const SphereArrays& s = state.spheres;
  const size_t n = b.size();
  double largest = 0;
  for (double r : s.radius) largest = std::max(largest, r);
  Vec3 lo = Vec3::Constant(1e300);
  for (size_t i = 0; i < n; ++i)
    if (in_domain(model, b.position[i])) lo = lo.cwiseMin(b.position[i]);
  const double cell = largest > 0 ? 2 * largest : 1;
  std::vector<std::uint64_t> key(n, ~std::uint64_t{0});  // outside: last
  for (size_t i = 0; i < n; ++i) {
    if (!in_domain(model, b.position[i])) continue;
    std::uint64_t k = 0;
    for (int c = 0; c < 3; ++c) {
      const double at = std::floor((b.position[i][c] - lo[c]) / cell);
      k |= spread_bits(static_cast<std::uint64_t>(std::clamp(at, 0.0, 2097151.0))) << c;
    }
    key[i] = k;
  }
  std::vector<Index> order(n);
  std::iota(order.begin(), order.end(), Index{0});
  // ties by id: the order is a function of positions and ids, not of the order before.
  std::sort(order.begin(), order.end(), [&](Index x, Index y) {
    return key[x] != key[y] ? key[x] < key[y] : b.id[x] < b.id[y];
  });
  return order;
}

void reorder_bodies(State& state, const std::vector<Index>& order) {
  BodyArrays& b = state.bodies;
  SphereArrays& s = state.spheres;
  const size_t n = b.size();
  std::vector<Index> body_new(n);  // old body index -> new
  for (size_t i = 0; i < n; ++i) body_new[order[i]] = static_cast<Index>(i);
  std::vector<Index> sphere_from;  // new sphere index -> old
  sphere_from.reserve(s.size());
  for (size_t i = 0; i < n; ++i) {
    const Index o = order[i];
    for (Index k = 0; k < b.sphere_count[o]; ++k) sphere_from.push_back(b.first_sphere[o] + k);
  }
  std::vector<Index> sphere_new(s.size());
  for (size_t k = 0; k < sphere_from.size(); ++k)
    sphere_new[sphere_from[k]] = static_cast<Index>(k);

  for_each_body_array(b, [&](auto& v) { permute(v, order); });
  Index first = 0;
  for (size_t i = 0; i < n; ++i) {
    b.first_sphere[i] = first;
    first += b.sphere_count[i];
  }
  for_each_sphere_array(s, [&](auto& v) { permute(v, sphere_from); });
  for (Index& body : s.body) body = body_new[body];

  // the springs go with their pairs, re-sorted by the new storage indices for the rebuild's
  // merge walk; the rest of the lists is made anew by the rebuild.
  SpherePairs pairs;
  pairs.a = std::move(state.pairs.a);
  pairs.b = std::move(state.pairs.b);
  pairs.spring = std::move(state.pairs.spring);
  for (Index& a : pairs.a) a = sphere_new[a];
  for (Index& c : pairs.b) c = sphere_new[c];
  sort_by_keys(pairs.a, pairs.b, pairs.spring);
  state.pairs = std::move(pairs);
  WallPairs walls;
  walls.sphere = std::move(state.wall_pairs.sphere);
  walls.wall = std::move(state.wall_pairs.wall);
  walls.spring = std::move(state.wall_pairs.spring);
  for (Index& sphere : walls.sphere) sphere = sphere_new[sphere];
  sort_by_keys(walls.sphere, walls.wall, walls.spring);
  state.wall_pairs = std::move(walls);
  state.loads = {};
  state.neighbours_stale = true;
  if (state.links.size() > 0) remap_link_bodies(state.links, body_new);
}

std::vector<Index> index_by_id(const std::vector<Index>& id) {
  std::vector<Index> index(id.size());
  for (size_t i = 0; i < id.size(); ++i) index[id[i]] = static_cast<Index>(i);
  return index;
}

}  // namespace talus
