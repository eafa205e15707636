#include "engine/restitution.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/contact_law.h"

namespace talus {

// overlap x(t) of x'' + 2 zeta x' + x = 0, x(0) = 0, x'(0) = 1; the force is proportional to
// x + 2 zeta x' and the collision ends at its first zero for t > 0.
ClampedCollision clamped_collision(double zeta) {
  if (!(zeta >= 0)) throw std::invalid_argument("damping ratio must be >= 0");
  if (zeta == 0) return {1.0, std::numbers::pi};
  const double critical_band = 1e-7;
  if (std::abs(zeta - 1) < critical_band) {
    // x = t e^-t, x' = (1 - t) e^-t; force zero at t = 2.
    return {std::exp(-2.0), 2.0};
  }
  if (zeta < 1) {
    const double w = std::sqrt(1 - zeta * zeta);
    // x' = e^(-zeta t)(cos wt - zeta/w sin wt); force zero where tan wt = -2 zeta w / (1 - 2
    // zeta^2).
    const double phase = std::numbers::pi - std::atan2(2 * zeta * w, 1 - 2 * zeta * zeta);
    const double t = phase / w;
    const double speed = std::exp(-zeta * t) * (std::cos(phase) - zeta / w * std::sin(phase));
    return {-speed, t};
  }
  const double big = std::sqrt(zeta * zeta - 1);
  const double s1 = -zeta + big, s2 = -zeta - big;  // both negative
  // x = (e^(s1 t) - e^(s2 t)) / (2 big); force zero where e^((s1-s2)t) = (1+2 zeta s2)/(1+2 zeta
  // s1).
  const double t = std::log((1 + 2 * zeta * s2) / (1 + 2 * zeta * s1)) / (s1 - s2);
  const double speed = (s1 * std::exp(s1 * t) - s2 * std::exp(s2 * t)) / (2 * big);
  return {-speed, t};
}

double damping_ratio_for_restitution(double restitution) {
  if (!(restitution > 0 && restitution <= 1)) {
    throw std::invalid_argument("restitution must be in (0, 1], got " +
                                std::to_string(restitution));
  }
  if (restitution == 1) return 0;
  // epsilon(zeta) falls monotonically from 1 to 0; bisect on zeta in a bracket grown upward.
  double lo = 0, hi = 1;
  while (clamped_collision(hi).restitution > restitution) hi *= 2;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (clamped_collision(mid).restitution > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// in units of omega0 and the approach speed: x the overlap, u its rate (closing > 0), the force
// per unit m_eff omega0^2 is max(0, x + 2 zeta u w) as contact_force_in_place has it.
double stepped_restitution(double zeta, double h, double phase) {
  double x = -phase * h, u = 1, a = 0;
  bool touched = false;
  for (long n = 0; n < 1000000; ++n) {
    const double half = u + 0.5 * h * a;  // the first kick
    x += h * half;                        // the drift
    a = 0;
    if (x > 0) {
      touched = true;
      const double weight = dashpot_weight(x, half * h);
      a = -std::max(0.0, x + 2 * zeta * half * weight);
    }
    u = half + 0.5 * h * a;  // the second kick
    // apart, or the clamp holding while the surfaces separate: nothing pulls them back.
    if (touched && a == 0 && u < 0) return -u;
  }
  return std::nan("");
}

double stepped_restitution(double zeta, double h) {
  constexpr int phases = 16;
  double sum = 0;
  for (int i = 0; i < phases; ++i) sum += stepped_restitution(zeta, h, (i + 0.5) / phases);
  return sum / phases;
}

double stepped_damping_ratio(double restitution, double h) {
  const double continuous = damping_ratio_for_restitution(restitution);
  if (h == 0 || restitution == 1) return continuous;
  // the half-step dashpot damps more than the continuous one, so the root lies below the
  // clamped collision's ratio; far above it the explicit step turns unstable (2 zeta h ~ 1 at
  // eps 0.1, h 0.2: rebounds of 30 and more), so the bracket never grows far past it.
  double lo = 0, hi = continuous;
  while (stepped_restitution(hi, h) > restitution && hi < 1.5 * continuous) hi *= 1.05;
  for (int i = 0; i < 60 && hi - lo > 1e-12 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (stepped_restitution(mid, h) > restitution ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

DampingTable damping_table(double restitution, bool stepped) {
  DampingTable table;
  const double continuous = damping_ratio_for_restitution(restitution);
  for (int i = 0; i < DampingTable::nodes; ++i)
    table.ratio[i] =
        stepped ? stepped_damping_ratio(restitution, i * DampingTable::h_step) : continuous;
  return table;
}

}  // namespace talus
