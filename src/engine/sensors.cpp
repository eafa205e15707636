#include "engine/sensors.h"

#include "engine/spatial_sort.h"

namespace talus {

void SensorSums::reset(const std::vector<Wall>& walls) {
  bin_load.assign(walls.size(), {});
  for (size_t w = 0; w < walls.size(); ++w) bin_load[w].assign(walls[w].sensor_bins, 0.0);
  wall_force.assign(walls.size(), Vec3::Zero());
  steps = 0;
}

void accumulate_sensors(const State& state, SensorSums& sums) {
  const WallPairs& p = state.wall_pairs;
  for (const Index k : p.by_id) {
    if (!p.touching[k]) continue;  // a byte: the walk in id order is scattered
    const Vec3& force = p.force[k];
    if (force.x() == 0 && force.y() == 0 && force.z() == 0) continue;
    const Wall& wall = state.walls[p.wall[k]];
    sums.wall_force[p.wall[k]] -= force;
    const int bin = sensor_bin(wall, p.contact_point[k]);
    if (bin >= 0) sums.bin_load[p.wall[k]][bin] += force.dot(wall.normal());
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
