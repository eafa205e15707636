#pragma once
// the settled sample as plain text, for another code to start from the same grains (every
// number to 17 digits: it reads back to the same double): one row a grain in id order, and one
// a member sphere.
// settled_grains.csv is what sample.packing reads back (packing.h).
#include <string>

#include "engine/state.h"

namespace talus::flume {

// id, diameter, mass, principal inertia, position, orientation, velocity, angular velocity.
std::string settled_grains_csv(const State& s);

// id, its grain's id, radius, position.
std::string settled_spheres_csv(const State& s);

}  // namespace talus::flume
