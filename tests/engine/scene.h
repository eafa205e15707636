#pragma once
// tiny inline scenes for the engine tests.
#include <cmath>
#include <numbers>

#include "engine/world.h"

namespace talus::testing {

inline Model test_model(double restitution = 0.3, DampingMass damping = DampingMass::body) {
  Model m;
  m.gravity = Vec3::Zero();
  m.contact.restitution = restitution;
  m.contact.damping_mass = damping;
  // the engine's tests measure the law as it is written, the plain dashpot; the stepped one
  // has tests of its own (restitution_test, contact_cases_test).
  m.contact.dashpot = DashpotStep::continuous;
  m.shapes = {sphere_template(), dyad_template()};
  return m;
}
constexpr Index sphere_shape = 0, dyad_shape = 1;

// a floor z = 0 spanning [-half, half]^2.
inline Wall floor_wall(double half = 1.0, double friction_deg = 21, double modulus = 1e9) {
  Wall w;
  w.name = "floor";
  w.origin = Vec3(-half, -half, 0);
  w.edge_u = Vec3(2 * half, 0, 0);
  w.edge_v = Vec3(0, 2 * half, 0);
  w.material = {modulus, friction_deg};
  return w;
}

// an end wall x = at, facing -x, half a metre high over y in [-half, half], as the flume's.
inline Wall end_wall(double at, double half = 0.5, double friction_deg = 25, double modulus = 1e9) {
  Wall w;
  w.name = "end";
  w.origin = Vec3(at, -half, 0);
  w.edge_u = Vec3(0, 0, 0.5);
  w.edge_v = Vec3(0, 2 * half, 0);
  w.material = {modulus, friction_deg};
  return w;
}

// a rectangle wall from a corner and two edges (normal u x v), of modulus 1e9 Pa.
inline Wall rectangle_wall(Vec3 origin, Vec3 u, Vec3 v, double friction_deg) {
  Wall w;
  w.origin = origin;
  w.edge_u = u;
  w.edge_v = v;
  w.material = {1e9, friction_deg};
  return w;
}

inline double degrees(double radians) {
  return radians * 180 / std::numbers::pi;
}
inline double radians(double degrees) {
  return degrees * std::numbers::pi / 180;
}

}  // namespace talus::testing
