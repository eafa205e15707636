#include "engine/contacts.h"

#include <cmath>
#include <numbers>

#include "engine/contact_law.h"
#include "engine/restitution.h"

namespace talus {

LawConstants law_constants(const Model& model) {
  return {damping_ratio_for_restitution(model.contact.restitution), model.contact.tangential_ratio,
          std::tan(model.grain.friction_deg * std::numbers::pi / 180), model.grain.young_modulus};
}

void sphere_sphere_forces(State& state, const LawConstants& law, double dt) {
  const SphereArrays& s = state.spheres;
  const std::vector<Vec3>& omega = state.bodies.angular_velocity;
  SpherePairs& p = state.pairs;
  const long m = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < m; ++k) {
    const Index a = p.a[k], b = p.b[k];
    const Vec3 d = s.position[b] - s.position[a];
    const double reach = s.radius[a] + s.radius[b];
    const double dist2 = d.squaredNorm();
    if (dist2 >= reach * reach) {
      // apart: the spring is forgotten, a new touch starts from zero.
      p.force[k].setZero();
      p.torque_a[k].setZero();
      p.torque_b[k].setZero();
      p.spring[k].setZero();
      continue;
    }
    const double dist = std::sqrt(dist2);
    const Vec3 n = d / dist;
    const double overlap = reach - dist;
    const Vec3 arm_a = (s.radius[a] - 0.5 * overlap) * n;  // contact point - x_a
    const Vec3 arm_b = arm_a - d;                          // contact point - x_b
    const Vec3 v = (s.velocity[b] + omega[s.body[b]].cross(arm_b)) -
                   (s.velocity[a] + omega[s.body[a]].cross(arm_a));
    const double ma = s.damping_mass[a], mb = s.damping_mass[b];
    const ContactParams params =
        contact_params(s.stiffness[a], s.stiffness[b], ma * mb / (ma + mb), law.damping_ratio,
                       law.tangential_ratio, law.grain_friction);
    const ContactForce f = contact_force({n, overlap, v}, params, p.spring[k], dt);
    p.spring[k] = f.spring;
    p.force[k] = f.force;
    p.torque_a[k] = arm_a.cross(-f.force);
    p.torque_b[k] = arm_b.cross(f.force);
  }
}

void sphere_wall_forces(State& state, const LawConstants& law, double dt) {
  const SphereArrays& s = state.spheres;
  const std::vector<Vec3>& omega = state.bodies.angular_velocity;
  WallPairs& p = state.wall_pairs;
  const long m = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < m; ++k) {
    const Index b = p.sphere[k];
    const Wall& wall = state.walls[p.wall[k]];
    const Vec3 touch = closest_point(wall, s.position[b]);
    const Vec3 d = s.position[b] - touch;
    const double r = s.radius[b];
    const double dist2 = d.squaredNorm();
    if (dist2 >= r * r) {
      p.force[k].setZero();
      p.torque[k].setZero();
      p.spring[k].setZero();
      continue;
    }
    const double dist = std::sqrt(dist2);
    // a centre on the plane itself has no direction to the wall: take the wall's normal.
    const Vec3 n = dist > 0 ? Vec3(d / dist) : wall.normal();
    const double overlap = r - dist;
    const Vec3 contact = touch - 0.5 * overlap * n;
    const Vec3 arm = contact - s.position[b];
    const Vec3 v = s.velocity[b] + omega[s.body[b]].cross(arm);
    // a wall's stiffness is E_wall times the diameter of the sphere touching it.
    const double wall_k = wall.material.young_modulus * 2 * r;
    const ContactParams params = contact_params(
        wall_k, s.stiffness[b], s.damping_mass[b], law.damping_ratio, law.tangential_ratio,
        std::tan(wall.material.friction_deg * std::numbers::pi / 180));
    const ContactForce f = contact_force({n, overlap, v}, params, p.spring[k], dt);
    p.spring[k] = f.spring;
    p.force[k] = f.force;
    p.torque[k] = arm.cross(f.force);
    p.contact_point[k] = contact;
  }
}

}  // namespace talus
