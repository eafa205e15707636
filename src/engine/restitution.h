#pragma once
// the linear spring-dashpot normal law with the no-attraction clamp F_n = max(0, k d - g v_n):
// an isolated head-on collision ends when the force vanishes, before the overlap does
// (schwager & poeschel 2007), so the rebound differs from the textbook exp(-beta pi / omega).
// everything here is in units of the undamped frequency omega0 = sqrt(k / m_eff): the damping
// ratio zeta = beta / omega0 (gamma_n = 2 zeta sqrt(k m_eff)) depends on epsilon alone.

namespace talus {

struct ClampedCollision {
  double restitution;  // rebound / approach speed
  double duration;     // time the force is non-zero, in units of 1 / omega0
};

// the collision of the clamped law for a damping ratio zeta >= 0, in all three regimes
// (under-damped, critical, over-damped).
ClampedCollision clamped_collision(double damping_ratio);

// the damping ratio that makes the clamped collision rebound at restitution in (0, 1];
// epsilon below exp(-2) ~ 0.135 needs zeta > 1 (over-damped). throws outside (0, 1].
double damping_ratio_for_restitution(double restitution);

}  // namespace talus
