#include "engine/integrate.h"

#include <algorithm>
#include <cmath>

#include "engine/rotation.h"

namespace talus {
namespace {

// the scalar helpers (a body beyond the series, mixed blocks, place_members) are written over
// components: eigen's 3-vector temporaries went through the stack, a store-forwarding stall
// each.

// yade's numerical damping of one component: f (1 - d sign(f v)).
inline double damped(double f, double v, double damping) {
  const double fv = f * v;
  const double sign = fv > 0 ? 1.0 : (fv < 0 ? -1.0 : 0.0);
  return f * (1 - damping * sign);
}

// p = (c, a) q: the pose q turned by the half-angle quaternion (c, a), not normalised. the one
// product of the free rotor, the lanes and the balls' turn. forced inline: it runs inside the
// integrator's `omp simd` loops, where a call would keep them scalar.
[[gnu::always_inline]] inline void turned(double c, double ax, double ay, double az, double qw,
                                          double qx, double qy, double qz, double p[4]) {
  p[0] = c * qw - ax * qx - ay * qy - az * qz;
  p[1] = c * qx + ax * qw + ay * qz - az * qy;
  p[2] = c * qy - ax * qz + ay * qw + az * qx;
  p[3] = c * qz + ax * qy - ay * qx + az * qw;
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
  double p[4];
  turned(a.cos, ax, ay, az, w, x, y, z, p);
  const double pw = p[0], px = p[1], py = p[2], pz = p[3];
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

// the first half in blocks: each block of bodies is copied into arrays by component, the
// arithmetic runs in one loop over the block that the compiler vectorises (8 bodies an
// avx-512 instruction), and the results are copied back. one body in scalars is a chain of
// ~250 dependent flops (~40 ns); eight side by side cost ~6 ns a body. the free rotor's
// half-turns use the series there; a body that turns by more (phi^2 >= 4e-3 a step, never in
// a flume) is redone in scalars with libm. which path a body takes depends on its own state
// only, so blocks and threads change no result.
constexpr int block = 16;

// a block's bodies by component, (component, lane), as both halves read them.
struct BodyBlock {
  alignas(64) double x[3][block], v[3][block], l[3][block], f[3][block], t[3][block];
  alignas(64) double w[3][block], q[4][block], inverse_inertia[3][block], h_over_m[block];
};

void load_block(const BodyArrays& b, long i0, int count, double dt, BodyBlock& k) {
  for (int j = 0; j < count; ++j) {
    const long i = i0 + j;
    for (int c = 0; c < 3; ++c) {
      k.x[c][j] = b.position[i][c];
      k.v[c][j] = b.velocity[i][c];
      k.l[c][j] = b.angular_momentum[i][c];
      k.f[c][j] = b.force[i][c];
      k.t[c][j] = b.torque[i][c];
      k.w[c][j] = b.angular_velocity[i][c];
      k.inverse_inertia[c][j] = b.inertia[i][c];
    }
    const Quat& o = b.orientation[i];
    k.q[0][j] = o.w();
    k.q[1][j] = o.x();
    k.q[2][j] = o.y();
    k.q[3][j] = o.z();
    k.h_over_m[j] = b.mass[i];
  }
  // the four divisions a body in a vector loop of their own: in the copy above they were
  // scalar, one after the other (the same quotients, so the same bytes).
  const double h = 0.5 * dt;
#pragma omp simd
  for (int j = 0; j < count; ++j) {
    for (int c = 0; c < 3; ++c) k.inverse_inertia[c][j] = 1 / k.inverse_inertia[c][j];
    k.h_over_m[j] = h / k.h_over_m[j];
  }
}

// the kick by h = dt/2 of lane j's velocity and angular momentum.
template <bool Damped>
inline void kick(BodyBlock& k, int j, double h, double damping) {
  for (int c = 0; c < 3; ++c) {
    k.v[c][j] += k.h_over_m[j] * (Damped ? damped(k.f[c][j], k.v[c][j], damping) : k.f[c][j]);
    k.l[c][j] += h * (Damped ? damped(k.t[c][j], k.w[c][j], damping) : k.t[c][j]);
  }
}

// lane j's angular velocity from its momentum at its orientation: omega = R I^-1 R^T L.
inline void lane_angular_velocity(BodyBlock& k, int j) {
  const Rotation rotation = rotation_of(k.q[0][j], k.q[1][j], k.q[2][j], k.q[3][j]);
  const auto& r = rotation.m;
  double body[3];
  for (int c = 0; c < 3; ++c)
    body[c] =
        (r[0][c] * k.l[0][j] + r[1][c] * k.l[1][j] + r[2][c] * k.l[2][j]) * k.inverse_inertia[c][j];
  for (int c = 0; c < 3; ++c) k.w[c][j] = r[c][0] * body[0] + r[c][1] * body[1] + r[c][2] * body[2];
}

// a ball: one member at the centre of mass, three equal moments (sphere_template). its angular
// velocity is L / I whatever its orientation and its member is the body itself: no matrix, no
// arm. the orientation is still integrated (outputs and checkpoints carry it). which path a
// body takes depends on its own shape only, so blocks and threads change no result.
inline bool is_ball(const BodyArrays& b, const SphereArrays& s, long i) {
  if (b.sphere_count[i] != 1) return false;
  const double* inertia = b.inertia[i].data();
  const double* o = s.offset[b.first_sphere[i]].data();
  return inertia[0] == inertia[1] && inertia[1] == inertia[2] && o[0] == 0 && o[1] == 0 &&
         o[2] == 0;
}

// which of the block's bodies are balls; returns how many.
inline int ball_lanes(const State& state, long i0, int count, bool ball[block]) {
  int balls = 0;
  for (int j = 0; j < count; ++j) balls += ball[j] = is_ball(state.bodies, state.spheres, i0 + j);
  return balls;
}

inline void ball_angular_velocity(BodyBlock& k, int j) {
  for (int c = 0; c < 3; ++c) k.w[c][j] = k.l[c][j] * k.inverse_inertia[0][j];
}

// p = (c, a) q normalised: the pose q turned by the half-angle quaternion (c, a). returns
// whether |p|^2 is 1e-8 or more off 1, where the newton step is not exact: there the exact
// inverse, or, NewtonOnly (in a lane), the newton step all the same, the caller redoing that
// lane in scalars.
template <bool NewtonOnly = false>
inline bool turn_by(double c, double ax, double ay, double az, double qw, double qx, double qy,
                    double qz, double out[4]) {
  double p[4];
  turned(c, ax, ay, az, qw, qx, qy, qz, p);
  const double pw = p[0], px = p[1], py = p[2], pz = p[3];
  const double n2 = pw * pw + px * px + py * py + pz * pz;
  const bool far = std::abs(n2 - 1) >= 1e-8;
  const double newton = 1.5 - 0.5 * n2;
  const double inverse = NewtonOnly || !far ? newton : 1 / std::sqrt(n2);
  out[0] = pw * inverse;
  out[1] = px * inverse;
  out[2] = py * inverse;
  out[3] = pz * inverse;
  return far;
}

// a ball's exact turn about L by |L| dt / I, by libm: the lane's arithmetic beyond the series.
inline void ball_rotor(double q[4], const double l[3], double inverse_inertia, double dt) {
  const double scale = 0.5 * dt * inverse_inertia;
  const HalfTurn a = half_turn((l[0] * l[0] + l[1] * l[1] + l[2] * l[2]) * (scale * scale));
  const double s = a.sinc * scale;
  const double from[4] = {q[0], q[1], q[2], q[3]};
  turn_by(a.cos, s * l[0], s * l[1], s * l[2], from[0], from[1], from[2], from[3], q);
}

// a ball's member takes the body's position and velocity as they are.
inline void place_ball(State& state, long i) {
  const Index k = state.bodies.first_sphere[i];
  state.spheres.position[k] = state.bodies.position[i];
  state.spheres.velocity[k] = state.bodies.velocity[i];
}

// what a lane leaves for the copy back and the members: the new orientation, its matrix (not
// for balls) and whether the turn was beyond the series.
struct LaneOut {
  alignas(64) double q[4][block], r[3][3][block];
  alignas(64) long beyond[block];
};

// lane functions are forced inline: a call left in an `omp simd` loop keeps it scalar (gcc
// declined to inline general_lane at its two call sites, and the first half ran 2.3x slower).
#define TALUS_LANE [[gnu::always_inline]] inline

// Owed: the last step's second half comes first, in the same lanes: its kick (and, for the
// damped kick that follows, the angular velocity it leaves) are the arithmetic of
// second_half_block in the same order, so the bytes are those of the two passes; one load
// and store of each body a step is saved. undamped, the angular velocity it would leave is
// overwritten below unread, and is not computed.
template <bool Damped, bool Owed, bool Ball>
TALUS_LANE void kicks_and_drift(BodyBlock& k, int j, double dt, double damping) {
  const double h = 0.5 * dt;
  if constexpr (Owed) {
    kick<Damped>(k, j, h, damping);
    if constexpr (Damped && Ball) ball_angular_velocity(k, j);
    if constexpr (Damped && !Ball) lane_angular_velocity(k, j);
  }
  kick<Damped>(k, j, h, damping);
  for (int c = 0; c < 3; ++c) k.x[c][j] += dt * k.v[c][j];
}

template <bool Damped, bool Owed>
TALUS_LANE void general_lane(BodyBlock& k, int j, double dt, double damping, LaneOut& out) {
  auto &l = k.l, &w = k.w, &inverse_inertia = k.inverse_inertia;
  auto& q = k.q;
  auto& r = out.r;
  kicks_and_drift<Damped, Owed, false>(k, j, dt, damping);
  const double l0 = l[0][j], l1 = l[1][j], l2 = l[2][j];
  const double qw = q[0][j], qx = q[1][j], qy = q[2][j], qz = q[3][j];
  const double scale = 0.5 * dt * inverse_inertia[0][j];  // phi / |L|
  const double phi2 = (l0 * l0 + l1 * l1 + l2 * l2) * (scale * scale);
  const double ex = 2 * (qx * qz + qw * qy), ey = 2 * (qy * qz - qw * qx),
               ez = 1 - 2 * (qx * qx + qy * qy);
  const double psi =
      0.5 * (l0 * ex + l1 * ey + l2 * ez) * (inverse_inertia[2][j] - inverse_inertia[0][j]) * dt;
  const HalfTurn a = half_turn_series(phi2), e = half_turn_series(psi * psi);
  const double as = a.sinc * scale;
  const double ax = as * l0, ay = as * l1, az = as * l2;
  const double bw = e.cos, bz = e.sinc * psi;
  double p[4];
  turned(a.cos, ax, ay, az, qw, qx, qy, qz, p);
  const double pw = p[0], px = p[1], py = p[2], pz = p[3];
  const double sw = pw * bw - pz * bz, sx = px * bw + py * bz;
  const double sy = py * bw - px * bz, sz = pz * bw + pw * bz;
  const double n2 = sw * sw + sx * sx + sy * sy + sz * sz;
  // normalisation: the newton step alone, exact to rounding near 1 (where a product of unit
  // quaternions always is). a lane beyond the series or off 1 is redone in scalars from the
  // pose before the drift (free_rotor: the same arithmetic, libm's and the exact inverse where
  // needed), so the vector loop has no square root or division. | not ||: no branch.
  out.beyond[j] = (phi2 >= half_turn_series_limit) | (psi * psi >= half_turn_series_limit) |
                  (std::abs(n2 - 1) >= 1e-8);
  const double inverse = 1.5 - 0.5 * n2;
  const double W = sw * inverse, X = sx * inverse, Y = sy * inverse, Z = sz * inverse;
  out.q[0][j] = W;
  out.q[1][j] = X;
  out.q[2][j] = Y;
  out.q[3][j] = Z;
  const Rotation rotation = rotation_of(W, X, Y, Z);
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c) r[a][c][j] = rotation.m[a][c];
  double body[3];
  for (int c = 0; c < 3; ++c)
    body[c] = (r[0][c][j] * l0 + r[1][c][j] * l1 + r[2][c][j] * l2) * inverse_inertia[c][j];
  for (int c = 0; c < 3; ++c)
    w[c][j] = r[c][0][j] * body[0] + r[c][1][j] * body[1] + r[c][2][j] * body[2];
}

// a ball's lane (is_ball): the kicks and the drift as above; the turn about L alone (the
// body-axis turn of a top is zero for equal moments), and omega = L / I.
template <bool Damped, bool Owed>
TALUS_LANE void ball_lane(BodyBlock& k, int j, double dt, double damping, LaneOut& out) {
  auto& l = k.l;
  auto& q = k.q;
  kicks_and_drift<Damped, Owed, true>(k, j, dt, damping);
  const double scale = 0.5 * dt * k.inverse_inertia[0][j];  // phi / |L|
  const double phi2 = (l[0][j] * l[0][j] + l[1][j] * l[1][j] + l[2][j] * l[2][j]) * (scale * scale);
  const HalfTurn a = half_turn_series(phi2);
  const double s = a.sinc * scale;
  double turned[4];
  const bool far = turn_by<true>(a.cos, s * l[0][j], s * l[1][j], s * l[2][j], q[0][j], q[1][j],
                                 q[2][j], q[3][j], turned);
  out.beyond[j] = (phi2 >= half_turn_series_limit) | far;  // redone as the general lane's
  for (int c = 0; c < 4; ++c) out.q[c][j] = turned[c];
  ball_angular_velocity(k, j);
}

template <bool Damped, bool Owed>
void first_half_block(State& state, long i0, int count, double dt, double damping) {
  BodyArrays& b = state.bodies;
  BodyBlock k;
  auto &x = k.x, &v = k.v, &l = k.l, &w = k.w, &inverse_inertia = k.inverse_inertia;
  auto& q = k.q;
  LaneOut out;
  auto& q_out = out.q;
  auto& r = out.r;
  auto& beyond = out.beyond;
  load_block(b, i0, count, dt, k);
  alignas(64) bool ball[block];
  const int balls = ball_lanes(state, i0, count, ball);
  if (balls == 0) {
#pragma omp simd
    for (int j = 0; j < count; ++j) general_lane<Damped, Owed>(k, j, dt, damping, out);
  } else if (balls == count) {
#pragma omp simd
    for (int j = 0; j < count; ++j) ball_lane<Damped, Owed>(k, j, dt, damping, out);
  } else {  // a block of both kinds (a mixed sample): one lane at a time, each its own kind
    for (int j = 0; j < count; ++j) {
      if (ball[j])
        ball_lane<Damped, Owed>(k, j, dt, damping, out);
      else
        general_lane<Damped, Owed>(k, j, dt, damping, out);
    }
  }
  for (int j = 0; j < count; ++j) {
    const long i = i0 + j;
    double qj[4] = {q_out[0][j], q_out[1][j], q_out[2][j], q_out[3][j]};
    if (beyond[j]) {  // beyond the series or off 1: the scalar turn from the pose before the drift
      const double lj[3] = {l[0][j], l[1][j], l[2][j]};
      const double ij[3] = {inverse_inertia[0][j], inverse_inertia[1][j], inverse_inertia[2][j]};
      for (int c = 0; c < 4; ++c) qj[c] = q[c][j];
      if (ball[j]) {
        ball_rotor(qj, lj, ij[0], dt);
      } else {
        double wj[3];
        free_rotor(qj, lj, ij, dt);
        const Rotation rotation = rotation_of(qj[0], qj[1], qj[2], qj[3]);
        angular_velocity_from(rotation, ij, lj, wj);
        for (int c = 0; c < 3; ++c) w[c][j] = wj[c];
        for (int a = 0; a < 3; ++a)
          for (int c = 0; c < 3; ++c) r[a][c][j] = rotation.m[a][c];
      }
    }
    for (int c = 0; c < 3; ++c) {
      b.position[i][c] = x[c][j];
      b.velocity[i][c] = v[c][j];
      b.angular_momentum[i][c] = l[c][j];
      b.angular_velocity[i][c] = w[c][j];
    }
    b.orientation[i] = Quat(qj[0], qj[1], qj[2], qj[3]);
  }
  // the members. in the usual block every body has as many members as the first, stored one
  // body after the other: then each member slot is one vector loop over the block's bodies.
  if (balls == count) {
    for (int j = 0; j < count; ++j) place_ball(state, i0 + j);
    return;
  }
  SphereArrays& s = state.spheres;
  const Index members = b.sphere_count[i0], first = b.first_sphere[i0];
  bool uniform = true;
  for (int j = 0; j < count; ++j)
    uniform = uniform && b.sphere_count[i0 + j] == members &&
              b.first_sphere[i0 + j] == first + static_cast<Index>(j) * members;
  if (!uniform || balls > 0) {
    for (int j = 0; j < count; ++j) {
      if (ball[j]) {
        place_ball(state, i0 + j);
        continue;
      }
      Rotation rotation;
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c) rotation.m[a][c] = r[a][c][j];
      place_body_members(state, i0 + j, rotation);
    }
    return;
  }
  for (Index m = 0; m < members; ++m) {
    alignas(64) double o[3][block], sx[3][block], sv[3][block];
    for (int j = 0; j < count; ++j)
      for (int c = 0; c < 3; ++c) o[c][j] = s.offset[first + j * members + m][c];
#pragma omp simd
    for (int j = 0; j < count; ++j) {
      double arm[3];
      for (int c = 0; c < 3; ++c)
        arm[c] = r[c][0][j] * o[0][j] + r[c][1][j] * o[1][j] + r[c][2][j] * o[2][j];
      for (int c = 0; c < 3; ++c) sx[c][j] = x[c][j] + arm[c];
      sv[0][j] = v[0][j] + (w[1][j] * arm[2] - w[2][j] * arm[1]);
      sv[1][j] = v[1][j] + (w[2][j] * arm[0] - w[0][j] * arm[2]);
      sv[2][j] = v[2][j] + (w[0][j] * arm[1] - w[1][j] * arm[0]);
    }
    for (int j = 0; j < count; ++j) {
      const Index k = first + j * members + m;
      for (int c = 0; c < 3; ++c) {
        s.position[k][c] = sx[c][j];
        s.velocity[k][c] = sv[c][j];
      }
    }
  }
}

// the second half in blocks, as the first.
template <bool Damped>
void second_half_block(State& state, long i0, int count, double dt, double damping) {
  BodyArrays& b = state.bodies;
  BodyBlock k;
  auto &v = k.v, &l = k.l, &w = k.w;
  load_block(b, i0, count, dt, k);
  const double h = 0.5 * dt;
  alignas(64) bool ball[block];
  const int balls = ball_lanes(state, i0, count, ball);
  if (balls == 0) {
#pragma omp simd
    for (int j = 0; j < count; ++j) {
      kick<Damped>(k, j, h, damping);
      lane_angular_velocity(k, j);
    }
  } else if (balls == count) {
#pragma omp simd
    for (int j = 0; j < count; ++j) {
      kick<Damped>(k, j, h, damping);
      ball_angular_velocity(k, j);
    }
  } else {
    for (int j = 0; j < count; ++j) {
      kick<Damped>(k, j, h, damping);
      if (ball[j])
        ball_angular_velocity(k, j);
      else
        lane_angular_velocity(k, j);
    }
  }
  for (int j = 0; j < count; ++j) {
    const long i = i0 + j;
    for (int c = 0; c < 3; ++c) {
      b.velocity[i][c] = v[c][j];
      b.angular_momentum[i][c] = l[c][j];
      b.angular_velocity[i][c] = w[c][j];
    }
  }
}

// whole blocks of bodies in parallel, in order, each thread a range of blocks that follows the
// threads' times (thread_split.h); every body's arithmetic is its own, so the split changes no
// result.
template <class Block>
void over_blocks(ThreadSplit& split, long n, const Block& run_block) {
  const long blocks = (n + block - 1) / block;
  split_for(split, blocks, [&](long from, long to) {
    for (long k = from; k < to; ++k) {
      const long i0 = k * block;
      run_block(i0, static_cast<int>(std::min<long>(block, n - i0)));
    }
  });
}

template <bool Damped, bool Owed>
void first_half(State& state, double dt, double damping) {
  over_blocks(
      state.splits.first_half, static_cast<long>(state.bodies.size()),
      [&](long i0, int count) { first_half_block<Damped, Owed>(state, i0, count, dt, damping); });
}

template <bool Damped>
void second_half(State& state, double dt, double damping) {
  over_blocks(
      state.splits.second_half, static_cast<long>(state.bodies.size()),
      [&](long i0, int count) { second_half_block<Damped>(state, i0, count, dt, damping); });
}

}  // namespace

void integrate_first_half(State& state, double dt, double numerical_damping) {
  if (numerical_damping == 0)
    first_half<false, false>(state, dt, 0);
  else
    first_half<true, false>(state, dt, numerical_damping);
}

void integrate_second_and_first_half(State& state, double dt, double numerical_damping) {
  if (numerical_damping == 0)
    first_half<false, true>(state, dt, 0);
  else
    first_half<true, true>(state, dt, numerical_damping);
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
    if (is_ball(state.bodies, state.spheres, i)) {
      place_ball(state, i);
      continue;
    }
    double q[4];
    load(state.bodies.orientation[i], q);
    place_body_members(state, i, rotation_of(q[0], q[1], q[2], q[3]));
  }
}

}  // namespace talus
