#include "engine/integrate.h"

#include <cmath>

namespace talus {
namespace {

Vec3 damped(const Vec3& force, const Vec3& velocity, double damping) {
  if (damping == 0) return force;
  Vec3 out;
  for (int c = 0; c < 3; ++c) {
    const double sign = force[c] * velocity[c] > 0 ? 1.0 : (force[c] * velocity[c] < 0 ? -1.0 : 0.0);
    out[c] = force[c] * (1 - damping * sign);
  }
  return out;
}

// exact flow of the free rotor about one principal axis for time tau: the body turns by
// theta = tau pi_k / I_k about axis k and its body-frame momentum turns by -theta.
void rotate_about_axis(Quat& q, Vec3& body_momentum, const Vec3& inertia, int axis, double tau) {
  const double theta = tau * body_momentum[axis] / inertia[axis];
  if (theta == 0) return;
  const double c = std::cos(0.5 * theta), s = std::sin(0.5 * theta);
  Vec3 imaginary = Vec3::Zero();
  imaginary[axis] = s;
  q = q * Quat(c, imaginary.x(), imaginary.y(), imaginary.z());
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  const double ct = std::cos(theta), st = std::sin(theta);
  const double pi_i = body_momentum[i], pi_j = body_momentum[j];
  body_momentum[i] = ct * pi_i + st * pi_j;
  body_momentum[j] = -st * pi_i + ct * pi_j;
}

void free_rotor(Quat& q, const Vec3& momentum, const Vec3& inertia, double dt) {
  Vec3 body = q.conjugate() * momentum;
  rotate_about_axis(q, body, inertia, 2, 0.5 * dt);
  rotate_about_axis(q, body, inertia, 1, 0.5 * dt);
  rotate_about_axis(q, body, inertia, 0, dt);
  rotate_about_axis(q, body, inertia, 1, 0.5 * dt);
  rotate_about_axis(q, body, inertia, 2, 0.5 * dt);
  q.normalize();
}

void place_body_members(State& state, long i) {
  const BodyArrays& b = state.bodies;
  SphereArrays& s = state.spheres;
  const Index end = b.first_sphere[i] + b.sphere_count[i];
  for (Index k = b.first_sphere[i]; k < end; ++k) {
    const Vec3 arm = b.orientation[i] * s.offset[k];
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
    b.angular_velocity[i] =
        angular_velocity_of(b.orientation[i], b.inertia[i], b.angular_momentum[i]);
    place_body_members(state, i);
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
        angular_velocity_of(b.orientation[i], b.inertia[i], b.angular_momentum[i]);
  }
}

void place_members(State& state) {
  const long n = static_cast<long>(state.bodies.size());
  for (long i = 0; i < n; ++i) place_body_members(state, i);
}

}  // namespace talus
