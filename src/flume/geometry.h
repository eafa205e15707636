#pragma once
// the flume of DESIGN 2 as engine walls, sensors and model: base, two sides, back wall, the end
// wall with its sensor segments, the barriers upstream of it and, while settling, the gate; one
// plane per physical wall.
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/sensors.h"
#include "engine/wall.h"
#include "flume/spec.h"

namespace talus::flume {

// wall order is kept across phases so that springs carry over: the flume's own five, then the
// barriers by x, then the obstacles' walls (obstacles.h), then (while settling) the gate, last.
enum FlumeWall { base_wall, near_side_wall, far_side_wall, back_wall, end_wall, first_barrier };

// a barrier across the flume: one of flume.barriers, or the end wall (every flume's last).
struct Barrier {
  std::string name;                     // "barrier1", ... by x; "end"
  Index wall = 0;                       // its index among the walls
  double x = 0;                         // m, its foot on the base
  double height = 0;                    // m, its top above the base
  double inclination_deg = 90;          // degree, its face against the downslope base
  int segments = 0;                     // sensor segments from the foot, 1 = lowest
  double segment_length = 0;            // m, along the face
  std::vector<double> segment_heights;  // m, each segment's centroid from the foot, along the face
};

// the barriers in downslope order, the end wall last; sensor i is barrier i's.
std::vector<Barrier> barriers(const scenario::ScenarioSpec& spec);

// the walls during the flow: all of the flume's own height.
std::vector<Wall> flow_walls(const scenario::ScenarioSpec& spec);

// while settling: the back wall, the sides and the gate reach up to holding_height (m) to hold
// the placement cloud; the end wall and the barriers keep their heights.
std::vector<Wall> settling_walls(const scenario::ScenarioSpec& spec, double holding_height);

// one sensor per barrier (segments along its face, total force, moment about its foot line),
// in barriers() order; the walls are those of flow_walls or settling_walls.
std::vector<Sensor> barrier_sensors(const scenario::ScenarioSpec& spec,
                                    const std::vector<Wall>& walls);

// g = 9.81 (sin a, 0, -cos a) m/s^2
Vec3 flume_gravity(const scenario::ScenarioSpec& spec);

// unit: m. more than a grain (20 mm at most): the settling walls reach this far above the
// placement cloud or the packing, and contacts are sought this far beyond the flume's walls,
// so that no grain touches a wall's top edge and none near a wall leaves the contact region.
constexpr double wall_margin_m = 0.05;

// the model's shapes: the grains', and a net's nodes' where the flume has a net.
constexpr Index grain_shape = 0, node_shape = 1;

// the engine model: gravity, grain material, contact law, the grain shape (index 0), skin; a
// net's node shape (1) and wires (net.h) where it has one.
Model flume_model(const scenario::ScenarioSpec& spec);

}  // namespace talus::flume
