#pragma once
// stage "refresh neighbours": a uniform cell grid (cell >= largest diameter + skin) and verlet
// lists of sphere pairs and sphere-wall pairs. reads sphere positions and radii, walls;
// writes pairs (carrying tangential springs of pairs that persist) and the build positions.
// cost: linear in the number of spheres; run only when a pair left out could touch (below).
#include "engine/model.h"
#include "engine/state.h"

namespace talus {

// true when a build was requested, or when, since the last build, a member sphere (a spinning
// clump moves its members without moving its centre) moved more than the skin (a wall may be
// reached) or two may have closed a gap of the skin: some moved more than skin/2 about the
// middle of all the displacements (a drift shared by all closes no gap).
// measures the displacements about state.drift_centre and sets it (speed only).
bool neighbours_need_refresh(State& state, const Model& model);

void refresh_neighbours(State& state, const Model& model);

}  // namespace talus
