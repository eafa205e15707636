#pragma once
// the rotation arithmetic of the integrator written out in scalars. eigen's quaternion product
// packs doubles through the stack (a store-forwarding stall a product); by hand a free-rotor
// drift costs ~20 ns a body instead of ~55.
#include <cmath>

#include "engine/vec.h"

namespace talus {

// cos(phi) and sin(phi)/phi from phi^2. a body turns ~1e-3 rad a step: below |phi| = 0.063
// the series to phi^8 is exact to rounding (next term < 3e-19) without a square root or a libm
// call; libm beyond.
struct HalfTurn {
  double cos, sinc;
};
constexpr double half_turn_series_limit = 4e-3;  // phi^2 below which the series is exact
inline HalfTurn half_turn_series(double phi2) {
  const double x = phi2, x2 = x * x;
  return {(1 - x * (1.0 / 2)) + x2 * ((1.0 / 24) - x * (1.0 / 720) + x2 * (1.0 / 40320)),
          (1 - x * (1.0 / 6)) + x2 * ((1.0 / 120) - x * (1.0 / 5040) + x2 * (1.0 / 362880))};
}
inline HalfTurn half_turn(double phi2) {
  if (phi2 < half_turn_series_limit) return half_turn_series(phi2);
  const double phi = std::sqrt(phi2);
  return {std::cos(phi), std::sin(phi) / phi};
}

// hamilton product a b (b first, then a).
inline Quat multiply(const Quat& a, const Quat& b) {
  return Quat(a.w() * b.w() - a.x() * b.x() - a.y() * b.y() - a.z() * b.z(),
              a.w() * b.x() + a.x() * b.w() + a.y() * b.z() - a.z() * b.y(),
              a.w() * b.y() - a.x() * b.z() + a.y() * b.w() + a.z() * b.x(),
              a.w() * b.z() + a.x() * b.y() - a.y() * b.x() + a.z() * b.w());
}

inline Quat normalized(const Quat& q) {
  const double inverse =
      1 / std::sqrt(q.w() * q.w() + q.x() * q.x() + q.y() * q.y() + q.z() * q.z());
  return Quat(q.w() * inverse, q.x() * inverse, q.y() * inverse, q.z() * inverse);
}

// the rotation matrix of a unit quaternion, row by row.
struct Rotation {
  double m[3][3];
  Vec3 apply(const Vec3& v) const {  // R v
    return {m[0][0] * v.x() + m[0][1] * v.y() + m[0][2] * v.z(),
            m[1][0] * v.x() + m[1][1] * v.y() + m[1][2] * v.z(),
            m[2][0] * v.x() + m[2][1] * v.y() + m[2][2] * v.z()};
  }
  Vec3 apply_inverse(const Vec3& v) const {  // R^T v
    return {m[0][0] * v.x() + m[1][0] * v.y() + m[2][0] * v.z(),
            m[0][1] * v.x() + m[1][1] * v.y() + m[2][1] * v.z(),
            m[0][2] * v.x() + m[1][2] * v.y() + m[2][2] * v.z()};
  }
  Vec3 column_z() const { return {m[0][2], m[1][2], m[2][2]}; }
};

// from the components (w, x, y, z): the integrator's vector loops call this one per lane, and
// once inlined the struct lives in registers. the one place the matrix is written out.
inline Rotation rotation_of(double w, double x, double y, double z) {
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

inline Rotation rotation_of(const Quat& q) {
  return rotation_of(q.w(), q.x(), q.y(), q.z());
}

}  // namespace talus
