#pragma once
// the flume of DESIGN 2 as engine walls and model: base, two sides, back wall, the end wall
// with its sensor segments and, while settling, the gate; one plane per physical wall.
#include <vector>

#include "engine/model.h"
#include "engine/wall.h"
#include "scenario/spec.h"

namespace talus::scenario {

// wall order is kept across phases so that springs carry over (the gate is last).
enum FlumeWall { base_wall, near_side_wall, far_side_wall, back_wall, end_wall, gate_wall };

// the walls during the flow: all of the flume's own height.
std::vector<Wall> flow_walls(const ScenarioSpec& spec);

// while settling: the back wall, the sides and the gate reach up to holding_height (m) to hold
// the placement cloud; the end wall keeps its height.
std::vector<Wall> settling_walls(const ScenarioSpec& spec, double holding_height);

// g = 9.81 (sin a, 0, -cos a) m/s^2
Vec3 flume_gravity(const ScenarioSpec& spec);

// the engine model: gravity, grain material, contact law, the grain shape (index 0), skin.
Model flume_model(const ScenarioSpec& spec);

// segment centroid heights above the base, m (for the bending moment).
std::vector<double> segment_heights(const ScenarioSpec& spec);

}  // namespace talus::scenario
