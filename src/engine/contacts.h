#pragma once
// stage "contacts": geometry and law for every candidate pair; each pair writes only its own
// slots (force, spring, and its two shares in ContactLoads), so the kernels run in parallel
// without races.
// reads sphere positions, velocities, body angular velocities; writes pair and wall-pair
// slots and the contact loads.
// the kernels are templates on the law (law.h); contacts.cpp builds them for the laws of
// ContactLawKind, contact_kernels.h holds their bodies for a law of one's own (a test's).
#include <stdexcept>

#include "engine/law.h"
#include "engine/model.h"
#include "engine/state.h"
#include "engine/viscoelastic_law.h"

namespace talus {

// the damping table is solved here (some ms for contact.dashpot = "stepped"): once a world.
// the law's dt is the world's (World::set_time_step sets it).
LawConstants law_constants(const Model& model);

// stage "pair constants", after each neighbour build: the law's constants of every candidate
// pair (k_n and gamma_n for the visco-elastic law), which depend only on the two spheres (or
// the sphere and the wall).
template <class Law>
void set_pair_constants(State& state, const LawConstants& law);

template <class Law>
void sphere_sphere_forces(State& state, const LawConstants& law, double dt);
template <class Law>
void sphere_wall_forces(State& state, const LawConstants& law, double dt);

extern template void set_pair_constants<ViscoElasticLaw>(State&, const LawConstants&);
extern template void sphere_sphere_forces<ViscoElasticLaw>(State&, const LawConstants&, double);
extern template void sphere_wall_forces<ViscoElasticLaw>(State&, const LawConstants&, double);

// calls f(Law{}) with the law of `kind`: the one switch over laws, once a step
// (World::compute_forces), not once a pair.
template <class F>
decltype(auto) with_law(ContactLawKind kind, F&& f) {
  switch (kind) {
    case ContactLawKind::visco_elastic:
      return f(ViscoElasticLaw{});
  }
  throw std::logic_error("unknown contact law");
}

}  // namespace talus
