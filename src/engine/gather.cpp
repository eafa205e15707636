#include "engine/gather.h"

#include <algorithm>
#include <numeric>

#include "engine/spatial_sort.h"

namespace talus {
namespace {

inline void add(double sum[3], const Vec3& x) {
  for (int c = 0; c < 3; ++c) sum[c] += x[c];
}

// sphere k's slots in order: partners with smaller ids (this sphere is b), then larger ones (it
// is a), then walls.
inline void sum_slots(const ContactLoads& loads, Index k, double force[3], double torque[3]) {
  for (Index q = loads.begin[k]; q < loads.begin[k + 1]; ++q) {
    add(force, loads.slot[q].force);
    add(torque, loads.slot[q].torque);
  }
}

// pairs from..to of `list` by the stable id of their other sphere: the gather's order. after a
// spatial sort, storage order and id order differ.
void sort_by_partner_id(std::vector<Index>& list, size_t from, size_t to,
                        const std::vector<Index>& partner, const std::vector<Index>& id) {
  std::sort(list.begin() + from, list.begin() + to,
            [&](Index x, Index y) { return id[partner[x]] < id[partner[y]]; });
}

}  // namespace

void assign_load_slots(State& state) {
  const Index n = static_cast<Index>(state.spheres.size());
  const std::vector<Index>& id = state.spheres.id;
  SpherePairs& p = state.pairs;
  WallPairs& w = state.wall_pairs;
  ContactLoads& loads = state.loads;
  loads.begin.assign(n + 1, 0);
  for (Index s = 0; s < n; ++s) {
    loads.begin[s + 1] = loads.begin[s] + (p.incoming_begin[s + 1] - p.incoming_begin[s]) +
                         (p.outgoing_begin[s + 1] - p.outgoing_begin[s]) +
                         (w.sphere_begin[s + 1] - w.sphere_begin[s]);
  }
  p.slot_a.resize(p.size());
  p.slot_b.resize(p.size());
  w.slot.resize(w.size());
  // each sphere's slots and lists are its own: spheres in parallel.
  std::vector<Index> outgoing;
#pragma omp parallel for schedule(static) firstprivate(outgoing)
  for (Index s = 0; s < n; ++s) {
    Index next = loads.begin[s];
    sort_by_partner_id(p.incoming, p.incoming_begin[s], p.incoming_begin[s + 1], p.a, id);
    for (Index q = p.incoming_begin[s]; q < p.incoming_begin[s + 1]; ++q)
      p.slot_b[p.incoming[q]] = next++;
    outgoing.resize(p.outgoing_begin[s + 1] - p.outgoing_begin[s]);
    std::iota(outgoing.begin(), outgoing.end(), p.outgoing_begin[s]);
    sort_by_partner_id(outgoing, 0, outgoing.size(), p.b, id);
    for (Index k : outgoing) p.slot_a[k] = next++;
    for (Index k = w.sphere_begin[s]; k < w.sphere_begin[s + 1]; ++k) w.slot[k] = next++;
  }
  // the sensors' order, (sphere id, wall): spheres by id, each one's pairs already by wall.
  // ids are a permutation of the storage indices, so no sort.
  w.rank.resize(w.size());
  w.ranked_wall.resize(w.size());
  Index r = 0;
  for (const Index s : index_by_id(id)) {
    for (Index k = w.sphere_begin[s]; k < w.sphere_begin[s + 1]; ++k, ++r) {
      w.rank[k] = r;
      w.ranked_wall[r] = w.wall[k];
    }
  }
  // a pair that carries a spring from the last build counts as touching until the wall kernel
  // sees it: one apart just after the build must still lose its spring. every other pair's
  // force and slot are zero (the kernel skips the stores of a pair apart twice running).
  w.touching.assign(w.size(), 0);
  for (size_t k = 0; k < w.size(); ++k) w.touching[w.rank[k]] = w.spring[k] != Vec3::Zero();
  // zeros for every slot (a pair apart stores none), in parallel: 2.7 mb in the paper test.
  loads.slot.resize(loads.begin[n]);
  Load* slot = loads.slot.data();
  const long slots = static_cast<long>(loads.slot.size());
#pragma omp parallel for schedule(static)
  for (long q = 0; q < slots; ++q) slot[q] = Load{Vec3::Zero(), Vec3::Zero()};
}

// one pass: the member sums go to the body from registers, and one parallel region less a
// step. every read is in sequence: the kernels stored the shares in the gather's order. the
// bodies' ranges follow the threads' times (thread_split.h).
void gather_forces(State& state, const Vec3& gravity) {
  BodyArrays& b = state.bodies;
  SphereArrays& s = state.spheres;
  const ContactLoads& loads = state.loads;
  const long n = static_cast<long>(b.size());
  split_for(state.splits.gather, n, [&](long from, long to) {
    for (long i = from; i < to; ++i) {
      const double* centre = b.position[i].data();
      double body_force[3], body_torque[3] = {0, 0, 0};
      for (int c = 0; c < 3; ++c) body_force[c] = b.mass[i] * gravity[c];
      const Index end = b.first_sphere[i] + b.sphere_count[i];
      for (Index k = b.first_sphere[i]; k < end; ++k) {
        double force[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
        sum_slots(loads, k, force, torque);
        const double* x = s.position[k].data();
        const double arm[3] = {x[0] - centre[0], x[1] - centre[1], x[2] - centre[2]};
        const double moment[3] = {arm[1] * force[2] - arm[2] * force[1],
                                  arm[2] * force[0] - arm[0] * force[2],
                                  arm[0] * force[1] - arm[1] * force[0]};
        for (int c = 0; c < 3; ++c) {
          body_force[c] += force[c];
          body_torque[c] += torque[c] + moment[c];
        }
      }
      for (int c = 0; c < 3; ++c) {
        b.force[i][c] = body_force[c];
        b.torque[i][c] = body_torque[c];
      }
    }
  });
}

Load sphere_load(const State& state, Index k) {
  double force[3] = {0, 0, 0}, torque[3] = {0, 0, 0};
  sum_slots(state.loads, k, force, torque);
  return {Vec3(force[0], force[1], force[2]), Vec3(torque[0], torque[1], torque[2])};
}

}  // namespace talus
