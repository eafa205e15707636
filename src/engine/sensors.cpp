#include "engine/sensors.h"

#include <stdexcept>

#include "engine/spatial_sort.h"

namespace talus {

Sensor rectangle_sensor(std::string name, Index wall_index, const Wall& wall, int bins,
                        double bin_size) {
  Sensor s;
  s.name = std::move(name);
  s.walls = {wall_index};
  s.normal = wall.normal();
  s.origin = wall.origin;
  s.axis = wall.edge_v.normalized();
  s.bins = bins;
  s.bin_size = bin_size;
  s.moment_point = wall.origin;
  s.moment_axis = wall.edge_u.normalized();
  return s;
}

int sensor_bin(const Sensor& sensor, const Vec3& contact_point) {
  if (sensor.bins == 0) return -1;
  const double along = (contact_point - sensor.origin).dot(sensor.axis);
  if (along < 0) return -1;
  const int bin = static_cast<int>(along / sensor.bin_size);
  return bin < sensor.bins ? bin : -1;
}

void SensorSums::configure(size_t wall_count, std::vector<Sensor> new_sensors) {
  sensors = std::move(new_sensors);
  of_wall.assign(wall_count, {});
  for (size_t s = 0; s < sensors.size(); ++s)
    for (const Index w : sensors[s].walls) of_wall.at(w).push_back(static_cast<Index>(s));
  wall_force.assign(wall_count, Vec3::Zero());
  reset();
}

void SensorSums::reset() {
  reading.assign(sensors.size(), {});
  for (size_t s = 0; s < sensors.size(); ++s) reading[s].bin_load.assign(sensors[s].bins, 0.0);
  wall_force.assign(wall_force.size(), Vec3::Zero());
  steps = 0;
}

void accumulate_sensors(const State& state, SensorSums& sums) {
  const WallPairs& p = state.wall_pairs;
  for (size_t r = 0; r < p.size(); ++r) {  // in (sphere id, wall) order, read in sequence
    if (!p.touching[r]) continue;
    const Vec3& force = p.force[r];  // on the grain
    if (force.x() == 0 && force.y() == 0 && force.z() == 0) continue;
    const Index w = p.ranked_wall[r];
    sums.wall_force[w] -= force;
    for (const Index s : sums.of_wall[w]) {
      const Sensor& sensor = sums.sensors[s];
      SensorReading& reading = sums.reading[s];
      const Vec3& point = p.contact_point[r];
      reading.force -= force;
      reading.moment -= (point - sensor.moment_point).cross(force).dot(sensor.moment_axis);
      const int bin = sensor_bin(sensor, point);
      if (bin >= 0) reading.bin_load[bin] += force.dot(sensor.normal);
    }
  }
  ++sums.steps;
}

namespace {

template <class Keep>
KineticEnergy kinetic_energy_of(const State& state, Keep keep) {
  const BodyArrays& b = state.bodies;
  KineticEnergy e;
  for (const Index i : index_by_id(b.id)) {
    if (!keep(i)) continue;
    e.translational += 0.5 * b.mass[i] * b.velocity[i].squaredNorm();
    e.rotational += 0.5 * b.angular_velocity[i].dot(b.angular_momentum[i]);
  }
  return e;
}

}  // namespace

KineticEnergy kinetic_energy(const State& state) {
  return kinetic_energy_of(state, [](Index) { return true; });
}

KineticEnergy kinetic_energy(const State& state, Index shape) {
  return kinetic_energy_of(state, [&](Index i) { return state.bodies.shape[i] == shape; });
}

}  // namespace talus
