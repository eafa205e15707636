#pragma once
// stage "sensors": per step, the load of the grains on each wall's sensor bins (credited whole
// to the bin holding the contact point) and each wall's total force, summed in the order of
// the wall pairs (sphere id, then wall), serially, over arrays the kernel keeps in that order.
// energies on demand.
#include <vector>

#include "engine/state.h"

namespace talus {

struct SensorSums {
  // per wall, per bin: sum over steps of the load along -normal (the grains pushing the wall), N
  std::vector<std::vector<double>> bin_load;
  std::vector<Vec3> wall_force;  // per wall: sum over steps of the grains' force on it, N
  long long steps = 0;           // steps summed since the last reset
  std::vector<Vec3> normal;      // per wall, its unit normal: once, not once a contact

  void reset(const std::vector<Wall>& walls);
};

void accumulate_sensors(const State& state, SensorSums& sums);

struct KineticEnergy {
  double translational = 0;  // unit: J
  double rotational = 0;     // unit: J, 1/2 omega . L
};

// summed in body-id order.
KineticEnergy kinetic_energy(const State& state);

}  // namespace talus
