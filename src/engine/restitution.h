#pragma once
#include <array>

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

// the same collision as the engine steps it (integrate.h, contact_law.h): velocity verlet at
// h = omega0 dt, the dashpot on the half-step velocity, weighted on a touch's first step by
// the part of the kick it acted over (dashpot_weight). the touch starts `phase` of a step after
// the last evaluation before it (phase in (0, 1]). nan when it does not end within 10^6 steps.
double stepped_restitution(double damping_ratio, double h, double phase);

// the mean rebound of stepped_restitution over 16 evenly spaced touch phases: a flow's touches
// fall anywhere within a step.
double stepped_restitution(double damping_ratio, double h);

// the damping ratio whose stepped collision rebounds at `restitution` on average over the
// phases, at h = omega0 dt; at h = 0 the clamped collision's.
double stepped_damping_ratio(double restitution, double h);

// the damping ratio a pair needs, by h = omega0 dt, for one restitution: solved at nodes
// 0, h_step, ... h_top and interpolated linearly between (the ratio is nearly linear in h:
// the interpolation error is below 5e-4 of it, measured 1.3e-4); h above h_top takes h_top's.
struct DampingTable {
  static constexpr int nodes = 101;
  static constexpr double h_top = 1.0;
  static constexpr double h_step = h_top / (nodes - 1);
  std::array<double, nodes> ratio{};

  double at(double h) const {
    const double place = (h < h_top ? h : h_top) / h_step;
    const int i = place < nodes - 1 ? static_cast<int>(place) : nodes - 2;
    const double t = place - i;
    return ratio[i] + t * (ratio[i + 1] - ratio[i]);
  }
};

// stepped: the ratios of stepped_damping_ratio; else the clamped collision's at every h (the
// continuous law's, as yade's ViscElMat).
DampingTable damping_table(double restitution, bool stepped);

}  // namespace talus
