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

inline ContactForce contact_force(const ContactGeometry& g, const ContactParams& p, Vec3 spring,
                                  double dt) {
  const Vec3& n = g.normal;
  const double vn = g.relative_velocity.dot(n);
  const Vec3 vt = g.relative_velocity - vn * n;
  // no attraction: the dashpot may not pull the bodies together.
  const double fn = std::max(0.0, p.normal_stiffness * g.overlap - p.normal_damping * vn);
  // rotate the spring into the current tangent plane, keeping its magnitude.
  const double old_size = spring.norm();
  spring -= spring.dot(n) * n;
  const double new_size = spring.norm();
  if (new_size > 0) spring *= old_size / new_size;
  spring -= p.tangential_stiffness * dt * vt;
  const double limit = p.friction * fn;
  const double size = spring.norm();
  if (size > limit) spring *= size > 0 ? limit / size : 0.0;  // sliding
  return {fn * n + spring, spring};
}

}  // namespace talus
