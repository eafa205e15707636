#include "campaign/statistics.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <limits>

namespace talus::campaign {

double t95(double dof) {
  return boost::math::quantile(boost::math::students_t(dof), 0.975);
}

Statistics describe(const std::vector<double>& values) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> x;
  for (double v : values)
    if (!std::isnan(v)) x.push_back(v);
  Statistics s;
  s.n = x.size();
  if (x.empty()) return {0, nan, nan, nan, nan, nan, nan};
  // two passes in a fixed order: the same sums, so the same bytes, however the cases ran.
  double sum = 0;
  for (double v : x) sum += v;
  s.mean = sum / static_cast<double>(s.n);
  s.min = *std::min_element(x.begin(), x.end());
  s.max = *std::max_element(x.begin(), x.end());
  if (s.n < 2) {
    s.sd = s.ci95_half = s.cv = nan;
    return s;
  }
  double squares = 0;
  for (double v : x) squares += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(squares / static_cast<double>(s.n - 1));
  s.ci95_half = t95(static_cast<double>(s.n - 1)) * s.sd / std::sqrt(static_cast<double>(s.n));
  s.cv = s.mean != 0 ? s.sd / std::abs(s.mean) : nan;
  return s;
}

Difference welch(const Statistics& a, const Statistics& b) {
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  const double d = a.mean - b.mean;
  if (a.n < 2 || b.n < 2) return {d, nan, nan, nan};
  const double va = a.sd * a.sd / static_cast<double>(a.n);
  const double vb = b.sd * b.sd / static_cast<double>(b.n);
  if (va + vb == 0) return {d, d, d, nan};
  const double dof =
      (va + vb) * (va + vb) /
      (va * va / static_cast<double>(a.n - 1) + vb * vb / static_cast<double>(b.n - 1));
  const double half = t95(std::max(1.0, std::floor(dof))) * std::sqrt(va + vb);
  return {d, d - half, d + half, dof};
}

}  // namespace talus::campaign
