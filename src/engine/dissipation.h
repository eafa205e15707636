#pragma once
// the energy the contacts dissipated over a step (World::set_energy_tracking): the kernels
// built with Track write each touching pair's (step_dissipation, contact_law.h) to a slot of
// its own, and this sums them in one fixed order, the sphere pairs by index then the wall
// pairs by rank, so the sum is the same bytes for any thread count. a pair apart, or dropped
// by the seam rule, counts nothing: its slot is stale and is skipped by its touching flag.
// cost: one pass over the pairs a step, only while tracking.
#include <vector>

#include "engine/state.h"

namespace talus {

// unit: J; losses: sphere pair k's at [k], wall pair of rank r's at [pairs + r].
double summed_dissipation(const State& state, const std::vector<double>& losses);

}  // namespace talus
