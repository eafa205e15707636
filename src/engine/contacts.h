#pragma once
// stage "contacts": geometry and law for every candidate pair; each pair writes only its own
// slots (force, spring, and its two shares in ContactLoads), so the kernels run in parallel
// without races.
// reads sphere positions, velocities, body angular velocities; writes pair and wall-pair
// slots and the contact loads.
// the kernels are templates on the law (law.h); contacts.cpp builds them for the laws of
// laws.h, contact_kernels.h holds their bodies for a law of one's own (a test's).
#include "engine/laws.h"
#include "engine/model.h"
#include "engine/state.h"

namespace talus {

// stage "pair constants", after each neighbour build: the law's constants of every candidate
// pair (k_n and gamma_n for the visco-elastic law), which depend only on the two spheres (or
// the sphere and the wall).
template <class Law>
void set_pair_constants(State& state, const typename Law::Constants& law);

template <class Law>
void sphere_sphere_forces(State& state, const typename Law::Constants& law, double dt);
template <class Law>
void sphere_wall_forces(State& state, const typename Law::Constants& law, double dt);

// built once, in contacts.cpp, for each law of the list (laws.h).
#define TALUS_LAW_KERNELS(kind, Law)                                                     \
  extern template void set_pair_constants<Law>(State&, const Law::Constants&);           \
  extern template void sphere_sphere_forces<Law>(State&, const Law::Constants&, double); \
  extern template void sphere_wall_forces<Law>(State&, const Law::Constants&, double);
TALUS_LAWS(TALUS_LAW_KERNELS)
#undef TALUS_LAW_KERNELS

}  // namespace talus
