#include "engine/sensors.h"

#include "engine/spatial_sort.h"

namespace talus {

void SensorSums::reset(const std::vector<Wall>& walls) {
  bin_load.assign(walls.size(), {});
  for (size_t w = 0; w < walls.size(); ++w) bin_load[w].assign(walls[w].sensor_bins, 0.0);
  wall_force.assign(walls.size(), Vec3::Zero());
  normal.clear();
  for (const Wall& w : walls) normal.push_back(w.normal());
  steps = 0;
}

void accumulate_sensors(const State& state, SensorSums& sums) {
  const WallPairs& p = state.wall_pairs;
  for (size_t r = 0; r < p.size(); ++r) {  // in (sphere id, wall) order, read in sequence
    if (!p.touching[r]) continue;
    const Vec3& force = p.force[r];
    if (force.x() == 0 && force.y() == 0 && force.z() == 0) continue;
    const Index w = p.ranked_wall[r];
    sums.wall_force[w] -= force;
    const int bin = sensor_bin(state.walls[w], p.contact_point[r]);
    if (bin >= 0) sums.bin_load[w][bin] += force.dot(sums.normal[w]);
  }
  ++sums.steps;
}

KineticEnergy kinetic_energy(const State& state) {
  const BodyArrays& b = state.bodies;
  KineticEnergy e;
  for (const Index i : index_by_id(b.id)) {
    e.translational += 0.5 * b.mass[i] * b.velocity[i].squaredNorm();
    e.rotational += 0.5 * b.angular_velocity[i].dot(b.angular_momentum[i]);
  }
  return e;
}

}  // namespace talus
