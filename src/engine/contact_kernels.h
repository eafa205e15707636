#pragma once
// the bodies of the contact kernels (contacts.h), templates on the law (law.h). contacts.cpp
// builds them for the laws of ContactLawKind; a file with a law of its own (a test's)
// includes this and gets them built for it. the geometry is the law's seam: a law sees only
// the normal, the overlap, the relative velocity at the contact, its pair constants, the
// global constants, dt and the spring.
#include <cmath>
#include <cstdint>
#include <vector>

#include "engine/contacts.h"

namespace talus {

template <class Law>
void set_pair_constants(State& state, const typename Law::Constants& law) {
  const SphereArrays& s = state.spheres;
  SpherePairs& p = state.pairs;
  constexpr size_t n = pair_doubles<Law>;
  p.constants.resize(p.size() * n);
  const long m = static_cast<long>(p.size());
  // the arrays by raw pointer: store_pair is a memcpy, which may alias anything, and the
  // vectors' data pointers would be loaded again after each (5 loads a pair, measured).
  const Index *pa = p.a.data(), *pb = p.b.data();
  const double *stiffness = s.stiffness.data(), *damping_mass = s.damping_mass.data();
  double* out = p.constants.data();
#pragma omp parallel for schedule(static)
  for (long k = 0; k < m; ++k) {
    const Index a = pa[k], b = pb[k];
    const double ma = damping_mass[a], mb = damping_mass[b];
    store_pair<Law>(Law::pair(stiffness[a], stiffness[b], ma * mb / (ma + mb), law), out + k * n);
  }
  WallPairs& w = state.wall_pairs;
  w.constants.resize(w.size() * n);
  const Index *sphere = w.sphere.data(), *wall = w.wall.data();
  const double* radius = s.radius.data();
  const Wall* walls = state.walls.data();
  double* wall_out = w.constants.data();
  for (size_t k = 0; k < w.size(); ++k) {
    const Index b = sphere[k];
    // a wall's stiffness is E_wall times the diameter of the sphere touching it.
    const double wall_k = walls[wall[k]].material.young_modulus * 2 * radius[b];
    store_pair<Law>(Law::pair(wall_k, stiffness[b], damping_mass[b], law), wall_out + k * n);
  }
}

namespace contact_detail {

inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

// pairs go through the law in blocks, as bodies through the integrator: the inputs of a block
// are copied into arrays by component, the law runs in one vectorised loop over the block
// (8 pairs an avx-512 instruction), and the results are copied back to the pair slots.
constexpr int pair_block = 16;

// the block's pairs are listed in `pairs` (touching ones: pairs apart never reach the law).
// the law's constants go into lanes by component as the rest, and are put back into its Pair
// in the vector loop: a Pair of doubles is scalars to the compiler, so the loop reads lanes.
// Track: each pair's dissipated energy (J, Law::force_dissipating) into dissipated[k].
template <class Law, bool Track>
void sphere_sphere_block(const SphereArrays& s, const std::vector<Vec3>& omega, SpherePairs& p,
                         ContactLoads& loads, const typename Law::Constants& law, double dt,
                         const long* pairs, int count, double* dissipated) {
  constexpr int B = pair_block, n = pair_doubles<Law>;
  alignas(64) double xa[3][B], xb[3][B], va[3][B], vb[3][B], wa[3][B], wb[3][B];
  alignas(64) double ra[B], rb[B], constants[n][B], spring[3][B];
  alignas(64) double force[3][B], torque_a[3][B], torque_b[3][B];
  [[maybe_unused]] alignas(64) double lost[Track ? B : 1];  // unit: J, by lane
  for (int j = 0; j < count; ++j) {
    const long k = pairs[j];
    const Index a = p.a[k], b = p.b[k];
    const Index body_a = s.body[a], body_b = s.body[b];
    for (int c = 0; c < 3; ++c) {
      xa[c][j] = s.position[a][c];
      xb[c][j] = s.position[b][c];
      va[c][j] = s.velocity[a][c];
      vb[c][j] = s.velocity[b][c];
      wa[c][j] = omega[body_a][c];
      wb[c][j] = omega[body_b][c];
      spring[c][j] = p.spring[k][c];
    }
    ra[j] = s.radius[a];
    rb[j] = s.radius[b];
    for (int i = 0; i < n; ++i) constants[i][j] = p.constants[k * n + i];
  }
  // vectorised (checked) by gcc on its own; under `omp simd` it gave up on the lane arrays.
  for (int j = 0; j < count; ++j) {
    const double d[3] = {xb[0][j] - xa[0][j], xb[1][j] - xa[1][j], xb[2][j] - xa[2][j]};
    const double reach = ra[j] + rb[j];
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double inverse = 1 / dist;
    const double normal[3] = {d[0] * inverse, d[1] * inverse, d[2] * inverse};
    const double overlap = reach - dist;
    const double la = ra[j] - 0.5 * overlap;
    double arm_a[3], arm_b[3];  // contact point - x_a, contact point - x_b
    for (int c = 0; c < 3; ++c) {
      arm_a[c] = la * normal[c];
      arm_b[c] = arm_a[c] - d[c];
    }
    const double spin_a[3] = {wa[1][j] * arm_a[2] - wa[2][j] * arm_a[1],
                              wa[2][j] * arm_a[0] - wa[0][j] * arm_a[2],
                              wa[0][j] * arm_a[1] - wa[1][j] * arm_a[0]};
    const double spin_b[3] = {wb[1][j] * arm_b[2] - wb[2][j] * arm_b[1],
                              wb[2][j] * arm_b[0] - wb[0][j] * arm_b[2],
                              wb[0][j] * arm_b[1] - wb[1][j] * arm_b[0]};
    double u[3];
    for (int c = 0; c < 3; ++c) u[c] = (vb[c][j] + spin_b[c]) - (va[c][j] + spin_a[c]);
    double f[3], sp[3] = {spring[0][j], spring[1][j], spring[2][j]};
    if constexpr (Track)
      Law::force_dissipating(normal, overlap, u, lane_pair<Law>(constants, j), law,
                             law.grain_friction, dt, sp, f, lost[j]);
    else
      Law::force(normal, overlap, u, lane_pair<Law>(constants, j), law, law.grain_friction, dt, sp,
                 f);
    const double ta[3] = {arm_a[2] * f[1] - arm_a[1] * f[2], arm_a[0] * f[2] - arm_a[2] * f[0],
                          arm_a[1] * f[0] - arm_a[0] * f[1]};  // arm_a x (-f)
    const double tb[3] = {arm_b[1] * f[2] - arm_b[2] * f[1], arm_b[2] * f[0] - arm_b[0] * f[2],
                          arm_b[0] * f[1] - arm_b[1] * f[0]};
    for (int c = 0; c < 3; ++c) {
      force[c][j] = f[c];
      spring[c][j] = sp[c];
      torque_a[c][j] = ta[c];
      torque_b[c][j] = tb[c];
    }
  }
  for (int j = 0; j < count; ++j) {
    const long k = pairs[j];
    Load& on_a = loads.slot[p.slot_a[k]];
    Load& on_b = loads.slot[p.slot_b[k]];
    p.touching[k] = 1;
    if constexpr (Track) dissipated[k] = lost[j];
    for (int c = 0; c < 3; ++c) {
      p.spring[k][c] = spring[c][j];
      on_b.force[c] = force[c][j];
      on_b.torque[c] = torque_b[c][j];
      on_a.force[c] = -force[c][j];  // the gather adds it: a - f is a + (-f) exactly
      on_a.torque[c] = torque_a[c][j];
    }
  }
}

// whether pair k is apart: the test of the law's kernel, in scalars. by raw pointers: through
// the vectors gcc loaded their data pointers again for every candidate (5 loads), as the lists
// the scan fills are stores it could not tell from them.
inline bool apart(const Index* pa, const Index* pb, const Vec3* position, const double* radius,
                  long k) {
  const Index a = pa[k], b = pb[k];
  const double* xa = position[a].data();
  const double* xb = position[b].data();
  const double d[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
  const double reach = radius[a] + radius[b];
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2] >= reach * reach;
}

// a pair apart: its spring is forgotten and it passes nothing on. one that was apart the step
// before holds zeros already: a byte read and no stores.
inline void forget(SpherePairs& p, ContactLoads& loads, long k) {
  if (!p.touching[k]) return;
  p.touching[k] = 0;
  p.spring[k].setZero();
  for (const Index slot : {p.slot_a[k], p.slot_b[k]}) {
    loads.slot[slot].force.setZero();
    loads.slot[slot].torque.setZero();
  }
}

}  // namespace contact_detail

// each thread takes a contiguous range of pairs and fills blocks with its touching ones: in a
// flow most candidate pairs are apart, and the law's vector loop then runs on full blocks. the
// ranges follow the threads' times (thread_split.h).
template <class Law, bool Track>
void sphere_sphere_forces(State& state, const typename Law::Constants& law, double dt,
                          double* dissipated) {
  using namespace contact_detail;
  SpherePairs& p = state.pairs;
  split_for(state.splits.pairs, static_cast<long>(p.size()), [&](long begin, long end) {
    // both lists filled without a branch (a pair goes to one, the index is written to both):
    // about half the candidates of a dense heap are apart, a branch on it mispredicts.
    long touching[pair_block], away[pair_block];
    int count = 0, count_away = 0;
    const Index *pa = p.a.data(), *pb = p.b.data();
    const Vec3* position = state.spheres.position.data();
    const double* radius = state.spheres.radius.data();
    for (long k = begin; k < end; ++k) {
      const bool off = apart(pa, pb, position, radius, k);
      touching[count] = k;
      away[count_away] = k;
      count += !off;
      count_away += off;
      if (count == pair_block) {
        sphere_sphere_block<Law, Track>(state.spheres, state.bodies.angular_velocity, p,
                                        state.loads, law, dt, touching, count, dissipated);
        count = 0;
      }
      if (count_away == pair_block) {
        for (int j = 0; j < count_away; ++j) forget(p, state.loads, away[j]);
        count_away = 0;
      }
    }
    for (int j = 0; j < count_away; ++j) forget(p, state.loads, away[j]);
    if (count > 0)
      sphere_sphere_block<Law, Track>(state.spheres, state.bodies.angular_velocity, p, state.loads,
                                      law, dt, touching, count, dissipated);
  });
}

namespace contact_detail {

// the wall pairs of one wall type in `list` (pair indices) through the law; Frame's closest
// point is the only thing that differs between types. a solid (a box) may hold the centre
// itself: the signed distance is then negative, the normal points out of the nearest face and
// the overlap is r + depth.
// `every_pair`: the walls are all of this type (the flume's rectangles), so list[j] is j
// and wall w is frames[w]: the loop then reads neither list, as before there were types.
// Track: each pair's dissipated energy (J) into dissipated[rank], by rank as its force.
template <class Law, class Frame, bool every_pair = false, bool Track = false>
void wall_kernel(State& state, const std::vector<Frame>& frames, const std::vector<Index>& list,
                 const typename Law::Constants& law, double dt, ThreadSplit& split,
                 double* dissipated) {
  const SphereArrays& s = state.spheres;
  const std::vector<Vec3>& omega = state.bodies.angular_velocity;
  WallPairs& p = state.wall_pairs;
  const std::vector<std::uint32_t>& frame_index = p.frames.index;
  const long m = static_cast<long>(list.size());
  split_for(split, m, [&](long from, long to) {
    for (long j = from; j < to; ++j) {
      const Index k = every_pair ? static_cast<Index>(j) : list[j];
      const Index b = p.sphere[k];
      const Frame& wall = frames[every_pair ? p.wall[k] : frame_index[p.wall[k]]];
      const double* x = s.position[b].data();
      double touch[3];
      const bool inside = closest_point(wall, x, touch);  // a constant false but for a solid
      const double d[3] = {x[0] - touch[0], x[1] - touch[1], x[2] - touch[2]};
      const double r = s.radius[b];
      const double dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      const Index rank = p.rank[k];
      double* force = p.force[rank].data();
      double* spring = p.spring[k].data();
      double* torque = state.loads.slot[p.slot[k]].torque.data();
      double* share = state.loads.slot[p.slot[k]].force.data();
      const bool apart = !inside && dist2 >= r * r;
      if (apart) {
        // apart the step before too: its force, spring and slot hold zeros already (a build
        // marks the pairs that carry a spring touching, assign_load_slots). a byte read, no
        // scattered stores.
        if (!p.touching[rank]) continue;
        p.touching[rank] = 0;
        for (int c = 0; c < 3; ++c) share[c] = 0;
        for (int c = 0; c < 3; ++c) force[c] = spring[c] = torque[c] = 0;
        continue;
      }
      p.touching[rank] = 1;
      const double dist = std::sqrt(dist2);
      const double signed_dist = inside ? -dist : dist;  // unit: m, < 0 inside a solid
      double n[3];
      if (dist > 0) {
        const double inverse = 1 / signed_dist;
        for (int c = 0; c < 3; ++c) n[c] = d[c] * inverse;
      } else {
        // a centre on the surface itself has no direction to it: the frame's normal there.
        fallback_normal(wall, x, n);
      }
      const double overlap = r - signed_dist;
      const double half = 0.5 * overlap;
      double contact[3], arm[3];
      for (int c = 0; c < 3; ++c) {
        contact[c] = touch[c] - half * n[c];
        arm[c] = contact[c] - x[c];
      }
      double spin[3];
      cross(omega[s.body[b]].data(), arm, spin);
      const double* vb = s.velocity[b].data();
      const double u[3] = {vb[0] + spin[0], vb[1] + spin[1], vb[2] + spin[2]};
      constexpr size_t width = pair_doubles<Law>;
      const typename Law::Pair pair = load_pair<Law>(&p.constants[k * width]);
      double f[3];
      if constexpr (Track)
        Law::force_dissipating(n, overlap, u, pair, law, wall.friction, dt, spring, f,
                               dissipated[rank]);
      else
        Law::force(n, overlap, u, pair, law, wall.friction, dt, spring, f);
      cross(arm, f, torque);
      double* point = p.contact_point[rank].data();
      for (int c = 0; c < 3; ++c) {
        force[c] = share[c] = f[c];
        point[c] = contact[c];
      }
    }
  });
}

// the seam rule for triangle meshes (contacts.cpp): law-free, after the triangles' kernel.
void drop_seam_duplicates(State& state);

}  // namespace contact_detail

// each type's pairs through its own kernel, then the seam rule over the triangles' pairs.
template <class Law, bool Track>
void sphere_wall_forces(State& state, const typename Law::Constants& law, double dt,
                        double* dissipated) {
  using namespace contact_detail;
  WallPairs& p = state.wall_pairs;
  const WallFrames& f = p.frames;
  const auto& by_type = p.by_type;
  const std::vector<Index>& rectangles = by_type[static_cast<int>(WallType::rectangle)];
  auto& splits = state.splits.walls;
  ThreadSplit& rectangle_split = splits[static_cast<int>(WallType::rectangle)];
  if (f.rectangles.size() == f.type.size()) {
    wall_kernel<Law, RectangleFrame, true, Track>(state, f.rectangles, rectangles, law, dt,
                                                  rectangle_split, dissipated);
    return;
  }
  if (!rectangles.empty())
    wall_kernel<Law, RectangleFrame, false, Track>(state, f.rectangles, rectangles, law, dt,
                                                   rectangle_split, dissipated);
  if (!by_type[static_cast<int>(WallType::box)].empty())
    wall_kernel<Law, BoxFrame, false, Track>(state, f.boxes,
                                             by_type[static_cast<int>(WallType::box)], law, dt,
                                             splits[static_cast<int>(WallType::box)], dissipated);
  if (!by_type[static_cast<int>(WallType::triangle)].empty()) {
    wall_kernel<Law, TriangleFrame, false, Track>(
        state, f.triangles, by_type[static_cast<int>(WallType::triangle)], law, dt,
        splits[static_cast<int>(WallType::triangle)], dissipated);
    if (!p.seam_spheres.empty()) drop_seam_duplicates(state);
  }
}

}  // namespace talus
