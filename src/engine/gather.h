#pragma once
// stage "gather": pair forces onto spheres and member spheres onto their bodies (plus
// gravity), in one pass over bodies. each sphere sums its pairs in the order of its partners'
// ids, each body its members in order, so the sums do not depend on threads or on the
// neighbour-build history.
// reads the contact loads (ContactLoads); writes sphere and body forces and torques.
#include "engine/state.h"

namespace talus {

void gather_forces(State& state, const Vec3& gravity);

}  // namespace talus
