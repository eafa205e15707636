#pragma once
// stage "refresh neighbours": a uniform cell grid (cell >= largest diameter + skin) and verlet
// lists of sphere pairs and sphere-wall pairs. reads sphere positions and radii, walls;
// writes pairs (carrying tangential springs of pairs that persist) and the build positions.
// cost: linear in the number of spheres; run only when a member moved more than skin/2.
#include "engine/model.h"
#include "engine/state.h"

namespace talus {

// true when any member sphere moved more than skin/2 since the last build (a spinning clump
// moves its members without moving its centre), or a build was requested.
bool neighbours_need_refresh(const State& state, const Model& model);

void refresh_neighbours(State& state, const Model& model);

}  // namespace talus
