#pragma once
// stage "gather": pair forces onto spheres, then member spheres onto their bodies (plus
// gravity). each sphere sums its pairs in the order of its partners' ids, each body its
// members in order, so the sums do not depend on threads or on the neighbour-build history.
#include "engine/state.h"

namespace talus {

void gather_sphere_forces(State& state);
void gather_body_forces(State& state, const Vec3& gravity);

}  // namespace talus
