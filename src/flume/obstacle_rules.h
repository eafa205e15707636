#pragma once
// the rules of [[flume.obstacles]]: each entry whole (three numbers where three are due, a
// unique name), its stl readable and closed, each obstacle on the base between the sides and
// clear of the sample box behind the gate. a rule reads the stl files it checks.
#include <vector>

#include "scenario/key_rules.h"

namespace talus::flume {

std::vector<scenario::KeyRule> obstacle_rules();

}  // namespace talus::flume
