#pragma once
// stage "gather": pair forces onto spheres and member spheres onto their bodies (plus
// gravity), in one pass over bodies. each sphere sums its pairs in the order of its partners'
// ids, each body its members in order, so the sums do not depend on threads or on the
// neighbour-build history.
// reads the contact loads (ContactLoads); writes body forces and torques.
#include "engine/state.h"

namespace talus {

void gather_forces(State& state, const Vec3& gravity);

// part of each neighbour build: every sphere's slots in ContactLoads, in the gather's order
// (pairs where it is b, then where it is a, then walls, each by the partner's id), the
// sensors' order of the wall pairs, and every slot zeroed (a pair apart stores none).
void assign_load_slots(State& state);

// sphere k's contact force and torque (about its centre) from the last contact pass: its slots
// summed in the gather's order, the bits the gather adds to its body. for outputs and tests:
// the step keeps no per-sphere sums (storing them took a fifth of the gather).
Load sphere_load(const State& state, Index k);

}  // namespace talus
