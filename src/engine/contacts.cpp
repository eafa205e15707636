#include "engine/contacts.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "engine/contact_law.h"
#include "engine/restitution.h"

namespace talus {

LawConstants law_constants(const Model& model) {
  return {damping_ratio_for_restitution(model.contact.restitution), model.contact.tangential_ratio,
          std::tan(model.grain.friction_deg * std::numbers::pi / 180), model.grain.young_modulus};
}

void set_pair_constants(State& state, const LawConstants& law) {
  const SphereArrays& s = state.spheres;
  SpherePairs& p = state.pairs;
  p.normal_stiffness.resize(p.size());
  p.normal_damping.resize(p.size());
  for (size_t k = 0; k < p.size(); ++k) {
    const Index a = p.a[k], b = p.b[k];
    const double ma = s.damping_mass[a], mb = s.damping_mass[b];
    const ContactParams c = contact_params(s.stiffness[a], s.stiffness[b], ma * mb / (ma + mb),
                                           law.damping_ratio, law.tangential_ratio, 0);
    p.normal_stiffness[k] = c.normal_stiffness;
    p.normal_damping[k] = c.normal_damping;
  }
  WallPairs& w = state.wall_pairs;
  w.normal_stiffness.resize(w.size());
  w.normal_damping.resize(w.size());
  for (size_t k = 0; k < w.size(); ++k) {
    const Index b = w.sphere[k];
    // a wall's stiffness is E_wall times the diameter of the sphere touching it.
    const double wall_k = state.walls[w.wall[k]].material.young_modulus * 2 * s.radius[b];
    const ContactParams c = contact_params(wall_k, s.stiffness[b], s.damping_mass[b],
                                           law.damping_ratio, law.tangential_ratio, 0);
    w.normal_stiffness[k] = c.normal_stiffness;
    w.normal_damping[k] = c.normal_damping;
  }
}

namespace {

inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y() * b.z() - a.z() * b.y(), a.z() * b.x() - a.x() * b.z(),
          a.x() * b.y() - a.y() * b.x()};
}

// the wall data a kernel needs, once per call (walls are few): no normalise, division or tan
// per pair.
struct WallFrame {
  Vec3 origin, u, v, normal;
  double inverse_u2, inverse_v2;  // unit: 1/m^2
  double friction;                // tan(phi_wall)
};

std::vector<WallFrame> wall_frames(const std::vector<Wall>& walls) {
  std::vector<WallFrame> out;
  out.reserve(walls.size());
  for (const Wall& w : walls)
    out.push_back({w.origin, w.edge_u, w.edge_v, w.normal(), 1 / w.edge_u.squaredNorm(),
                   1 / w.edge_v.squaredNorm(),
                   std::tan(w.material.friction_deg * std::numbers::pi / 180)});
  return out;
}

// closest_point() of wall.h over components, with the reciprocals taken once.
inline Vec3 closest_point(const WallFrame& w, const Vec3& x) {
  const double dx = x.x() - w.origin.x(), dy = x.y() - w.origin.y(), dz = x.z() - w.origin.z();
  const double s =
      std::clamp((dx * w.u.x() + dy * w.u.y() + dz * w.u.z()) * w.inverse_u2, 0.0, 1.0);
  const double t =
      std::clamp((dx * w.v.x() + dy * w.v.y() + dz * w.v.z()) * w.inverse_v2, 0.0, 1.0);
  return {w.origin.x() + s * w.u.x() + t * w.v.x(), w.origin.y() + s * w.u.y() + t * w.v.y(),
          w.origin.z() + s * w.u.z() + t * w.v.z()};
}

}  // namespace

void sphere_sphere_forces(State& state, const LawConstants& law, double dt) {
  const SphereArrays& s = state.spheres;
  const std::vector<Vec3>& omega = state.bodies.angular_velocity;
  SpherePairs& p = state.pairs;
  const long m = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < m; ++k) {
    const Index a = p.a[k], b = p.b[k];
    const Vec3& xa = s.position[a];
    const Vec3& xb = s.position[b];
    const double dx = xb.x() - xa.x(), dy = xb.y() - xa.y(), dz = xb.z() - xa.z();
    const double reach = s.radius[a] + s.radius[b];
    const double dist2 = dx * dx + dy * dy + dz * dz;
    if (dist2 >= reach * reach) {
      // apart: the spring is forgotten, a new touch starts from zero.
      p.force[k].setZero();
      p.torque_a[k].setZero();
      p.torque_b[k].setZero();
      p.spring[k].setZero();
      continue;
    }
    const double dist = std::sqrt(dist2);
    const double inverse = 1 / dist;
    const Vec3 n(dx * inverse, dy * inverse, dz * inverse);
    const double overlap = reach - dist;
    const double la = s.radius[a] - 0.5 * overlap;
    const Vec3 arm_a(la * n.x(), la * n.y(), la * n.z());              // contact - x_a
    const Vec3 arm_b(arm_a.x() - dx, arm_a.y() - dy, arm_a.z() - dz);  // contact - x_b
    const Vec3 spin_a = cross(omega[s.body[a]], arm_a), spin_b = cross(omega[s.body[b]], arm_b);
    const Vec3& va = s.velocity[a];
    const Vec3& vb = s.velocity[b];
    const Vec3 v((vb.x() + spin_b.x()) - (va.x() + spin_a.x()),
                 (vb.y() + spin_b.y()) - (va.y() + spin_a.y()),
                 (vb.z() + spin_b.z()) - (va.z() + spin_a.z()));
    const double kn = p.normal_stiffness[k];
    const ContactParams params{kn, law.tangential_ratio * kn, p.normal_damping[k],
                               law.grain_friction};
    const ContactForce f = contact_force({n, overlap, v}, params, p.spring[k], dt);
    p.spring[k] = f.spring;
    p.force[k] = f.force;
    const Vec3 minus(-f.force.x(), -f.force.y(), -f.force.z());
    p.torque_a[k] = cross(arm_a, minus);
    p.torque_b[k] = cross(arm_b, f.force);
  }
}

void sphere_wall_forces(State& state, const LawConstants& law, double dt) {
  const SphereArrays& s = state.spheres;
  const std::vector<Vec3>& omega = state.bodies.angular_velocity;
  WallPairs& p = state.wall_pairs;
  const std::vector<WallFrame> frames = wall_frames(state.walls);
  const long m = static_cast<long>(p.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < m; ++k) {
    const Index b = p.sphere[k];
    const WallFrame& wall = frames[p.wall[k]];
    const Vec3& x = s.position[b];
    const Vec3 touch = closest_point(wall, x);
    const double dx = x.x() - touch.x(), dy = x.y() - touch.y(), dz = x.z() - touch.z();
    const double r = s.radius[b];
    const double dist2 = dx * dx + dy * dy + dz * dz;
    if (dist2 >= r * r) {
      p.force[k].setZero();
      p.torque[k].setZero();
      p.spring[k].setZero();
      continue;
    }
    const double dist = std::sqrt(dist2);
    // a centre on the plane itself has no direction to the wall: take the wall's normal.
    Vec3 n = wall.normal;
    if (dist > 0) {
      const double inverse = 1 / dist;
      n = Vec3(dx * inverse, dy * inverse, dz * inverse);
    }
    const double overlap = r - dist;
    const double half = 0.5 * overlap;
    const Vec3 contact(touch.x() - half * n.x(), touch.y() - half * n.y(),
                       touch.z() - half * n.z());
    const Vec3 arm(contact.x() - x.x(), contact.y() - x.y(), contact.z() - x.z());
    const Vec3 spin = cross(omega[s.body[b]], arm);
    const Vec3& vb = s.velocity[b];
    const Vec3 v(vb.x() + spin.x(), vb.y() + spin.y(), vb.z() + spin.z());
    const double kn = p.normal_stiffness[k];
    const ContactParams params{kn, law.tangential_ratio * kn, p.normal_damping[k], wall.friction};
    const ContactForce f = contact_force({n, overlap, v}, params, p.spring[k], dt);
    p.spring[k] = f.spring;
    p.force[k] = f.force;
    p.torque[k] = cross(arm, f.force);
    p.contact_point[k] = contact;
  }
}

}  // namespace talus
