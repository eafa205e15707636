#pragma once
// the flume's rules between keys, with the shared ones (scenario/key_rules.h) where they are
// checked: the sample's porosity, eq. 6's count, the gate, the box under the walls, the
// grains' room, the segments and barriers, the settling time.
#include <vector>

#include "scenario/key_rules.h"

namespace talus::flume {

std::vector<scenario::KeyRule> key_rules();

}  // namespace talus::flume
