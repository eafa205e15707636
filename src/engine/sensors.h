#pragma once
// stage "sensors": per step, what each sensor reads of the grains' load on the walls it is
// attached to, and each wall's total force, summed in the order of the wall pairs (sphere id,
// then wall), serially, over arrays the contact kernel keeps in that order. a sensor is its
// own object, apart from the walls: one wall can carry several, one sensor can span several
// walls (a barrier built of patches). energies on demand.
#include <string>
#include <vector>

#include "engine/state.h"

namespace talus {

// a force sensor on a set of walls. a contact's load is credited whole to the bin holding its
// contact point (bins of bin_size along `axis` from `origin`); points outside every bin count
// in the totals only.
struct Sensor {
  std::string name;
  std::vector<Index> walls;    // indices into State::walls
  Vec3 normal{1, 0, 0};        // unit, from the walls towards the grains: the load read is the
                               // grains' push along -normal, i.e. (force on a grain) . normal
  Vec3 origin{0, 0, 0};        // unit: m, where bin 0 starts
  Vec3 axis{0, 0, 1};          // unit vector the bins run along
  double bin_size = 0;         // unit: m
  int bins = 0;                // 0: totals only
  Vec3 moment_point{0, 0, 0};  // unit: m, a point of the line the moment is taken about
  Vec3 moment_axis{0, 1, 0};   // unit vector along that line
};

// a rectangle wall's sensor: bins of bin_size along its edge_v from its origin, the load
// along its normal, the moment about its edge_u through the origin (a barrier's foot line).
Sensor rectangle_sensor(std::string name, Index wall_index, const Wall& wall, int bins,
                        double bin_size);

// the bin of a sensor that a contact point falls in, or -1 when outside every bin.
int sensor_bin(const Sensor& sensor, const Vec3& contact_point);

// what a sensor read since the last reset, summed over steps.
struct SensorReading {
  std::vector<double> bin_load;  // unit: N, per bin: sum over steps of the load along -normal
  Vec3 force{0, 0, 0};           // unit: N, the grains' force on the walls, summed over steps
  double moment = 0;  // unit: N m, the grains' moment about the sensor's line, summed over steps
};

struct SensorSums {
  std::vector<Sensor> sensors;
  std::vector<SensorReading> reading;  // per sensor
  std::vector<Vec3> wall_force;        // per wall: sum over steps of the grains' force on it, N
  long long steps = 0;                 // steps summed since the last reset
  std::vector<std::vector<Index>> of_wall;  // per wall: the sensors attached to it

  // new walls and sensors (a sensor naming a wall that does not exist: std::out_of_range).
  void configure(size_t wall_count, std::vector<Sensor> new_sensors);
  void reset();  // zero sums, same walls and sensors
};

void accumulate_sensors(const State& state, SensorSums& sums);

struct KineticEnergy {
  double translational = 0;  // unit: J
  double rotational = 0;     // unit: J, 1/2 omega . L
};

// summed in body-id order.
KineticEnergy kinetic_energy(const State& state);
// the same over the bodies of one shape (a flume's grains beside a net's nodes).
KineticEnergy kinetic_energy(const State& state, Index shape);

}  // namespace talus
