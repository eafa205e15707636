#include "engine/links.h"

#include <cmath>

namespace talus {
namespace {

// below this many links (or linked bodies) a pass runs on one thread: waking the team costs
// a few microseconds, the arithmetic of some thousands of links. the bytes are the same
// either way: each link's arithmetic is its own and each body sums in link order.
constexpr long parallel_from = 4096;

}  // namespace

void build_link_incidence(LinkArrays& l, size_t body_count) {
  const size_t m = l.size(), anchors = l.anchor_position.size();
  // counts per body and anchor, then the entries in link order (a counting sort, stable).
  std::vector<Index> body_count_of(body_count + 1, 0), anchor_count(anchors + 1, 0);
  for (size_t k = 0; k < m; ++k) {
    ++body_count_of[l.a[k] + 1];
    if (l.to_anchor[k])
      ++anchor_count[l.b[k] + 1];
    else
      ++body_count_of[l.b[k] + 1];
  }
  std::vector<Index> start(body_count + 1, 0);
  for (size_t i = 0; i < body_count; ++i) start[i + 1] = start[i] + body_count_of[i + 1];
  l.linked_body.clear();
  l.body_begin.assign(1, 0);
  for (size_t i = 0; i < body_count; ++i) {
    if (body_count_of[i + 1] == 0) continue;
    l.linked_body.push_back(static_cast<Index>(i));
    l.body_begin.push_back(start[i + 1]);
  }
  l.body_entry.assign(start[body_count], 0);
  l.body_sign.assign(start[body_count], 0);
  l.anchor_begin.assign(anchors + 1, 0);
  for (size_t j = 0; j < anchors; ++j)
    l.anchor_begin[j + 1] = l.anchor_begin[j] + anchor_count[j + 1];
  l.anchor_entry.assign(l.anchor_begin[anchors], 0);
  std::vector<Index> next_body(start.begin(), start.end() - 1);
  std::vector<Index> next_anchor(l.anchor_begin.begin(), l.anchor_begin.end() - 1);
  for (size_t k = 0; k < m; ++k) {
    const Index q = next_body[l.a[k]]++;
    l.body_entry[q] = static_cast<Index>(k);
    l.body_sign[q] = 1;
    if (l.to_anchor[k]) {
      l.anchor_entry[next_anchor[l.b[k]]++] = static_cast<Index>(k);
    } else {
      const Index r = next_body[l.b[k]]++;
      l.body_entry[r] = static_cast<Index>(k);
      l.body_sign[r] = -1;
    }
  }
  l.pull.assign(m, Vec3::Zero());
  l.released.assign(m, 0);
  l.anchor_force.resize(anchors, Vec3::Zero());
  l.incidence_stale = false;
}

void remap_link_bodies(LinkArrays& l, const std::vector<Index>& body_new) {
  for (size_t k = 0; k < l.size(); ++k) {
    l.a[k] = body_new[l.a[k]];
    if (!l.to_anchor[k]) l.b[k] = body_new[l.b[k]];
  }
  l.incidence_stale = true;
}

void link_forces(State& state, const WireTable& table) {
  LinkArrays& l = state.links;
  BodyArrays& bodies = state.bodies;
  if (l.incidence_stale) build_link_incidence(l, bodies.size());
  const long m = static_cast<long>(l.size());
  // every array by raw pointer: a store of a double may alias a vector's own pointers, which
  // would then be loaded again for each link.
  const Vec3* position = bodies.position.data();
  const Vec3* anchor = l.anchor_position.data();
  const Index *end_a = l.a.data(), *end_b = l.b.data(), *wire = l.wire.data();
  const std::uint8_t* to_anchor = l.to_anchor.data();
  const double *rest_length = l.rest_length.data(), *force_area = l.force_area.data();
  double *plastic = l.plastic_strain.data(), *largest = l.largest_strain.data();
  double *tension = l.tension.data(), *released = l.released.data();
  std::uint8_t* broken = l.broken.data();
  Vec3* pull = l.pull.data();
  const WireTableView view(table);
  int breaks = 0;
  // one link's arithmetic is its own; selects, no branches (the wire law's too).
#pragma omp parallel for schedule(static) reduction(+ : breaks) if (m >= parallel_from)
  for (long k = 0; k < m; ++k) {
    const Vec3* other = to_anchor[k] ? anchor : position;
    const double* xa = position[end_a[k]].data();
    const double* xb = other[end_b[k]].data();
    const double d[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);  // unit: m
    const double rest = rest_length[k], area = force_area[k];
    const bool was_broken = broken[k] != 0;
    WireState s{plastic[k], largest[k], was_broken};
    const int curve = static_cast<int>(wire[k]);
    const double t = wire_step(view, curve, area, (length - rest) / rest, s);
    const bool broke = s.broken & !was_broken;
    breaks += broke;
    // the wire's elastic energy at its last tension goes with it: t^2 / (2 k_0).
    const double before = tension[k];
    released[k] = broke ? 0.5 * before * before * rest / (area * view.modulus[curve]) : 0.0;
    plastic[k] = s.plastic_strain;
    largest[k] = s.largest_strain;
    broken[k] = s.broken;
    tension[k] = t;
    const double scale = length > 0 ? t / length : 0.0;  // unit: N/m
    double* p = pull[k].data();
    p[0] = scale * d[0], p[1] = scale * d[1], p[2] = scale * d[2];
  }
  if (breaks > 0) {
    for (long k = 0; k < m; ++k) l.broken_energy += l.released[k];
  }
  const long linked = static_cast<long>(l.linked_body.size());
#pragma omp parallel for schedule(static) if (linked >= parallel_from)
  for (long i = 0; i < linked; ++i) {
    double f[3] = {0, 0, 0};
    for (Index q = l.body_begin[i]; q < l.body_begin[i + 1]; ++q) {
      const double sign = l.body_sign[q];
      const Vec3& p = l.pull[l.body_entry[q]];
      for (int c = 0; c < 3; ++c) f[c] += sign * p[c];
    }
    double* force = bodies.force[l.linked_body[i]].data();
    for (int c = 0; c < 3; ++c) force[c] += f[c];
  }
  const long anchors = static_cast<long>(l.anchor_position.size());
  for (long j = 0; j < anchors; ++j) {
    double f[3] = {0, 0, 0};
    for (Index q = l.anchor_begin[j]; q < l.anchor_begin[j + 1]; ++q) {
      const Vec3& p = l.pull[l.anchor_entry[q]];
      for (int c = 0; c < 3; ++c) f[c] -= p[c];
    }
    l.anchor_force[j] = Vec3(f[0], f[1], f[2]);
  }
}

LinkEnergies link_energies(const State& state, const WireTable& table) {
  const LinkArrays& l = state.links;
  LinkEnergies e;
  for (size_t k = 0; k < l.size(); ++k) {
    const int curve = static_cast<int>(l.wire[k]);
    if (!l.broken[k])
      e.elastic +=
          wire_elastic_energy(table, curve, l.force_area[k], l.rest_length[k], l.tension[k]);
    e.plastic +=
        wire_plastic_work(table, curve, l.force_area[k], l.rest_length[k], l.largest_strain[k]);
  }
  e.broken = l.broken_energy;
  return e;
}

}  // namespace talus
