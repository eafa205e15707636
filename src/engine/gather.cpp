#include "engine/gather.h"

namespace talus {

void gather_sphere_forces(State& state) {
  SphereArrays& s = state.spheres;
  const SpherePairs& p = state.pairs;
  const WallPairs& w = state.wall_pairs;
  const long n = static_cast<long>(s.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    // partners with smaller ids (this sphere is b), then larger ones (it is a).
    for (Index k = p.incoming_begin[i]; k < p.incoming_begin[i + 1]; ++k) {
      const Index pair = p.incoming[k];
      force += p.force[pair];
      torque += p.torque_b[pair];
    }
    for (Index pair = p.outgoing_begin[i]; pair < p.outgoing_begin[i + 1]; ++pair) {
      force -= p.force[pair];
      torque += p.torque_a[pair];
    }
    for (Index pair = w.sphere_begin[i]; pair < w.sphere_begin[i + 1]; ++pair) {
      force += w.force[pair];
      torque += w.torque[pair];
    }
    s.force[i] = force;
    s.torque[i] = torque;
  }
}

void gather_body_forces(State& state, const Vec3& gravity) {
  BodyArrays& b = state.bodies;
  const SphereArrays& s = state.spheres;
  const long n = static_cast<long>(b.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    Vec3 force = b.mass[i] * gravity, torque = Vec3::Zero();
    const Index end = b.first_sphere[i] + b.sphere_count[i];
    for (Index k = b.first_sphere[i]; k < end; ++k) {
      force += s.force[k];
      torque += s.torque[k] + (s.position[k] - b.position[i]).cross(s.force[k]);
    }
    b.force[i] = force;
    b.torque[i] = torque;
  }
}

}  // namespace talus
