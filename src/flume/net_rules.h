#pragma once
// the rules of [[flume.nets]]: one net, named, its foot set; its face between the gate and the
// end wall and no higher than the flume; its wire curve one the law can run; its mesh able to
// be fitted (3 rows or more on the face, nodes smaller than the mesh).
#include <vector>

#include "scenario/key_rules.h"

namespace talus::flume {

std::vector<scenario::KeyRule> net_rules();

}  // namespace talus::flume
