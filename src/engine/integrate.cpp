#include "engine/integrate.h"

#include <cmath>

#include "engine/rotation.h"

namespace talus {
namespace {

// the loops below are written in scalars over the components: eigen's 3-vector temporaries
// went through the stack (a store-forwarding stall each), which made a body cost ~90 ns.

// yade's numerical damping of one component: f (1 - d sign(f v)).
inline double damped(double f, double v, double damping) {
  const double fv = f * v;
  const double sign = fv > 0 ? 1.0 : (fv < 0 ? -1.0 : 0.0);
  return f * (1 - damping * sign);
}

// a kick by h = dt/2 of the velocity and the angular momentum, from body i's force and torque.
template <bool Damped>
inline void kick(BodyArrays& b, long i, double h, double damping) {
  double* v = b.velocity[i].data();
  double* l = b.angular_momentum[i].data();
  const double* f = b.force[i].data();
  const double* t = b.torque[i].data();
  const double* w = b.angular_velocity[i].data();
  const double h_over_m = h / b.mass[i];
  for (int c = 0; c < 3; ++c) {
    const double fc = Damped ? damped(f[c], v[c], damping) : f[c];
    const double tc = Damped ? damped(t[c], w[c], damping) : t[c];
    v[c] += h_over_m * fc;
    l[c] += h * tc;
  }
}

// every template is a symmetric top about body z (members on one axis): the exact flow is a
// turn about L at |L| / I1 composed with a turn about the body axis at pi_3 (1/I3 - 1/I1).
// each turn as a quaternion (cos phi, sin phi axis) with phi half its angle.
inline void free_rotor(double q[4], const double l[3], const double inverse_inertia[3], double dt) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double scale = 0.5 * dt * inverse_inertia[0];  // phi / |L|
  const HalfTurn a = half_turn((l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) * (scale * scale));
  const double as = a.sinc * scale;
  const double ax = as * l[0], ay = as * l[1], az = as * l[2];
  // body z axis in the flume frame: the third column of q's rotation matrix.
  const double ex = 2 * (x * z + w * y), ey = 2 * (y * z - w * x), ez = 1 - 2 * (x * x + y * y);
  const double psi =
      0.5 * (l[0] * ex + l[1] * ey + l[2] * ez) * (inverse_inertia[2] - inverse_inertia[0]) * dt;
  const HalfTurn b = half_turn(psi * psi);
  const double bw = b.cos, bz = b.sinc * psi;
  // p = about_momentum * q
  const double pw = a.cos * w - ax * x - ay * y - az * z;
  const double px = a.cos * x + ax * w + ay * z - az * y;
  const double py = a.cos * y - ax * z + ay * w + az * x;
  const double pz = a.cos * z + ax * y - ay * x + az * w;
  // r = p * (bw, 0, 0, bz)
  const double rw = pw * bw - pz * bz;
  const double rx = px * bw + py * bz;
  const double ry = py * bw - px * bz;
  const double rz = pz * bw + pw * bz;
  // the product of unit quaternions is unit to a few ulp: one newton step for 1/sqrt(n2) is
  // then exact to rounding (error 3/8 (n2-1)^2 < 1e-30) and spares a sqrt and a divide.
  const double n2 = rw * rw + rx * rx + ry * ry + rz * rz;
  const double inverse = std::abs(n2 - 1) < 1e-8 ? 1.5 - 0.5 * n2 : 1 / std::sqrt(n2);
  q[0] = rw * inverse;
  q[1] = rx * inverse;
  q[2] = ry * inverse;
  q[3] = rz * inverse;
}

// omega = R I^-1 R^T L, from the matrix once per body (15 flops against 30 for quaternions).
inline void angular_velocity_from(const Rotation& r, const double inverse_inertia[3],
                                  const double l[3], double omega[3]) {
  const double bx = (r.m[0][0] * l[0] + r.m[1][0] * l[1] + r.m[2][0] * l[2]) * inverse_inertia[0];
  const double by = (r.m[0][1] * l[0] + r.m[1][1] * l[1] + r.m[2][1] * l[2]) * inverse_inertia[1];
  const double bz = (r.m[0][2] * l[0] + r.m[1][2] * l[1] + r.m[2][2] * l[2]) * inverse_inertia[2];
  for (int c = 0; c < 3; ++c) omega[c] = r.m[c][0] * bx + r.m[c][1] * by + r.m[c][2] * bz;
}

inline Rotation rotation_of(const double q[4]) {
  return talus::rotation_of(Quat(q[0], q[1], q[2], q[3]));
}

void place_body_members(State& state, long i, const Rotation& r) {
  const BodyArrays& b = state.bodies;
  SphereArrays& s = state.spheres;
  const double* x = b.position[i].data();
  const double* v = b.velocity[i].data();
  const double* w = b.angular_velocity[i].data();
  const Index end = b.first_sphere[i] + b.sphere_count[i];
  for (Index k = b.first_sphere[i]; k < end; ++k) {
    const double* o = s.offset[k].data();
    double arm[3];
    for (int c = 0; c < 3; ++c) arm[c] = r.m[c][0] * o[0] + r.m[c][1] * o[1] + r.m[c][2] * o[2];
    double* sx = s.position[k].data();
    double* sv = s.velocity[k].data();
    for (int c = 0; c < 3; ++c) sx[c] = x[c] + arm[c];
    sv[0] = v[0] + (w[1] * arm[2] - w[2] * arm[1]);
    sv[1] = v[1] + (w[2] * arm[0] - w[0] * arm[2]);
    sv[2] = v[2] + (w[0] * arm[1] - w[1] * arm[0]);
  }
}

// eigen keeps a quaternion as (x, y, z, w); the rotor works on (w, x, y, z).
inline void load(const Quat& q, double out[4]) {
  out[0] = q.w();
  out[1] = q.x();
  out[2] = q.y();
  out[3] = q.z();
}

template <bool Damped>
void first_half(State& state, double dt, double damping) {
  BodyArrays& b = state.bodies;
  const long n = static_cast<long>(b.size());
  const double h = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    // every load before any store: the compiler need not fear that a store aliases an input.
    double x[3], v[3], l[3], f[3], t[3], w[3], q[4], inverse_inertia[3];
    for (int c = 0; c < 3; ++c) {
      x[c] = b.position[i][c];
      v[c] = b.velocity[i][c];
      l[c] = b.angular_momentum[i][c];
      f[c] = b.force[i][c];
      t[c] = b.torque[i][c];
      w[c] = b.angular_velocity[i][c];
      // reciprocals first, off the rotor's dependency chain.
      inverse_inertia[c] = 1 / b.inertia[i][c];
    }
    load(b.orientation[i], q);
    const double h_over_m = h / b.mass[i];
    for (int c = 0; c < 3; ++c) {
      v[c] += h_over_m * (Damped ? damped(f[c], v[c], damping) : f[c]);
      l[c] += h * (Damped ? damped(t[c], w[c], damping) : t[c]);
      x[c] += dt * v[c];
    }
    free_rotor(q, l, inverse_inertia, dt);
    const Rotation r = rotation_of(q);
    angular_velocity_from(r, inverse_inertia, l, w);
    for (int c = 0; c < 3; ++c) {
      b.position[i][c] = x[c];
      b.velocity[i][c] = v[c];
      b.angular_momentum[i][c] = l[c];
      b.angular_velocity[i][c] = w[c];
    }
    b.orientation[i] = Quat(q[0], q[1], q[2], q[3]);
    place_body_members(state, i, r);
  }
}

template <bool Damped>
void second_half(State& state, double dt, double damping) {
  BodyArrays& b = state.bodies;
  const long n = static_cast<long>(b.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    kick<Damped>(b, i, 0.5 * dt, damping);
    double q[4];
    load(b.orientation[i], q);
    const double* inertia = b.inertia[i].data();
    const double inverse_inertia[3] = {1 / inertia[0], 1 / inertia[1], 1 / inertia[2]};
    angular_velocity_from(rotation_of(q), inverse_inertia, b.angular_momentum[i].data(),
                          b.angular_velocity[i].data());
  }
}

}  // namespace

void integrate_first_half(State& state, double dt, double numerical_damping) {
  if (numerical_damping == 0)
    first_half<false>(state, dt, 0);
  else
    first_half<true>(state, dt, numerical_damping);
}

void integrate_second_half(State& state, double dt, double numerical_damping) {
  if (numerical_damping == 0)
    second_half<false>(state, dt, 0);
  else
    second_half<true>(state, dt, numerical_damping);
}

void place_members(State& state) {
  const long n = static_cast<long>(state.bodies.size());
  for (long i = 0; i < n; ++i) {
    double q[4];
    load(state.bodies.orientation[i], q);
    place_body_members(state, i, rotation_of(q));
  }
}

}  // namespace talus
