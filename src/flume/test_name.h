#pragma once
// a test's name from its resolved L, H and slope, in the ASCII form of DESIGN 2: "L44-H15-a40"
// (L and H in whole cm, the slope in whole degrees); with barriers upstream of the end wall
// "L44-H15-a40-with-2-barriers".
#include <string>

#include "flume/spec.h"

namespace talus::flume {

std::string test_name(const scenario::ScenarioSpec& spec);

}  // namespace talus::flume
