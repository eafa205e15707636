#include "engine/clump_template.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace talus {
namespace {

struct RevolutionIntegrals {
  double volume = 0;        // int pi rho^2 dz
  double first_moment = 0;  // int pi rho^2 z dz
  double axial = 0;         // int pi rho^4 / 2 dz        (inertia about the axis / density)
  double quartic = 0;       // int pi rho^4 / 4 dz
  double second = 0;        // int pi rho^2 z^2 dz
};

// squared radius of the union's cross-section at height z.
double union_radius_squared(const std::vector<double>& radius, const std::vector<double>& axis,
                            double z) {
  double best = 0;
  for (size_t k = 0; k < radius.size(); ++k) {
    best = std::max(best, radius[k] * radius[k] - (z - axis[k]) * (z - axis[k]));
  }
  return best;
}

RevolutionIntegrals integrate_union(const std::vector<double>& radius,
                                    const std::vector<double>& axis) {
  // breakpoints: sphere ends and the heights where two profiles cross, so that each piece is
  // one polynomial (degree <= 6) and 4-point gauss-legendre is exact on it.
  std::vector<double> cuts;
  for (size_t k = 0; k < radius.size(); ++k) {
    cuts.push_back(axis[k] - radius[k]);
    cuts.push_back(axis[k] + radius[k]);
    for (size_t l = k + 1; l < radius.size(); ++l) {
      const double gap = axis[l] - axis[k];
      if (std::abs(gap) > 0) {
        // r_k^2 - (z-a_k)^2 = r_l^2 - (z-a_l)^2 is linear in z.
        const double z = (radius[k] * radius[k] - radius[l] * radius[l] + axis[l] * axis[l] -
                          axis[k] * axis[k]) /
                         (2 * gap);
        cuts.push_back(z);
      }
    }
  }
  std::sort(cuts.begin(), cuts.end());
  const double lo = cuts.front(), hi = cuts.back();
  const double nodes[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                           0.8611363115940526};
  const double weights[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                             0.3478548451374538};
  RevolutionIntegrals sum;
  const double pi = std::numbers::pi;
  for (size_t c = 0; c + 1 < cuts.size(); ++c) {
    const double a = std::max(cuts[c], lo), b = std::min(cuts[c + 1], hi);
    if (b <= a) continue;
    const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
    for (int q = 0; q < 4; ++q) {
      const double z = mid + half * nodes[q];
      const double r2 = union_radius_squared(radius, axis, z);
      const double w = weights[q] * half;
      sum.volume += w * pi * r2;
      sum.first_moment += w * pi * r2 * z;
      sum.axial += w * pi * r2 * r2 / 2;
      sum.quartic += w * pi * r2 * r2 / 4;
      sum.second += w * pi * r2 * z * z;
    }
  }
  return sum;
}

}  // namespace

// in closed form, not by the union's quadrature: the offset is then exactly zero and the three
// moments exactly equal, which is what lets the integrator take a sphere as a ball (integrate.cpp).
ClumpTemplate sphere_template() {
  ClumpTemplate t;
  t.name = "sphere";
  t.member_radius = {0.5};
  t.member_offset = {Vec3(0, 0, 0)};
  t.volume = std::numbers::pi / 6;
  const double moment = std::numbers::pi / 60;  // 2/5 m r^2 with m = pi/6, r = 1/2
  t.inertia_per_density = Vec3(moment, moment, moment);
  t.bounding_radius = 0.5;
  return t;
}

ClumpTemplate node_template() {
  ClumpTemplate t = sphere_template();
  t.name = "node";
  t.touches_own_shape = false;
  return t;
}

ClumpTemplate dyad_template() {
  return collinear_template("dyad", {1.0, 1.0}, {-0.5, 0.5});
}

ClumpTemplate collinear_template(std::string name, const std::vector<double>& radius,
                                 const std::vector<double>& axis_position) {
  if (radius.empty() || radius.size() != axis_position.size()) {
    throw std::invalid_argument("clump template '" + name + "': radius and position counts differ");
  }
  std::vector<size_t> order(radius.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return axis_position[a] < axis_position[b]; });
  for (size_t k = 0; k + 1 < order.size(); ++k) {
    const size_t a = order[k], b = order[k + 1];
    if (axis_position[b] - axis_position[a] >= radius[a] + radius[b]) {
      throw std::invalid_argument("clump template '" + name + "': members do not overlap");
    }
  }
  const RevolutionIntegrals raw = integrate_union(radius, axis_position);
  const double centre = raw.first_moment / raw.volume;
  // scale lengths so that the union's volume equals a unit-diameter sphere's (pi/6).
  const double scale = std::cbrt((std::numbers::pi / 6) / raw.volume);
  const double s5 = std::pow(scale, 5);
  ClumpTemplate t;
  t.name = std::move(name);
  t.volume = raw.volume * scale * scale * scale;
  const double perpendicular = raw.quartic + raw.second - centre * centre * raw.volume;
  t.inertia_per_density = Vec3(perpendicular * s5, perpendicular * s5, raw.axial * s5);
  for (size_t k = 0; k < radius.size(); ++k) {
    t.member_radius.push_back(radius[k] * scale);
    t.member_offset.push_back(Vec3(0, 0, (axis_position[k] - centre) * scale));
    t.bounding_radius =
        std::max(t.bounding_radius, (std::abs(axis_position[k] - centre) + radius[k]) * scale);
  }
  return t;
}

}  // namespace talus
