#pragma once
// stages "integrate (first half)" and "integrate (second half)": velocity verlet for the
// centre of mass; for the rotation, angular momentum kicks and a free-rotor drift of the
// quaternion, exact for the symmetric tops that all templates are (members on one axis; a
// general template would need a splitting such as NO_SQUISH). the contact law thus sees
// half-step velocities: an error first order in dt in the rebound, which the stepped dashpot
// (restitution.h, contact.dashpot) solves its damping ratio against. a ball (one member at its
// centre, three equal moments) turns about L alone, omega = L / I, its member the body itself.
// numerical damping (settling only) scales each force component by 1 - d sign(f v) in each half
// kick, v the velocity the half starts from; yade's NewtonIntegrator damps the whole kick once,
// by the sign at v + a dt / 2 (docs/verification.md, the wire net: they differ only where a
// velocity reverses within a step).
#include "engine/state.h"

namespace talus {

// kick by dt/2, drift by dt, then place the members and set their velocities.
// reads body forces, torques; writes body pose, velocities, momenta; sphere positions, velocities.
void integrate_first_half(State& state, double dt, double numerical_damping);

// kick by dt/2 with the new forces. reads body forces; writes body velocities, momenta.
void integrate_second_half(State& state, double dt, double numerical_damping);

// the second half of one step and the first half of the next in one pass: the bytes of the
// two calls (the same arithmetic in the same order), each body loaded and stored once.
void integrate_second_and_first_half(State& state, double dt, double numerical_damping);

// member positions and velocities from the body pose (after a pose is set by hand).
void place_members(State& state);

}  // namespace talus
