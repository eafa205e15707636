#pragma once
// a packing to start the flow from instead of placing and settling a sample (sample.packing):
// the grains of a settled_grains.csv, as talus writes it at the end of settling (or another
// code in its columns). what the scenario's grain shape and density make of each diameter must
// weigh what the file says, so that a packing is not read under another grain model.
#include <string>
#include <vector>

#include "engine/vec.h"

namespace talus::flume {

struct PackedGrain {
  long long id = 0;
  double diameter = 0;  // unit: m
  double mass = 0;      // unit: kg, as the file says
  Vec3 position{0, 0, 0};
  Quat orientation = Quat::Identity();  // body (principal) frame -> flume frame
  Vec3 velocity{0, 0, 0};               // unit: m/s
  Vec3 angular_velocity{0, 0, 0};       // unit: rad/s
};

// the file's grains in its row order; a missing file, column or number throws
// scenario::ScenarioError naming sample.packing, the file and the row.
std::vector<PackedGrain> read_packing(const std::string& path);

}  // namespace talus::flume
