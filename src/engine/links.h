#pragma once
// stage "links": each link's tension from its length by the wire law (wire_law.h), its pull
// added to its bodies' forces (at the centre: no torque), and each anchor's load summed. runs
// after the gather, before the kick; a world without links skips it (one test of a size).
// each body sums its links in link order, each anchor too: the bytes do not depend on threads.
// reads body positions, the links; writes body forces, the links' state, anchor forces.
#include "engine/state.h"
#include "engine/wire_law.h"

namespace talus {

void link_forces(State& state, const WireTable& table);

// the per-body and per-anchor lists of links (LinkArrays' derived part), from the links.
void build_link_incidence(LinkArrays& links, size_t body_count);

// the bodies' storage indices after a spatial sort: body_new[old] (spatial_sort.h).
void remap_link_bodies(LinkArrays& links, const std::vector<Index>& body_new);

struct LinkEnergies {
  double elastic = 0;  // unit: J, stored in the intact wires at the last step's tensions
  double plastic = 0;  // unit: J, dissipated by their plastic stretching (broken ones included)
  double broken = 0;   // unit: J, the elastic energy wires held as they broke
};

// summed in link order.
LinkEnergies link_energies(const State& state, const WireTable& table);

}  // namespace talus
