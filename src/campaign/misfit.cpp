#include "campaign/misfit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace talus::campaign {
namespace {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

// a standard normal from two uniforms in (0, 1] (box-muller, the cosine branch).
double normal(std::mt19937_64& rng) {
  const auto uniform = [&] { return (static_cast<double>(rng() >> 11) + 1) * 0x1.0p-53; };
  const double u1 = uniform(), u2 = uniform();
  return std::sqrt(-2 * std::log(u1)) * std::cos(2 * std::numbers::pi * u2);
}

// student's t with a whole number of degrees of freedom: z / sqrt(chi^2 / dof).
double student_t(std::mt19937_64& rng, std::size_t dof) {
  const double z = normal(rng);
  double chi2 = 0;
  for (std::size_t k = 0; k < dof; ++k) {
    const double x = normal(rng);
    chi2 += x * x;
  }
  return z / std::sqrt(chi2 / static_cast<double>(dof));
}

}  // namespace

Spread own_spread(const Statistics& s) {
  if (s.n < 2 || !(s.sd > 0)) return {nan, 0};
  return {s.sd, s.n - 1};
}

Spread pooled_spread(const std::vector<Statistics>& points) {
  double sum = 0;
  std::size_t dof = 0;
  for (const Statistics& s : points) {
    if (s.n < 2 || std::isnan(s.sd)) continue;
    sum += static_cast<double>(s.n - 1) * s.sd * s.sd;
    dof += s.n - 1;
  }
  if (dof == 0 || !(sum > 0)) return {nan, 0};
  return {std::sqrt(sum / static_cast<double>(dof)), dof};
}

double z_score(double mean, const Spread& spread, double target) {
  if (spread.dof == 0 || !(spread.sd > 0)) return nan;
  return (mean - target) / spread.sd;
}

double misfit(const std::vector<double>& z) {
  if (z.empty()) return nan;
  double sum = 0;
  for (double x : z) sum += x * x;  // a NaN z makes the sum NaN
  return sum / static_cast<double>(z.size());
}

std::vector<double> misfit_draws(const std::vector<Statistics>& stats,
                                 const std::vector<Spread>& spreads,
                                 const std::vector<double>& targets, int draws,
                                 std::uint64_t seed) {
  std::vector<double> z(stats.size());
  for (std::size_t m = 0; m < stats.size(); ++m)
    z[m] = z_score(stats[m].mean, spreads[m], targets[m]);
  if (std::isnan(misfit(z))) return std::vector<double>(static_cast<std::size_t>(draws), nan);
  std::mt19937_64 rng(seed);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(draws));
  for (int d = 0; d < draws; ++d) {
    for (std::size_t m = 0; m < stats.size(); ++m) {
      const Spread& s = spreads[m];
      const double t = student_t(rng, std::min<std::size_t>(s.dof, 100));
      const double mean = stats[m].mean + s.sd / std::sqrt(static_cast<double>(stats[m].n)) * t;
      z[m] = (mean - targets[m]) / s.sd;
    }
    out.push_back(misfit(z));
  }
  return out;
}

double share_not_worse(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.empty() || a.size() != b.size()) return nan;
  std::size_t count = 0;
  for (std::size_t d = 0; d < a.size(); ++d) {
    if (std::isnan(a[d]) || std::isnan(b[d])) return nan;
    if (a[d] <= b[d]) ++count;
  }
  return static_cast<double>(count) / static_cast<double>(a.size());
}

}  // namespace talus::campaign
