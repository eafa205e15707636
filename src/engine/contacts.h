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

// Track (World::set_energy_tracking): each touching pair's dissipated energy over the step
// (J, step_dissipation of contact_law.h) written to `dissipated`, sphere pair k's at [k],
// wall pair k's at [rank[k]]; sized to the pairs by the caller. off: nothing is written, and
// the kernels are those built without it.
template <class Law, bool Track = false>
void sphere_sphere_forces(State& state, const typename Law::Constants& law, double dt,
                          double* dissipated = nullptr);
template <class Law, bool Track = false>
void sphere_wall_forces(State& state, const typename Law::Constants& law, double dt,
                        double* dissipated = nullptr);

// built once, in contacts.cpp, for each law of the list (laws.h).
#define TALUS_LAW_KERNELS(kind, Law)                                                           \
  extern template void set_pair_constants<Law>(State&, const Law::Constants&);                 \
  extern template void sphere_sphere_forces<Law, false>(State&, const Law::Constants&, double, \
                                                        double*);                              \
  extern template void sphere_sphere_forces<Law, true>(State&, const Law::Constants&, double,  \
                                                       double*);                               \
  extern template void sphere_wall_forces<Law, false>(State&, const Law::Constants&, double,   \
                                                      double*);                                \
  extern template void sphere_wall_forces<Law, true>(State&, const Law::Constants&, double,    \
                                                     double*);
TALUS_LAWS(TALUS_LAW_KERNELS)
#undef TALUS_LAW_KERNELS

}  // namespace talus
