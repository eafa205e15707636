#include "engine/contacts.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/contact_law.h"
#include "engine/restitution.h"

namespace talus {

LawConstants law_constants(const Model& model) {
  return {damping_ratio_for_restitution(model.contact.restitution), model.contact.tangential_ratio,
          std::tan(model.grain.friction_deg * std::numbers::pi / 180), model.grain.young_modulus};
}

void set_pair_constants(State& state, const LawConstants& law) {
  const SphereArrays& s = state.spheres;
  SpherePairs& p = state.pairs;
  p.normal_stiffness.resize(p.size());
  p.normal_damping.resize(p.size());
  const long m = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < m; ++k) {
    const Index a = p.a[k], b = p.b[k];
    const double ma = s.damping_mass[a], mb = s.damping_mass[b];
    const ContactParams c = contact_params(s.stiffness[a], s.stiffness[b], ma * mb / (ma + mb),
                                           law.damping_ratio, law.tangential_ratio, 0);
    p.normal_stiffness[k] = c.normal_stiffness;
    p.normal_damping[k] = c.normal_damping;
  }
  WallPairs& w = state.wall_pairs;
  w.normal_stiffness.resize(w.size());
  w.normal_damping.resize(w.size());
  for (size_t k = 0; k < w.size(); ++k) {
    const Index b = w.sphere[k];
    // a wall's stiffness is E_wall times the diameter of the sphere touching it.
    const double wall_k = state.walls[w.wall[k]].material.young_modulus * 2 * s.radius[b];
    const ContactParams c = contact_params(wall_k, s.stiffness[b], s.damping_mass[b],
                                           law.damping_ratio, law.tangential_ratio, 0);
    w.normal_stiffness[k] = c.normal_stiffness;
    w.normal_damping[k] = c.normal_damping;
  }
}

namespace {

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
void sphere_sphere_block(const SphereArrays& s, const std::vector<Vec3>& omega, SpherePairs& p,
                         ContactLoads& loads, const LawConstants& law, double dt, const long* pairs,
                         int count) {
  constexpr int B = pair_block;
  alignas(64) double xa[3][B], xb[3][B], va[3][B], vb[3][B], wa[3][B], wb[3][B];
  alignas(64) double ra[B], rb[B], kn[B], gamma[B], spring[3][B];
  alignas(64) double force[3][B], torque_a[3][B], torque_b[3][B];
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
    kn[j] = p.normal_stiffness[k];
    gamma[j] = p.normal_damping[k];
  }
  // vectorised by gcc on its own; under `omp simd` it gave up on the lane arrays.
  for (int j = 0; j < count; ++j) {
    const double d[3] = {xb[0][j] - xa[0][j], xb[1][j] - xa[1][j], xb[2][j] - xa[2][j]};
    const double reach = ra[j] + rb[j];
    const double dist = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double inverse = 1 / dist;
    const double n[3] = {d[0] * inverse, d[1] * inverse, d[2] * inverse};
    const double overlap = reach - dist;
    const double la = ra[j] - 0.5 * overlap;
    double arm_a[3], arm_b[3];  // contact point - x_a, contact point - x_b
    for (int c = 0; c < 3; ++c) {
      arm_a[c] = la * n[c];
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
    const ContactParams params{kn[j], law.tangential_ratio * kn[j], gamma[j], law.grain_friction};
    double f[3], sp[3] = {spring[0][j], spring[1][j], spring[2][j]};
    contact_force_in_place(n, overlap, u, params, dt, sp, f);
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
    for (int c = 0; c < 3; ++c) {
      p.spring[k][c] = spring[c][j];
      on_b.force[c] = force[c][j];
      on_b.torque[c] = torque_b[c][j];
      on_a.force[c] = -force[c][j];  // the gather adds it: a - f is a + (-f) exactly
      on_a.torque[c] = torque_a[c][j];
    }
  }
}

// whether pair k is apart: the test of the law's kernel, in scalars.
inline bool apart(const SphereArrays& s, const SpherePairs& p, long k) {
  const Index a = p.a[k], b = p.b[k];
  const double d[3] = {s.position[b][0] - s.position[a][0], s.position[b][1] - s.position[a][1],
                       s.position[b][2] - s.position[a][2]};
  const double reach = s.radius[a] + s.radius[b];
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

}  // namespace

// each thread takes a contiguous range of pairs and fills blocks with its touching ones: in a
// flow most candidate pairs are apart, and the law's vector loop then runs on full blocks.
void sphere_sphere_forces(State& state, const LawConstants& law, double dt) {
  SpherePairs& p = state.pairs;
  const long m = static_cast<long>(p.size());
#pragma omp parallel
  {
    const long t = omp_get_thread_num(), used = omp_get_num_threads();
    const long begin = m * t / used, end = m * (t + 1) / used;
    // both lists filled without a branch (a pair goes to one, the index is written to both):
    // about half the candidates of a dense heap are apart, a branch on it mispredicts.
    long touching[pair_block], away[pair_block];
    int count = 0, count_away = 0;
    for (long k = begin; k < end; ++k) {
      const bool off = apart(state.spheres, p, k);
      touching[count] = k;
      away[count_away] = k;
      count += !off;
      count_away += off;
      if (count == pair_block) {
        sphere_sphere_block(state.spheres, state.bodies.angular_velocity, p, state.loads, law, dt,
                            touching, count);
        count = 0;
      }
      if (count_away == pair_block) {
        for (int j = 0; j < count_away; ++j) forget(p, state.loads, away[j]);
        count_away = 0;
      }
    }
    for (int j = 0; j < count_away; ++j) forget(p, state.loads, away[j]);
    if (count > 0)
      sphere_sphere_block(state.spheres, state.bodies.angular_velocity, p, state.loads, law, dt,
                          touching, count);
  }
}

namespace {

// the wall pairs of one wall type in `list` (pair indices) through the law; Frame's closest
// point is the only thing that differs between types. a solid (a box) may hold the centre
// itself: the signed distance is then negative, the normal points out of the nearest face and
// the overlap is r + depth.
// `every_pair`: the walls are all of this type (the flume's rectangles), so list[j] is j
// and wall w is frames[w]: the loop then reads neither list, as before there were types.
template <class Frame, bool every_pair = false>
void wall_kernel(State& state, const std::vector<Frame>& frames, const std::vector<Index>& list,
                 const LawConstants& law, double dt) {
  const SphereArrays& s = state.spheres;
  const std::vector<Vec3>& omega = state.bodies.angular_velocity;
  WallPairs& p = state.wall_pairs;
  const std::vector<std::uint32_t>& frame_index = p.frames.index;
  const long m = static_cast<long>(list.size());
#pragma omp parallel for schedule(static)
  for (long j = 0; j < m; ++j) {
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
    p.touching[rank] = !apart;
    if (apart) {
      for (int c = 0; c < 3; ++c) share[c] = 0;
      for (int c = 0; c < 3; ++c) force[c] = spring[c] = torque[c] = 0;
      continue;
    }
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
    const double kn = p.normal_stiffness[k];
    const ContactParams params{kn, law.tangential_ratio * kn, p.normal_damping[k], wall.friction};
    double f[3];
    contact_force_in_place(n, overlap, u, params, dt, spring, f);
    cross(arm, f, torque);
    double* point = p.contact_point[rank].data();
    for (int c = 0; c < 3; ++c) {
      force[c] = share[c] = f[c];
      point[c] = contact[c];
    }
  }
}

// the seam rule for triangle meshes. a sphere on the line where two facets of one mesh meet
// touches both, at the same point of their common edge (or vertex): without this it would be
// pushed twice. per sphere, over its touching pairs with triangles of one mesh, an edge or
// vertex contact is dropped when its closest point lies (within seam_tolerance) on another
// touching facet of the mesh whose contact is a face contact, or is also an edge or vertex
// contact with a lower wall index (so that coincident contacts on a convex edge or a vertex count
// once). a concave corner (two face contacts) keeps both. dropping makes the pair one apart:
// no force, no spring, nothing in its slot.
// cost: only seam spheres (>= 2 candidate facets of one mesh) are looked at, each facet pair a
// closest point; and a sphere that crosses a seam from one facet to the next loses its
// tangential spring there (the contact passes to another pair, which starts a new spring), so
// friction on a mesh is reset at every seam it crosses: a sliding grain hardly notices (its
// spring is at the coulomb limit again within k_t-limited steps), a sticking one slips a little.
void drop_seam_duplicates(State& state) {
  WallPairs& p = state.wall_pairs;
  const WallFrames& frames = p.frames;
  const long spheres = static_cast<long>(p.seam_spheres.size());
  constexpr double tolerance2 = seam_tolerance * seam_tolerance;  // unit: m^2
  struct Facet {
    Index pair;
    const TriangleFrame* frame;
    double point[3];  // unit: m, closest point on the facet
    TriangleRegion region;
    bool drop;
  };
  std::vector<Facet> facets;
#pragma omp parallel for schedule(static) firstprivate(facets)
  for (long q = 0; q < spheres; ++q) {
    const Index i = p.seam_spheres[q];
    const double* x = state.spheres.position[i].data();
    facets.clear();
    for (Index k = p.sphere_begin[i]; k < p.sphere_begin[i + 1]; ++k) {
      if (frames.type[p.wall[k]] != WallType::triangle || !p.touching[p.rank[k]]) continue;
      facets.push_back({k, &frames.triangles[frames.index[p.wall[k]]], {}, {}, false});
    }
    if (facets.size() < 2) continue;
    for (Facet& f : facets) f.region = triangle_closest_point(*f.frame, x, f.point);
    for (Facet& f : facets) {
      if (f.region == TriangleRegion::face) continue;
      for (const Facet& other : facets) {
        if (&other == &f || other.frame->mesh != f.frame->mesh) continue;
        if (other.region == TriangleRegion::boundary && p.wall[other.pair] > p.wall[f.pair])
          continue;
        double on_other[3];
        triangle_closest_point(*other.frame, f.point, on_other);
        double gap2 = 0;  // unit: m^2
        for (int c = 0; c < 3; ++c) gap2 += (on_other[c] - f.point[c]) * (on_other[c] - f.point[c]);
        if (gap2 < tolerance2) {
          f.drop = true;
          break;
        }
      }
    }
    for (const Facet& f : facets) {
      if (!f.drop) continue;
      const Index k = f.pair, rank = p.rank[k];
      p.touching[rank] = 0;
      p.force[rank].setZero();
      p.spring[k].setZero();
      state.loads.slot[p.slot[k]].force.setZero();
      state.loads.slot[p.slot[k]].torque.setZero();
    }
  }
}

}  // namespace

// each type's pairs through its own kernel, then the seam rule over the triangles' pairs.
void sphere_wall_forces(State& state, const LawConstants& law, double dt) {
  WallPairs& p = state.wall_pairs;
  const WallFrames& f = p.frames;
  const auto& by_type = p.by_type;
  const std::vector<Index>& rectangles = by_type[static_cast<int>(WallType::rectangle)];
  if (f.rectangles.size() == f.type.size()) {
    wall_kernel<RectangleFrame, true>(state, f.rectangles, rectangles, law, dt);
    return;
  }
  if (!rectangles.empty()) wall_kernel(state, f.rectangles, rectangles, law, dt);
  if (!by_type[static_cast<int>(WallType::box)].empty())
    wall_kernel(state, f.boxes, by_type[static_cast<int>(WallType::box)], law, dt);
  if (!by_type[static_cast<int>(WallType::triangle)].empty()) {
    wall_kernel(state, f.triangles, by_type[static_cast<int>(WallType::triangle)], law, dt);
    if (!p.seam_spheres.empty()) drop_seam_duplicates(state);
  }
}

}  // namespace talus
