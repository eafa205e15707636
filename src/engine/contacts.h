#pragma once
// stage "contacts": geometry and law for every candidate pair; each pair writes only its own
// slots (force, spring, and its two shares in ContactLoads), so the kernels run in parallel
// without races.
// reads sphere positions, velocities, body angular velocities; writes pair and wall-pair
// slots and the contact loads.
#include "engine/model.h"
#include "engine/state.h"

namespace talus {

// per-run constants of the law, derived once from the model.
struct LawConstants {
  double damping_ratio;     // zeta solved from the restitution (clamped law)
  double tangential_ratio;  // k_t / k_n
  double grain_friction;    // tan(phi_grain)
  double grain_modulus;     // unit: Pa
};

LawConstants law_constants(const Model& model);

// stage "pair constants", after each neighbour build: k_n and gamma_n of every candidate pair,
// which depend only on the two spheres (or the sphere and the wall).
void set_pair_constants(State& state, const LawConstants& law);

void sphere_sphere_forces(State& state, const LawConstants& law, double dt);
void sphere_wall_forces(State& state, const LawConstants& law, double dt);

}  // namespace talus
