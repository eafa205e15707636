#pragma once
// cubic smoothing spline with a knot at every sample (reinsch's O(n) banded form, green &
// silverman ch. 2): f minimises sum_i (y_i - f(t_i))^2 + lambda * integral f''(t)^2 dt.
// since both terms scale with y^2, lambda has units of s^3 (t in seconds); it is independent of
// the units of y. the effective degrees of freedom df = trace of the hat matrix A(lambda), which
// falls monotonically from n (lambda = 0, interpolation) to 2 (lambda -> inf, least-squares line).
#include <optional>
#include <span>
#include <vector>

namespace talus::analysis {

struct SmoothingOptions {
  std::optional<double> lambda;              // given lambda >= 0 (s^3); wins over df
  std::optional<double> degrees_of_freedom;  // given trace of the hat matrix, in (2, n]
};

struct SmoothingResult {
  std::vector<double> fitted;     // f(t_i), same length and units as y
  double lambda = 0;              // lambda used (s^3)
  double degrees_of_freedom = 0;  // trace of the hat matrix A(lambda)
  double gcv_score = 0;           // n * RSS / (n - df)^2 at that lambda (y^2); at lambda = 0 the
                                  // limit lambda -> 0+
};

// with neither option given, lambda minimises generalised cross-validation (coarse scan over log
// lambda, then golden-section refinement); with df given, lambda is found by bisection on log
// lambda so that trace A = df (relative error well under 1e-3). O(n) work per lambda tried.
// both options are validated when present, even the one that is ignored.
// throws std::invalid_argument if t and y differ in size, n < 3, t is not strictly increasing,
// any value is non-finite, lambda < 0, or df is outside (2, n].
// near-coincident samples (largest / smallest spacing beyond ~1e6) can make trace A impossible
// to compute in double precision; this is detected, not guessed: a given lambda then still gets
// its fit but NaN for degrees_of_freedom and gcv_score, while the gcv search skips such lambdas
// and a df search throws std::runtime_error.
SmoothingResult smooth_spline(std::span<const double> t, std::span<const double> y,
                              const SmoothingOptions& options = {});

}  // namespace talus::analysis
