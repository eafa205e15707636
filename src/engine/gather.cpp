#include "engine/gather.h"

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

}  // namespace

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
