#pragma once
// the visco-elastic law with a coulomb limit (DESIGN 1): a pure function of the contact's
// geometry, its parameters and its tangential spring history.
#include <algorithm>
#include <cmath>

#include "engine/vec.h"

namespace talus {

struct ContactParams {
  double normal_stiffness;      // unit: N/m, k_n = k_a k_b / (k_a + k_b)
  double tangential_stiffness;  // unit: N/m, k_t
  double normal_damping;        // unit: kg/s, gamma_n = 2 zeta sqrt(k_n m_eff)
  double friction;              // tan(phi)
  bool weighted_entry = false;  // the dashpot weighted on a touch's first step (dashpot_weight)
};

struct ContactGeometry {
  Vec3 normal;             // unit vector from a to b
  double overlap;          // unit: m, > 0
  Vec3 relative_velocity;  // unit: m/s, of b against a at the contact point
};

struct ContactForce {
  Vec3 force;   // unit: N, on b
  Vec3 spring;  // unit: N, the updated tangential spring
};

// springs in series: a softer partner dominates.
inline double series_stiffness(double k_a, double k_b) {
  return k_a * k_b / (k_a + k_b);
}

inline ContactParams contact_params(double k_a, double k_b, double effective_mass,
                                    double damping_ratio, double tangential_ratio,
                                    double friction) {
  const double kn = series_stiffness(k_a, k_b);
  return {kn, tangential_ratio * kn, 2 * damping_ratio * std::sqrt(kn * effective_mass), friction};
}

// the dashpot's weight in the force that kicks the bodies over the step centred on it. a touch
// that began within the last step (the surfaces closed by more than the overlap in it, at the
// half-step velocity) had its dashpot over overlap / closing + 1/2 of that window, not all of
// it; unweighted, the rebound depends on where within a step a touch falls (eps 0.1 at
// C_dt 0.1: -21 % to +3 %). 1 for a touch older than a step. the divisor is never below the
// overlap (> 0), so the lane that selects 1 divides by no zero.
inline double dashpot_weight(double overlap, double closing) {
  return closing > overlap ? overlap / std::max(closing, overlap) + 0.5 : 1.0;
}

// unit: J; what a contact dissipates over a step of dt (s), from the law's own terms: the
// dashpot's work, (k_n overlap - f_n) v_n dt (elastic_normal = k_n overlap, n . u = v_n), which
// is also the spring's release while the dashpot holds f_n at 0; and coulomb's, the slip
// work (s_r + s) . (s_t - s) / (2 k_t) of a spring clipped from its trial s_t (rotated s_r
// plus k_t dt's increment) to s. that is the work of the mean spring (s_r + s) / 2 over the
// step less the change of the stored |s|^2 / (2 k_t): exactly 0 while it sticks, f u_t dt
// while it slides; the mean spring's work is what the leapfrog kicks pass on to the bodies
// (the force of each step times the mean of the two half-step displacements about it).
// the dashpot's term is the force times the half-step velocity it was made from: the
// leapfrog's own work takes the mean of that and the next one's, which a step does not know
// yet, so the count is high by about zeta omega0 dt of the dashpot's share (the collision's
// 1 - e^2): 0.50 omega0 dt of it at e = 0.3, measured (dissipation_test).
// branch-free, for the law's vector loop; k_t = 0 (no tangential spring) slips nothing.
inline double step_dissipation(double elastic_normal, double normal_force, double vn, double dt,
                               const double rotated[3], const double trial[3],
                               const double spring[3], double tangential_stiffness) {
  const double dashpot = (elastic_normal - normal_force) * vn * dt;
  double slip = 0;
  for (int c = 0; c < 3; ++c) slip += (rotated[c] + spring[c]) * (trial[c] - spring[c]);
  const double kt = tangential_stiffness;
  return dashpot + (kt > 0 ? slip / (2 * (kt > 0 ? kt : 1.0)) : 0.0);
}

// the law over components, writing the force and the updated spring in place: the kernels
// call this one. no branches, only selects, so that it runs inside a vectorised loop over
// pairs; a lane that takes the other side of a select computes both. Track: the energy the
// step dissipates (step_dissipation) into *dissipated; off, the same instructions as without.
template <bool Track>
inline void contact_force_in_place(const double n[3], double overlap, const double u[3],
                                   const ContactParams& p, double dt, double spring[3],
                                   double force[3], double* dissipated) {
  const double nx = n[0], ny = n[1], nz = n[2];
  const double vn = u[0] * nx + u[1] * ny + u[2] * nz;
  const double tx = u[0] - vn * nx, ty = u[1] - vn * ny, tz = u[2] - vn * nz;
  // no attraction: the dashpot may not pull the bodies together.
  const double weight = p.weighted_entry ? dashpot_weight(overlap, -vn * dt) : 1.0;
  const double fn = std::max(0.0, p.normal_stiffness * overlap - p.normal_damping * vn * weight);
  // rotate the spring into the current tangent plane, keeping its magnitude (a fresh touch
  // has none to rotate).
  double sx = spring[0], sy = spring[1], sz = spring[2];
  const double old_size2 = sx * sx + sy * sy + sz * sz;
  const double along = sx * nx + sy * ny + sz * nz;
  const double rx = sx - along * nx, ry = sy - along * ny, rz = sz - along * nz;
  const double new_size2 = rx * rx + ry * ry + rz * rz;
  const double keep = new_size2 > 0 ? std::sqrt(old_size2 / new_size2) : 1.0;
  const bool rotate = old_size2 > 0;
  sx = rotate ? rx * keep : sx;
  sy = rotate ? ry * keep : sy;
  sz = rotate ? rz * keep : sz;
  const double rotated[3] = {sx, sy, sz};
  const double kt_dt = p.tangential_stiffness * dt;
  sx -= kt_dt * tx;
  sy -= kt_dt * ty;
  sz -= kt_dt * tz;
  const double trial[3] = {sx, sy, sz};
  // coulomb: a sticking spring (size <= tan(phi) F_n, compared squared) is kept as it is.
  const double limit = p.friction * fn;
  const double size2 = sx * sx + sy * sy + sz * sz;
  const double cap = size2 > limit * limit ? limit / std::sqrt(size2) : 1.0;
  sx *= cap;
  sy *= cap;
  sz *= cap;
  spring[0] = sx;
  spring[1] = sy;
  spring[2] = sz;
  force[0] = fn * nx + sx;
  force[1] = fn * ny + sy;
  force[2] = fn * nz + sz;
  if constexpr (Track)
    *dissipated = step_dissipation(p.normal_stiffness * overlap, fn, vn, dt, rotated, trial, spring,
                                   p.tangential_stiffness);
}

inline void contact_force_in_place(const double n[3], double overlap, const double u[3],
                                   const ContactParams& p, double dt, double spring[3],
                                   double force[3]) {
  contact_force_in_place<false>(n, overlap, u, p, dt, spring, force, nullptr);
}

inline ContactForce contact_force(const ContactGeometry& g, const ContactParams& p, Vec3 spring,
                                  double dt) {
  ContactForce out;
  out.spring = spring;
  contact_force_in_place(g.normal.data(), g.overlap, g.relative_velocity.data(), p, dt,
                         out.spring.data(), out.force.data());
  return out;
}

}  // namespace talus
