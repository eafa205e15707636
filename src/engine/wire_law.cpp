#include "engine/wire_law.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace talus {
namespace {

// the curve's strains as the law runs them: a double twist's after the first point scaled by
// lambda_eps.
std::vector<double> mapped_strains(const WireSpec& spec) {
  std::vector<double> e;
  for (size_t i = 0; i < spec.curve.size(); ++i) {
    const double scale = spec.double_twist && i > 0 ? spec.twist.lambda_eps : 1.0;
    e.push_back(spec.curve[i].strain * scale);
  }
  return e;
}

std::string point_text(std::string_view name, size_t i, const StrainStress& p) {
  std::ostringstream out;
  out << name << ".curve[" << i << "] = (strain " << p.strain << ", stress " << p.stress << " Pa)";
  return out.str();
}

}  // namespace

std::string wire_spec_error(const WireSpec& spec, std::string_view name) {
  std::ostringstream out;
  if (!(spec.diameter > 0) || !std::isfinite(spec.diameter)) {
    out << name << ".diameter = " << spec.diameter << " m: a wire's diameter must be > 0";
    return out.str();
  }
  if (spec.curve.empty()) {
    out << name << ".curve is empty: give one or more (strain, stress) points after (0, 0)";
    return out.str();
  }
  for (size_t i = 0; i < spec.curve.size(); ++i) {
    const StrainStress& p = spec.curve[i];
    if (!std::isfinite(p.strain) || !std::isfinite(p.stress)) {
      out << point_text(name, i, p) << ": not a finite number";
      return out.str();
    }
    if (i == 0 && !(p.strain > 0 && p.stress > 0)) {
      out << point_text(name, i, p)
          << ": the first point must have strain > 0 and stress > 0 ((0, 0) is implied)";
      return out.str();
    }
    if (i > 0 && !(p.strain > spec.curve[i - 1].strain)) {
      out << point_text(name, i, p) << ": strains must increase strictly (the point before has "
          << spec.curve[i - 1].strain << ")";
      return out.str();
    }
    if (i > 0 && p.stress < spec.curve[i - 1].stress) {
      out << point_text(name, i, p) << ": stresses must not decrease (the point before has "
          << spec.curve[i - 1].stress << " Pa)";
      return out.str();
    }
  }
  if (!spec.double_twist) return "";
  const DoubleTwist& t = spec.twist;
  if (!(t.lambda_eps > 0 && t.lambda_eps <= 1)) {
    out << name << ".lambda_eps = " << t.lambda_eps << ": must lie in (0, 1]";
    return out.str();
  }
  if (!(t.lambda_k >= 0 && t.lambda_k <= 1)) {
    out << name << ".lambda_k = " << t.lambda_k << ": must lie in [0, 1]";
    return out.str();
  }
  if (!(t.poisson > -1 && t.poisson < 0.5)) {
    out << name << ".poisson = " << t.poisson << ": must lie in (-1, 0.5)";
    return out.str();
  }
  const std::vector<double> e = mapped_strains(spec);
  for (size_t i = 1; i < e.size(); ++i) {
    if (!(e[i] > e[i - 1])) {
      out << name << ".lambda_eps = " << t.lambda_eps << " maps "
          << point_text(name, i, spec.curve[i]) << " to strain " << e[i]
          << ", not above the point before (" << e[i - 1]
          << "): the double twist's strains must still increase";
      return out.str();
    }
  }
  return "";
}

WireTable wire_table(const std::vector<WireSpec>& specs) {
  WireTable t;
  t.curves = static_cast<int>(specs.size());
  for (const WireSpec& spec : specs)
    t.points = std::max(t.points, static_cast<int>(spec.curve.size()) + 1);
  const size_t cells = static_cast<size_t>(t.curves) * t.points;
  t.strain.assign(cells, 0);
  t.stress.assign(cells, 0);
  t.slope.assign(cells, 0);
  t.work_density.assign(cells, 0);
  for (int c = 0; c < t.curves; ++c) {
    const WireSpec& spec = specs[c];
    const std::vector<double> mapped = mapped_strains(spec);
    double* e = t.strain.data() + static_cast<size_t>(c) * t.points;
    double* s = t.stress.data() + static_cast<size_t>(c) * t.points;
    double* k = t.slope.data() + static_cast<size_t>(c) * t.points;
    double* w = t.work_density.data() + static_cast<size_t>(c) * t.points;
    const int own = static_cast<int>(spec.curve.size()) + 1;
    for (int j = 1; j < t.points; ++j) {
      const size_t i = static_cast<size_t>(std::min(j, own - 1) - 1);
      e[j] = mapped[i];
      s[j] = spec.curve[i].stress;
    }
    for (int j = 0; j + 1 < own; ++j) k[j] = (s[j + 1] - s[j]) / (e[j + 1] - e[j]);
    for (int j = 1; j < t.points; ++j)
      w[j] = w[j - 1] + 0.5 * (s[j] + s[j - 1]) * (e[j] - e[j - 1]);
    t.modulus.push_back(s[1] / e[1]);
    t.last_strain.push_back(e[t.points - 1]);
  }
  return t;
}

double wire_force_area(const WireSpec& spec, double rest_length) {
  const double d = spec.diameter;
  const double area = std::numbers::pi * d * d / 4;
  if (!spec.double_twist) return area;
  const double modulus = spec.curve.front().stress / spec.curve.front().strain;  // E_0, Pa
  const double single = area * modulus / rest_length;                            // k_S, N/m
  const double a = std::atan(rest_length / (3 * std::numbers::pi * d));
  const double tan_a = std::tan(a);
  const double helix =
      modulus * d /
      (48 * std::cos(a) * (41.0 / 9.0 * (1 + spec.twist.poisson) + 17.0 / 4.0 * tan_a * tan_a));
  const double lk = spec.twist.lambda_k;
  const double twisted = 2 * (lk * helix + (1 - lk) * single);  // k_D, N/m
  return area * twisted / single;
}

double wire_envelope_stress(const WireTable& table, int curve, double strain) {
  WireState fresh;  // never loaded: the step is on the curve for any strain up to the last
  const double e = std::min(strain, table.last_strain[curve]);
  return e > 0 ? wire_step(table, curve, 1.0, e, fresh) : 0.0;
}

double wire_plastic_work(const WireTable& table, int curve, double area, double rest_length,
                         double largest_strain) {
  const int n = table.points;
  const double* e = table.strain.data() + static_cast<long>(curve) * n;
  const double* s = table.stress.data() + static_cast<long>(curve) * n;
  const double* k = table.slope.data() + static_cast<long>(curve) * n;
  const double* w = table.work_density.data() + static_cast<long>(curve) * n;
  const double top = std::clamp(largest_strain, 0.0, table.last_strain[curve]);
  int j = 0;
  for (int i = 1; i < n - 1; ++i) j += top > e[i];
  const double x = top - e[j];
  const double stress = s[j] + x * k[j];
  const double under = w[j] + s[j] * x + 0.5 * k[j] * x * x;  // Pa
  const double elastic = 0.5 * stress * stress / table.modulus[curve];
  return std::max(0.0, under - elastic) * area * rest_length;
}

}  // namespace talus
