#include "engine/integrate.h"

#include <cmath>

#include "engine/rotation.h"

namespace talus {
namespace {

Vec3 damped(const Vec3& force, const Vec3& velocity, double damping) {
  if (damping == 0) return force;
  Vec3 out;
  for (int c = 0; c < 3; ++c) {
    const double sign =
        force[c] * velocity[c] > 0 ? 1.0 : (force[c] * velocity[c] < 0 ? -1.0 : 0.0);
    out[c] = force[c] * (1 - damping * sign);
  }
  return out;
}

// the body z axis in the flume frame: the third column of q's rotation matrix.
Vec3 body_axis(const Quat& q) {
  return {2 * (q.x() * q.z() + q.w() * q.y()), 2 * (q.y() * q.z() - q.w() * q.x()),
          1 - 2 * (q.x() * q.x() + q.y() * q.y())};
}

void free_rotor(Quat& q, const Vec3& momentum, const Vec3& inertia, double dt) {
  // every template is a symmetric top about body z (members on one axis): the exact flow is a
  // turn about L at |L| / I1 composed with a turn about the body axis at pi_3 (1/I3 - 1/I1).
  // each turn as a quaternion (cos phi, sin phi axis) with phi half its angle.
  const double scale = 0.5 * dt / inertia.x();  // phi / |L|
  const HalfTurn a = half_turn(momentum.squaredNorm() * scale * scale);
  const Quat about_momentum(a.cos, a.sinc * scale * momentum.x(), a.sinc * scale * momentum.y(),
                            a.sinc * scale * momentum.z());
  const double psi = 0.5 * momentum.dot(body_axis(q)) * (1 / inertia.z() - 1 / inertia.x()) * dt;
  const HalfTurn b = half_turn(psi * psi);
  q = normalized(multiply(multiply(about_momentum, q), Quat(b.cos, 0, 0, b.sinc * psi)));
}

// omega = R I^-1 R^T L, from the matrix once per body (15 flops against 30 for quaternions).
Vec3 angular_velocity_from(const Rotation& rotation, const Vec3& inertia, const Vec3& momentum) {
  return rotation.apply(rotation.apply_inverse(momentum).cwiseQuotient(inertia));
}

void place_body_members(State& state, long i, const Rotation& rotation) {
  const BodyArrays& b = state.bodies;
  SphereArrays& s = state.spheres;
  const Index end = b.first_sphere[i] + b.sphere_count[i];
  for (Index k = b.first_sphere[i]; k < end; ++k) {
    const Vec3 arm = rotation.apply(s.offset[k]);
    s.position[k] = b.position[i] + arm;
    s.velocity[k] = b.velocity[i] + b.angular_velocity[i].cross(arm);
  }
}

}  // namespace

void integrate_first_half(State& state, double dt, double numerical_damping) {
  BodyArrays& b = state.bodies;
  const long n = static_cast<long>(b.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    b.velocity[i] += (0.5 * dt / b.mass[i]) * damped(b.force[i], b.velocity[i], numerical_damping);
    b.angular_momentum[i] +=
        0.5 * dt * damped(b.torque[i], b.angular_velocity[i], numerical_damping);
    b.position[i] += dt * b.velocity[i];
    free_rotor(b.orientation[i], b.angular_momentum[i], b.inertia[i], dt);
    const Rotation rotation = rotation_of(b.orientation[i]);
    b.angular_velocity[i] = angular_velocity_from(rotation, b.inertia[i], b.angular_momentum[i]);
    place_body_members(state, i, rotation);
  }
}

void integrate_second_half(State& state, double dt, double numerical_damping) {
  BodyArrays& b = state.bodies;
  const long n = static_cast<long>(b.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) {
    b.velocity[i] += (0.5 * dt / b.mass[i]) * damped(b.force[i], b.velocity[i], numerical_damping);
    b.angular_momentum[i] +=
        0.5 * dt * damped(b.torque[i], b.angular_velocity[i], numerical_damping);
    b.angular_velocity[i] =
        angular_velocity_from(rotation_of(b.orientation[i]), b.inertia[i], b.angular_momentum[i]);
  }
}

void place_members(State& state) {
  const long n = static_cast<long>(state.bodies.size());
  for (long i = 0; i < n; ++i)
    place_body_members(state, i, rotation_of(state.bodies.orientation[i]));
}

}  // namespace talus
