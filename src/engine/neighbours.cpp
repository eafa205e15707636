#include "engine/neighbours.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <ranges>

#include "engine/counting_sort.h"
#include "engine/gather.h"
#include "engine/spatial_sort.h"
#include "engine/wall_grid.h"

namespace talus {

namespace {

// in_domain() of model.h over components and without branches (& not &&), for the vectoriser.
inline bool inside_box(const double x[3], const double lo[3], const double hi[3]) {
  return (x[0] >= lo[0]) & (x[1] >= lo[1]) & (x[2] >= lo[2]) & (x[0] <= hi[0]) & (x[1] <= hi[1]) &
         (x[2] <= hi[2]);
}

// the members' positions now and at the last build, and the domain, as the checks read them.
struct Moves {
  long n;
  const double* x;      // unit: m, 3 a member
  const double* built;  // unit: m, 3 a member
  double lo[3], hi[3];  // unit: m, the domain
  Moves(const State& state, const Model& model)
      : n(static_cast<long>(state.spheres.size())),
        x(state.spheres.position.data()->data()),
        built(state.spheres.position_at_build.data()->data()),
        lo{model.domain_lower.x(), model.domain_lower.y(), model.domain_lower.z()},
        hi{model.domain_upper.x(), model.domain_upper.y(), model.domain_upper.z()} {}
};

// the tracked members' displacements since the build, about a centre c, in one pass.
struct Displacements {
  bool back = false;    // a sphere outside the domain at the build came back in
  double largest2 = 0;  // unit: m^2, the largest squared displacement
  double spread2 = 0;   // unit: m^2, the largest squared displacement about c
};

Displacements displacements(const Moves& m, const Vec3& c) {
  const double *x = m.x, *built = m.built, *lo = m.lo, *hi = m.hi;
  const double c0 = c.x(), c1 = c.y(), c2 = c.z();
  int back = 0;
  double largest2 = 0, spread2 = 0;  // unit: m^2
  // every step, so written without branches (| not ||, selects): vectorised (checked). a
  // sphere outside the domain at the build counts only when it comes back in.
  // clang-format off
#pragma omp parallel for simd schedule(static) reduction(| : back) \
    reduction(max : largest2, spread2)
  // clang-format on
  for (long i = 0; i < m.n; ++i) {
    const double* p = x + 3 * i;
    const double* q = built + 3 * i;
    const bool was_inside = inside_box(q, lo, hi), inside = inside_box(p, lo, hi);
    const double d0 = p[0] - q[0], d1 = p[1] - q[1], d2 = p[2] - q[2];
    const double e0 = d0 - c0, e1 = d1 - c1, e2 = d2 - c2;
    back |= !was_inside & inside;
    largest2 = std::max(largest2, was_inside ? d0 * d0 + d1 * d1 + d2 * d2 : 0.0);
    spread2 = std::max(spread2, was_inside ? e0 * e0 + e1 * e1 + e2 * e2 : 0.0);
  }
  return {back != 0, largest2, spread2};
}

// unit: m; the middle of the box of the tracked members' displacements (0 for none).
Vec3 middle_displacement(const Moves& m) {
  const double *x = m.x, *built = m.built, *lo = m.lo, *hi = m.hi;
  constexpr double far = 1e300;
  double low0 = far, low1 = far, low2 = far, high0 = -far, high1 = -far, high2 = -far;  // unit: m
  // clang-format off
#pragma omp parallel for simd schedule(static) \
    reduction(max : high0, high1, high2) reduction(min : low0, low1, low2)
  // clang-format on
  for (long i = 0; i < m.n; ++i) {
    const double* p = x + 3 * i;
    const double* q = built + 3 * i;
    const bool was_inside = inside_box(q, lo, hi);
    low0 = std::min(low0, was_inside ? p[0] - q[0] : far);
    low1 = std::min(low1, was_inside ? p[1] - q[1] : far);
    low2 = std::min(low2, was_inside ? p[2] - q[2] : far);
    high0 = std::max(high0, was_inside ? p[0] - q[0] : -far);
    high1 = std::max(high1, was_inside ? p[1] - q[1] : -far);
    high2 = std::max(high2, was_inside ? p[2] - q[2] : -far);
  }
  // with no sphere tracked, low + high = far - far = 0.
  return 0.5 * Vec3(low0 + high0, low1 + high1, low2 + high2);
}

}  // namespace

bool neighbours_need_refresh(State& state, const Model& model) {
  if (state.neighbours_stale) return true;
  const double skin2 = model.skin * model.skin;
  // about the middle found last: a drift changes little from one step to the next.
  const Moves moves(state, model);
  const Displacements d = displacements(moves, state.drift_centre);
  if (d.back) return true;
  // the walls stand still: a sphere-wall pair left out was more than r + skin apart, so a
  // sphere that moved less than the skin cannot reach it.
  if (d.largest2 > skin2) return true;
  // a sphere pair left out had a gap of at least the skin, closed since by at most
  // |d_b - d_a| <= |d_b| + |d_a|: within the skin while every sphere moved less than half of it.
  if (4 * d.largest2 <= skin2) return false;
  // a drift shared by all closes no gap: |d_b - d_a| <= |d_b - c| + |d_a - c| for any c. a
  // flow sliding as a block then rebuilds when the walls call for it, at the whole skin.
  if (4 * d.spread2 <= skin2) return false;
  // the middle found last lags a drift that grew: find it again and measure about it before a
  // build. cost: two more passes on such steps only.
  state.drift_centre = middle_displacement(moves);
  return 4 * displacements(moves, state.drift_centre).spread2 > skin2;
}

namespace {

struct Grid {
  Vec3 lower;
  double cell = 1;
  int nx = 1, ny = 1, nz = 1;
  std::vector<Index> cell_begin;  // (n_cells + 1)
  std::vector<Index> members;     // sphere indices, by cell, ascending within a cell
  // the members' position, radius and family (sphere_family) by component, copied in
  // member order and all as doubles (a family, a body id, below 2^53 is exact): the partner search
  // tests a row of cells in one vector loop. unit: m for x, y, z, radius.
  std::vector<double> x, y, z, radius, family;

  int clamp_axis(double x, double lo, int n) const {
    const int c = static_cast<int>(std::floor((x - lo) / cell));
    return std::clamp(c, 0, n - 1);
  }
  int cell_of(const Vec3& x, int& ix, int& iy, int& iz) const {
    ix = clamp_axis(x.x(), lower.x(), nx);
    iy = clamp_axis(x.y(), lower.y(), ny);
    iz = clamp_axis(x.z(), lower.z(), nz);
    return (iz * ny + iy) * nx + ix;
  }
};

Grid build_grid(const SphereArrays& s, const std::vector<double>& family,
                const std::vector<char>& tracked, double skin) {
  Grid g;
  const long n = static_cast<long>(s.size());
  constexpr double far = 1e300;
  double lo0 = far, lo1 = far, lo2 = far, hi0 = -far, hi1 = -far, hi2 = -far;  // unit: m
  double largest = 0;                                                          // unit: m
  // clang-format off
#pragma omp parallel for schedule(static) reduction(min : lo0, lo1, lo2) \
    reduction(max : hi0, hi1, hi2, largest)
  // clang-format on
  for (long i = 0; i < n; ++i) {
    largest = std::max(largest, s.radius[i]);
    if (!tracked[i]) continue;
    const double* x = s.position[i].data();
    lo0 = std::min(lo0, x[0]), lo1 = std::min(lo1, x[1]), lo2 = std::min(lo2, x[2]);
    hi0 = std::max(hi0, x[0]), hi1 = std::max(hi1, x[1]), hi2 = std::max(hi2, x[2]);
  }
  Vec3 lo(lo0, lo1, lo2), hi(hi0, hi1, hi2);
  if (lo.x() > hi.x()) lo = hi = Vec3::Zero();  // nothing inside: an empty one-cell grid
  g.cell = 2 * largest + skin;
  g.lower = lo;
  // cap the cell count so that a far-flung sphere cannot blow up memory; clamping into the
  // edge cells keeps the search correct, only slower.
  const double max_cells_per_axis = 4096;
  auto count = [&](double span) {
    return static_cast<int>(std::min(max_cells_per_axis, std::floor(span / g.cell) + 1));
  };
  g.nx = count(hi.x() - lo.x());
  g.ny = count(hi.y() - lo.y());
  g.nz = count(hi.z() - lo.z());
  const size_t cells = static_cast<size_t>(g.nx) * g.ny * g.nz;
  // each sphere's cell (three divisions), an untracked one past the last.
  std::vector<Index> cell_of(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    int ix, iy, iz;
    cell_of[i] = tracked[i] ? g.cell_of(s.position[i], ix, iy, iz) : static_cast<Index>(cells);
  }
  stable_counting_sort(cell_of, cells, g.cell_begin, g.members);
  const long tracked_count = static_cast<long>(g.members.size());
  for (auto* v : {&g.x, &g.y, &g.z, &g.radius, &g.family}) v->resize(tracked_count);
#pragma omp parallel for schedule(static)
  for (long k = 0; k < tracked_count; ++k) {
    const Index b = g.members[k];
    const double* x = s.position[b].data();
    g.x[k] = x[0], g.y[k] = x[1], g.z[k] = x[2];
    g.radius[k] = s.radius[b];
    g.family[k] = family.empty() ? s.body[b] : family[b];
  }
  return g;
}

// the partners of grid member m (sphere a = members[m]) in the forward half of its 27 cells:
// the members after it in its own cell and the next cell along x, then the row of three cells
// at y + 1 and the nine at z + 1, each a run of members (cells are numbered along x). every
// pair of neighbouring spheres is in exactly one of the two's forward half, and the test is
// symmetric to the bit (d and -d, r_a + r_b), so the pairs are those of the whole 27 cells
// tested from the side of the smaller id, half the tests. the partners, as storage indices,
// are the first n of `out`, n returned; `out` and `hit` (scratch) only grow.
size_t collect_forward_partners(const Grid& g, long m, const SphereArrays& s, double skin,
                                std::vector<Index>& out, std::vector<long>& hit) {
  const Index a = g.members[m];
  int ix, iy, iz;
  g.cell_of(s.position[a], ix, iy, iz);
  const double xa = g.x[m], ya = g.y[m], za = g.z[m];
  const double ra = g.radius[m], family_a = g.family[m];
  Index first[6], last[6];
  int rows = 0;
  size_t total = 0;
  auto add_row = [&](int z, int y, int x_from) {
    const int row = (z * g.ny + y) * g.nx;
    first[rows] = g.cell_begin[row + std::max(x_from, 0)];
    last[rows] = g.cell_begin[row + std::min(ix + 1, g.nx - 1) + 1];
    total += last[rows] - first[rows];
    ++rows;
  };
  // its own cell from the member after it, and the cell at x + 1.
  first[0] = static_cast<Index>(m + 1);
  last[0] = g.cell_begin[(iz * g.ny + iy) * g.nx + std::min(ix + 1, g.nx - 1) + 1];
  total = last[0] - first[0];
  rows = 1;
  if (iy + 1 < g.ny) add_row(iz, iy + 1, ix - 1);
  if (iz + 1 < g.nz)
    for (int y = std::max(iy - 1, 0); y <= std::min(iy + 1, g.ny - 1); ++y)
      add_row(iz + 1, y, ix - 1);
  if (out.size() < total) out.resize(total);
  if (hit.size() < total) hit.resize(total);
  const double *px = g.x.data(), *py = g.y.data(), *pz = g.z.data();
  const double *pr = g.radius.data(), *pfamily = g.family.data();
  long* h = hit.data();
  // the tests, a row at a time in a vector loop: 1 or 0 for each member, as a long (the width
  // of a double lane).
  for (int r = 0; r < rows; ++r) {
    const long from = first[r], count = last[r] - first[r];
    // vectorised (checked): the search's tests, 4 members an avx2 instruction.
    for (long j = 0; j < count; ++j) {
      const long k = from + j;
      const double d0 = px[k] - xa, d1 = py[k] - ya, d2 = pz[k] - za;
      const double reach = ra + pr[k] + skin;
      const bool partner = (pfamily[k] != family_a) & (d0 * d0 + d1 * d1 + d2 * d2 < reach * reach);
      h[j] = partner;
    }
    h += count;
  }
  // then the partners kept without branches: each member is written and counted by its test.
  const Index* members = g.members.data();
  Index* partner = out.data();
  size_t count = 0, j = 0;
  for (int r = 0; r < rows; ++r) {
    for (Index k = first[r]; k < last[r]; ++k, ++j) {
      partner[count] = members[k];
      count += hit[j];
    }
  }
  return count;
}

// the old spring of each new pair, by a merge walk over two lists sorted the same way.
template <class KeyA, class KeyB>
std::vector<Vec3> carry_springs(const std::vector<Index>& old_first,
                                const std::vector<Index>& old_second,
                                const std::vector<Vec3>& old_spring, const KeyA& new_first,
                                const KeyB& new_second) {
  std::vector<Vec3> spring(new_first.size(), Vec3::Zero());
  const long m = static_cast<long>(new_first.size()), old_m = static_cast<long>(old_first.size());
  auto before = [&](long o, long k) {  // old pair o sorts before new pair k
    return old_first[o] < new_first[k] ||
           (old_first[o] == new_first[k] && old_second[o] < new_second[k]);
  };
  // each thread walks its own range of new pairs, from the first old pair not before it.
#pragma omp parallel
  {
    const long t = omp_get_thread_num(), used = omp_get_num_threads();
    const long begin = m * t / used, end = m * (t + 1) / used;
    // an empty range reads no key (begin may be past the end).
    const auto olds = std::views::iota(0L, begin < end ? old_m : 0L);
    long o =
        std::ranges::partition_point(olds, [&](long x) { return before(x, begin); }) - olds.begin();
    for (long k = begin; k < end; ++k) {
      while (o < old_m && before(o, k)) ++o;
      if (o < old_m && old_first[o] == new_first[k] && old_second[o] == new_second[k])
        spring[k] = old_spring[o];
    }
  }
  return spring;
}

// a sphere's family: its body, or, for a shape that does not touch its own kind (a net's
// node), minus one less the shape, shared by every body of it. two spheres of one family are
// never a pair. empty when every shape touches its own: the family is then the body, and a
// world without nodes makes no pass for it.
std::vector<double> sphere_family(const State& state, const Model& model) {
  const SphereArrays& s = state.spheres;
  const BodyArrays& b = state.bodies;
  const long n = static_cast<long>(s.size());
  bool any = false;
  for (const ClumpTemplate& shape : model.shapes) any = any || !shape.touches_own_shape;
  if (!any) return {};
  std::vector<double> family(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    const Index body = s.body[i], shape = b.shape[body];
    family[i] = model.shapes[shape].touches_own_shape ? static_cast<double>(body)
                                                      : -1.0 - static_cast<double>(shape);
  }
  return family;
}

void build_sphere_pairs(State& state, const Model& model, const std::vector<char>& tracked,
                        double skin) {
  const SphereArrays& s = state.spheres;
  const Index n = static_cast<Index>(s.size());
  const std::vector<double> family = sphere_family(state, model);
  const Grid grid = build_grid(s, family, tracked, skin);
  const long members = static_cast<long>(grid.members.size());
  const int threads = omp_get_max_threads();
  // each pair as found, (a, b) with a the sphere of the smaller stable id, in per-thread lists;
  // then grouped by a and each group sorted by b: the list sorted by storage (a, b), the same
  // for any thread count and any order of finding.
  std::vector<std::vector<Index>> local_a(threads), local_b(threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    const int used = omp_get_num_threads();
    const long begin = members * t / used, end = members * (t + 1) / used;
    std::vector<Index> partners;
    std::vector<long> hit;
    const std::vector<Index>& id = s.id;
    for (long m = begin; m < end; ++m) {
      const Index a = grid.members[m];
      const size_t found = collect_forward_partners(grid, m, s, skin, partners, hit);
      for (size_t j = 0; j < found; ++j) {
        const Index b = partners[j];
        const bool a_first = id[a] < id[b];
        local_a[t].push_back(a_first ? a : b);
        local_b[t].push_back(a_first ? b : a);
      }
    }
  }
  std::vector<size_t> offset(threads + 1, 0);
  for (int t = 0; t < threads; ++t) offset[t + 1] = offset[t] + local_a[t].size();
  std::vector<Index> found_a(offset[threads]), found_b(offset[threads]);
#pragma omp parallel for schedule(static, 1) num_threads(threads)
  for (int t = 0; t < threads; ++t) {
    std::copy(local_a[t].begin(), local_a[t].end(), found_a.begin() + offset[t]);
    std::copy(local_b[t].begin(), local_b[t].end(), found_b.begin() + offset[t]);
  }
  SpherePairs fresh;
  std::vector<Index> by_a;
  stable_counting_sort(found_a, n, fresh.outgoing_begin, by_a);
  const long m_pairs = static_cast<long>(by_a.size());
  fresh.a.resize(m_pairs);
  fresh.b.resize(m_pairs);
#pragma omp parallel for schedule(static)
  for (Index a = 0; a < n; ++a) {
    const Index from = fresh.outgoing_begin[a], to = fresh.outgoing_begin[a + 1];
    for (Index k = from; k < to; ++k) {
      fresh.a[k] = a;
      fresh.b[k] = found_b[by_a[k]];
    }
    std::sort(fresh.b.begin() + from, fresh.b.begin() + to);
  }
  const SpherePairs& old = state.pairs;
  fresh.spring = carry_springs(old.a, old.b, old.spring, fresh.a, fresh.b);
  const size_t m = fresh.size();
  // a pair with a carried spring counts as touching until the law or `forget` sees it: one that
  // is apart just after the build must still lose its spring (its slots start at zero).
  fresh.touching.resize(m);
#pragma omp parallel for schedule(static)
  for (size_t k = 0; k < m; ++k) fresh.touching[k] = fresh.spring[k] != Vec3::Zero();
  // incoming lists: a counting sort over b, stable in pair order, hence ascending in a.
  stable_counting_sort(fresh.b, n, fresh.incoming_begin, fresh.incoming);
  state.pairs = std::move(fresh);
}

// spheres with two or more candidate pairs with triangles of one mesh. a sphere's pairs are
// few (a handful of facets at most within reach): a quadratic look per sphere.
std::vector<Index> seam_spheres(const WallPairs& p) {
  std::vector<Index> out;
  const Index n = static_cast<Index>(p.sphere_begin.size() - 1);
  for (Index i = 0; i < n; ++i) {
    bool seam = false;
    for (Index k = p.sphere_begin[i]; !seam && k < p.sphere_begin[i + 1]; ++k) {
      if (p.frames.type[p.wall[k]] != WallType::triangle) continue;
      const std::uint32_t mesh = p.frames.triangles[p.frames.index[p.wall[k]]].mesh;
      for (Index j = k + 1; !seam && j < p.sphere_begin[i + 1]; ++j)
        seam = p.frames.type[p.wall[j]] == WallType::triangle &&
               p.frames.triangles[p.frames.index[p.wall[j]]].mesh == mesh;
    }
    if (seam) out.push_back(i);
  }
  return out;
}

void build_wall_pairs(State& state, const std::vector<char>& tracked, double skin) {
  const SphereArrays& s = state.spheres;
  const Index n = static_cast<Index>(s.size());
  WallPairs fresh;
  // the last build's frames while the walls are those they were made of; the old pairs need
  // none of them below (their springs are carried by sphere and wall index).
  WallPairs& last = state.wall_pairs;
  if (last.frames_of == state.walls_changes && last.frames.type.size() == state.walls.size())
    fresh.frames = std::move(last.frames);
  else
    fresh.frames = wall_frames(state.walls);
  fresh.frames_of = state.walls_changes;
  const WallFrames& frames = fresh.frames;
  fresh.sphere_begin.assign(n + 1, 0);
  // a sphere tests the walls of its cell only, ascending: the pairs a test of every wall finds.
  const WallGrid grid = wall_grid(frames, s, tracked, skin);
  // contiguous sphere ranges per thread, joined in thread order: sorted by (sphere, wall).
  const int threads = omp_get_max_threads();
  std::vector<std::vector<Index>> local_sphere(threads), local_wall(threads);
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), used = omp_get_num_threads();
    const Index begin = static_cast<Index>(static_cast<size_t>(n) * t / used);
    const Index end = static_cast<Index>(static_cast<size_t>(n) * (t + 1) / used);
    for (Index i = begin; i < end; ++i) {
      const double reach = s.radius[i] + skin;
      const double* x = s.position[i].data();
      if (!tracked[i]) continue;
      for (const Index w : grid.candidates(x)) {
        if (!frames.may_reach(w, x, reach)) continue;
        // the kernels' own closest point, so that a candidate is what the kernel would touch.
        double touch[3];
        const bool inside = frames.closest_point(w, x, touch);
        const double d[3] = {x[0] - touch[0], x[1] - touch[1], x[2] - touch[2]};
        if (inside || d[0] * d[0] + d[1] * d[1] + d[2] * d[2] < reach * reach) {
          local_sphere[t].push_back(i);
          local_wall[t].push_back(w);
          ++fresh.sphere_begin[i + 1];
        }
      }
    }
  }
  for (Index i = 0; i < n; ++i) fresh.sphere_begin[i + 1] += fresh.sphere_begin[i];
  for (int t = 0; t < threads; ++t) {
    fresh.sphere.insert(fresh.sphere.end(), local_sphere[t].begin(), local_sphere[t].end());
    fresh.wall.insert(fresh.wall.end(), local_wall[t].begin(), local_wall[t].end());
  }
  const WallPairs& old = state.wall_pairs;
  fresh.spring = carry_springs(old.sphere, old.wall, old.spring, fresh.sphere, fresh.wall);
  const size_t m = fresh.size();
  fresh.force.assign(m, Vec3::Zero());
  // touching, by rank, is set with the ranks (assign_load_slots).
  fresh.contact_point.assign(m, Vec3::Zero());
  for (Index k = 0; k < m; ++k)
    fresh.by_type[static_cast<int>(frames.type[fresh.wall[k]])].push_back(k);
  if (!fresh.by_type[static_cast<int>(WallType::triangle)].empty())
    fresh.seam_spheres = seam_spheres(fresh);
  state.wall_pairs = std::move(fresh);
}

}  // namespace

void refresh_neighbours(State& state, const Model& model) {
  if (state.spheres.size() == 0) return;
  const SphereArrays& s = state.spheres;
  const long n = static_cast<long>(s.size());
  std::vector<char> tracked(n);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) tracked[i] = in_domain(model, s.position[i]);
  build_sphere_pairs(state, model, tracked, model.skin);
  build_wall_pairs(state, tracked, model.skin);
  assign_load_slots(state);
  state.spheres.position_at_build.resize(n);
  const Vec3* x = s.position.data();
  Vec3* built = state.spheres.position_at_build.data();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) built[i] = x[i];
  state.drift_centre = Vec3::Zero();
  state.neighbours_stale = false;
  ++state.neighbour_builds;
}

}  // namespace talus
