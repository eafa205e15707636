#include "engine/time_step.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/contact_law.h"

namespace talus {

double contact_time_scale(const Model& model, const ClumpTemplate& shape, double diameter,
                          const std::vector<WallMaterial>& walls) {
  const double mass = model.grain.density * shape.volume * diameter * diameter * diameter;
  double smallest_member = shape.member_radius[0];
  for (double r : shape.member_radius) smallest_member = std::min(smallest_member, r);
  const double d = 2 * smallest_member * diameter;  // member sphere diameter, m
  const double k = model.grain.young_modulus * d;
  double scale = std::sqrt(0.5 * mass / series_stiffness(k, k));
  for (const WallMaterial& w : walls) {
    scale = std::min(scale, std::sqrt(mass / series_stiffness(k, w.young_modulus * d)));
  }
  return scale;
}

TimeStep choose_time_step(double contact_time, double dt_factor, double interval) {
  if (!(dt_factor > 0) || !(interval > 0))
    throw std::invalid_argument("time step inputs must be > 0");
  const double raw = dt_factor * contact_time;
  const long steps = std::max(1L, static_cast<long>(std::ceil(interval / raw - 1e-9)));
  return {interval / static_cast<double>(steps), contact_time, steps};
}

}  // namespace talus
