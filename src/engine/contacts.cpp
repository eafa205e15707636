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

inline void cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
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
inline void closest_point(const WallFrame& w, const double x[3], double out[3]) {
  const double d[3] = {x[0] - w.origin[0], x[1] - w.origin[1], x[2] - w.origin[2]};
  const double s = std::clamp((d[0] * w.u[0] + d[1] * w.u[1] + d[2] * w.u[2]) * w.inverse_u2,
                              0.0, 1.0);
  const double t = std::clamp((d[0] * w.v[0] + d[1] * w.v[1] + d[2] * w.v[2]) * w.inverse_v2,
                              0.0, 1.0);
  for (int c = 0; c < 3; ++c) out[c] = w.origin[c] + s * w.u[c] + t * w.v[c];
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
    const double* xa = s.position[a].data();
    const double* xb = s.position[b].data();
    const double d[3] = {xb[0] - xa[0], xb[1] - xa[1], xb[2] - xa[2]};
    const double reach = s.radius[a] + s.radius[b];
    const double dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double* force = p.force[k].data();
    double* spring = p.spring[k].data();
    double* torque_a = p.torque_a[k].data();
    double* torque_b = p.torque_b[k].data();
    if (dist2 >= reach * reach) {
      // apart: the spring is forgotten, a new touch starts from zero.
      for (int c = 0; c < 3; ++c) force[c] = spring[c] = torque_a[c] = torque_b[c] = 0;
      continue;
    }
    const double dist = std::sqrt(dist2);
    const double inverse = 1 / dist;
    const double n[3] = {d[0] * inverse, d[1] * inverse, d[2] * inverse};
    const double overlap = reach - dist;
    const double la = s.radius[a] - 0.5 * overlap;
    double arm_a[3], arm_b[3];  // contact point - x_a, contact point - x_b
    for (int c = 0; c < 3; ++c) {
      arm_a[c] = la * n[c];
      arm_b[c] = arm_a[c] - d[c];
    }
    double spin_a[3], spin_b[3];
    cross(omega[s.body[a]].data(), arm_a, spin_a);
    cross(omega[s.body[b]].data(), arm_b, spin_b);
    const double* va = s.velocity[a].data();
    const double* vb = s.velocity[b].data();
    double u[3];
    for (int c = 0; c < 3; ++c) u[c] = (vb[c] + spin_b[c]) - (va[c] + spin_a[c]);
    const double kn = p.normal_stiffness[k];
    const ContactParams params{kn, law.tangential_ratio * kn, p.normal_damping[k],
                               law.grain_friction};
    double f[3];
    contact_force_in_place(n, overlap, u, params, dt, spring, f);
    const double minus[3] = {-f[0], -f[1], -f[2]};
    cross(arm_a, minus, torque_a);
    cross(arm_b, f, torque_b);
    for (int c = 0; c < 3; ++c) force[c] = f[c];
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
    const double* x = s.position[b].data();
    double touch[3];
    closest_point(wall, x, touch);
    const double d[3] = {x[0] - touch[0], x[1] - touch[1], x[2] - touch[2]};
    const double r = s.radius[b];
    const double dist2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    double* force = p.force[k].data();
    double* spring = p.spring[k].data();
    double* torque = p.torque[k].data();
    if (dist2 >= r * r) {
      for (int c = 0; c < 3; ++c) force[c] = spring[c] = torque[c] = 0;
      continue;
    }
    const double dist = std::sqrt(dist2);
    // a centre on the plane itself has no direction to the wall: take the wall's normal.
    double n[3] = {wall.normal[0], wall.normal[1], wall.normal[2]};
    if (dist > 0) {
      const double inverse = 1 / dist;
      for (int c = 0; c < 3; ++c) n[c] = d[c] * inverse;
    }
    const double overlap = r - dist;
    const double half = 0.5 * overlap;
    double contact[3], arm[3];
    for (int c = 0; c < 3; ++c) {
      contact[c] = touch[c] - half * n[c];
      arm[c] = contact[c] - x[c];
    }
    double spin[3];
    cross(omega[s.body[b]].data(), arm, spin);
    const double* vb = s.velocity[b].data();
    const double u[3] = {vb[0] + spin[0], vb[1] + spin[1], vb[2] + spin[2]};
    const double kn = p.normal_stiffness[k];
    const ContactParams params{kn, law.tangential_ratio * kn, p.normal_damping[k],
                               wall.friction};
    double f[3];
    contact_force_in_place(n, overlap, u, params, dt, spring, f);
    cross(arm, f, torque);
    double* point = p.contact_point[k].data();
    for (int c = 0; c < 3; ++c) {
      force[c] = f[c];
      point[c] = contact[c];
    }
  }
}

}  // namespace talus
