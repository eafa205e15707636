#include "analysis/smoothing_spline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "support/gaussian.h"

namespace talus::analysis {
namespace {

using talus::testing::Gaussian;

// strictly increasing, non-uniform times: spacing drawn from [0.5, 1.5] * mean_spacing (s).
std::vector<double> jittered_times(std::size_t n, double start, double mean_spacing,
                                   std::uint64_t seed) {
  Gaussian rng(seed);
  std::vector<double> t(n);
  t[0] = start;
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + mean_spacing * (0.5 + rng.uniform());
  return t;
}

std::vector<double> ols_line(const std::vector<double>& t, const std::vector<double>& y) {
  const double n = static_cast<double>(t.size());
  double t_mean = 0, y_mean = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    t_mean += t[i] / n;
    y_mean += y[i] / n;
  }
  double stt = 0, sty = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    stt += (t[i] - t_mean) * (t[i] - t_mean);
    sty += (t[i] - t_mean) * (y[i] - y_mean);
  }
  std::vector<double> line(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) line[i] = y_mean + sty / stt * (t[i] - t_mean);
  return line;
}

double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

double max_abs(const std::vector<double>& a) {
  double worst = 0;
  for (double v : a) worst = std::max(worst, std::abs(v));
  return worst;
}

double rms_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(sum / static_cast<double>(a.size()));
}

// the test curve of the brief: y = 300 sin(2 pi t / 1.5) + 100 t (t in s).
double true_curve(double t) {
  return 300.0 * std::sin(2.0 * std::numbers::pi * t / 1.5) + 100.0 * t;
}

struct NoisyCurve {
  std::vector<double> t, truth, y;
};

NoisyCurve noisy_curve(std::size_t n, double sigma, std::uint64_t seed, bool jitter) {
  NoisyCurve c;
  c.t = jitter ? jittered_times(n, 0.0, 2.0 / static_cast<double>(n - 1), seed + 1)
               : std::vector<double>(n);
  if (!jitter) {
    for (std::size_t i = 0; i < n; ++i) c.t[i] = 2.0 * static_cast<double>(i) / (n - 1);
  }
  Gaussian rng(seed);
  for (double ti : c.t) {
    c.truth.push_back(true_curve(ti));
    c.y.push_back(c.truth.back() + sigma * rng());
  }
  return c;
}

SmoothingOptions with_lambda(double lambda) {
  SmoothingOptions o;
  o.lambda = lambda;
  return o;
}

SmoothingOptions with_df(double df) {
  SmoothingOptions o;
  o.degrees_of_freedom = df;
  return o;
}

TEST(SmoothingSpline, StraightLineIsReturnedUnchanged) {
  // millisecond spacing with a large time offset and y ~ 1e2..1e3, to exercise the scaling.
  const auto t = jittered_times(60, 1000.0, 1e-3, 7);
  std::vector<double> y;
  for (double ti : t) y.push_back(350.0 + 9000.0 * (ti - 1000.0));
  for (double lambda : {0.0, 1e-6, 1.0, 1e6}) {
    const auto r = smooth_spline(t, y, with_lambda(lambda));
    ASSERT_EQ(r.fitted.size(), y.size());
    EXPECT_LE(max_abs_difference(r.fitted, y), 1e-9 * max_abs(y)) << "lambda " << lambda;
    EXPECT_EQ(r.lambda, lambda);
  }
}

TEST(SmoothingSpline, ZeroLambdaInterpolates) {
  const auto c = noisy_curve(50, 30.0, 11, true);
  for (double lambda : {0.0, 1e-12}) {
    const auto r = smooth_spline(c.t, c.y, with_lambda(lambda));
    // spacing ~0.04 s, so 1e-12 s^3 is ~1e-8 of the spacing scale h^3.
    EXPECT_LE(max_abs_difference(r.fitted, c.y), 1e-6 * max_abs(c.y)) << "lambda " << lambda;
    EXPECT_NEAR(r.degrees_of_freedom, 50.0, 1e-4) << "lambda " << lambda;
    EXPECT_TRUE(std::isfinite(r.gcv_score));
  }
  EXPECT_EQ(smooth_spline(c.t, c.y, with_lambda(0.0)).degrees_of_freedom, 50.0);
}

TEST(SmoothingSpline, HugeLambdaGivesLeastSquaresLine) {
  // span ~1 s.
  const auto c = noisy_curve(60, 30.0, 13, true);
  std::vector<double> t(c.t), y(c.y);
  for (double& ti : t) ti *= 0.5;
  const auto r = smooth_spline(t, y, with_lambda(1e12));
  const auto line = ols_line(t, y);
  EXPECT_LE(max_abs_difference(r.fitted, line), 1e-6 * max_abs(line));
  EXPECT_NEAR(r.degrees_of_freedom, 2.0, 1e-3);
  EXPECT_GT(r.degrees_of_freedom, 2.0);
}

TEST(SmoothingSpline, GivenDegreesOfFreedomAreMet) {
  const auto c = noisy_curve(200, 30.0, 17, true);
  for (double df : {5.0, 12.0, 30.0, 199.5}) {
    const auto r = smooth_spline(c.t, c.y, with_df(df));
    EXPECT_NEAR(r.degrees_of_freedom, df, 0.01 * df) << "df " << df;
    // the reported lambda reproduces the same fit.
    const auto again = smooth_spline(c.t, c.y, with_lambda(r.lambda));
    EXPECT_NEAR(again.degrees_of_freedom, r.degrees_of_freedom, 1e-6 * df);
    EXPECT_LE(max_abs_difference(again.fitted, r.fitted), 1e-9 * max_abs(c.y));
  }
  // more smoothing, fewer degrees of freedom.
  EXPECT_GT(smooth_spline(c.t, c.y, with_df(5.0)).lambda,
            smooth_spline(c.t, c.y, with_df(30.0)).lambda);
  // df = n is interpolation.
  EXPECT_EQ(smooth_spline(c.t, c.y, with_df(200.0)).lambda, 0.0);
}

TEST(SmoothingSpline, GcvRecoversSmoothCurve) {
  const auto c = noisy_curve(500, 30.0, 2024, false);
  const auto r = smooth_spline(c.t, c.y);
  const double raw_error = rms_difference(c.y, c.truth);
  const double fit_error = rms_difference(r.fitted, c.truth);
  // measured: raw 30.8, fit 5.58, a factor of 5.5 (df 15.0, lambda 1.6e-3 s^3).
  EXPECT_GT(raw_error / fit_error, 3.0) << "raw " << raw_error << " fit " << fit_error;
  EXPECT_GT(r.degrees_of_freedom, 5.0);
  EXPECT_LT(r.degrees_of_freedom, 50.0);

  // the reported score is n RSS / (n - df)^2 of the returned fit.
  double rss = 0;
  for (std::size_t i = 0; i < c.y.size(); ++i)
    rss += (c.y[i] - r.fitted[i]) * (c.y[i] - r.fitted[i]);
  const double n = 500.0;
  const double gcv = n * rss / ((n - r.degrees_of_freedom) * (n - r.degrees_of_freedom));
  EXPECT_NEAR(r.gcv_score, gcv, 1e-8 * gcv);

  // it is a minimum: nearby lambdas score no better.
  for (double factor : {0.5, 2.0}) {
    const auto near = smooth_spline(c.t, c.y, with_lambda(r.lambda * factor));
    EXPECT_GE(near.gcv_score, r.gcv_score) << "factor " << factor;
  }
}

TEST(SmoothingSpline, MillisecondSpacingLargeN) {
  // n = 5000 at ~1 ms with an offset of 1e4 s, y ~ 1e2..1e3.
  const std::size_t n = 5000;
  const auto t = jittered_times(n, 1e4, 1e-3, 99);
  Gaussian rng(5);
  std::vector<double> truth, y;
  for (double ti : t) {
    const double s = ti - 1e4;
    truth.push_back(600.0 + 300.0 * std::sin(2.0 * std::numbers::pi * s / 2.0));
    y.push_back(truth.back() + 20.0 * rng());
  }
  const auto r = smooth_spline(t, y);
  EXPECT_GT(rms_difference(y, truth) / rms_difference(r.fitted, truth), 3.0);
  const auto fixed = smooth_spline(t, y, with_df(40.0));
  EXPECT_NEAR(fixed.degrees_of_freedom, 40.0, 0.4);
  const auto stiff = smooth_spline(t, y, with_lambda(1e15));
  EXPECT_LE(max_abs_difference(stiff.fitted, ols_line(t, y)), 1e-6 * max_abs(y));
  EXPECT_NEAR(stiff.degrees_of_freedom, 2.0, 1e-3);
}

TEST(SmoothingSpline, BadInputThrows) {
  const std::vector<double> t{0.0, 0.1, 0.2, 0.3};
  const std::vector<double> y{1.0, 2.0, 0.5, 3.0};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(smooth_spline(t, std::vector<double>{1.0, 2.0, 3.0}), std::invalid_argument);
  EXPECT_THROW(smooth_spline(std::vector<double>{0.0, 1.0}, std::vector<double>{1.0, 2.0}),
               std::invalid_argument);
  EXPECT_THROW(smooth_spline(std::vector<double>{0.0, 0.1, 0.1, 0.3}, y), std::invalid_argument);
  EXPECT_THROW(smooth_spline(std::vector<double>{0.0, 0.2, 0.1, 0.3}, y), std::invalid_argument);
  EXPECT_THROW(smooth_spline(std::vector<double>{0.0, nan, 0.2, 0.3}, y), std::invalid_argument);
  EXPECT_THROW(smooth_spline(t, std::vector<double>{1.0, inf, 0.5, 3.0}), std::invalid_argument);
  EXPECT_THROW(smooth_spline(t, y, with_lambda(-1e-9)), std::invalid_argument);
  EXPECT_THROW(smooth_spline(t, y, with_lambda(nan)), std::invalid_argument);
  EXPECT_THROW(smooth_spline(t, y, with_lambda(inf)), std::invalid_argument);
  EXPECT_THROW(smooth_spline(t, y, with_df(2.0)), std::invalid_argument);
  EXPECT_THROW(smooth_spline(t, y, with_df(4.5)), std::invalid_argument);
  EXPECT_THROW(smooth_spline(t, y, with_df(nan)), std::invalid_argument);

  // the message names the problem and the value.
  try {
    smooth_spline(std::vector<double>{0.0, 0.25, 0.125, 0.3}, y);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("strictly increasing"), std::string::npos) << what;
    EXPECT_NE(what.find("0.125"), std::string::npos) << what;
  }
  try {
    smooth_spline(t, y, with_lambda(-2.5));
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("-2.5"), std::string::npos) << e.what();
  }
  // n = 3 is the smallest valid input.
  EXPECT_NO_THROW(
      smooth_spline(std::vector<double>{0.0, 0.4, 1.0}, std::vector<double>{1.0, 3.0, 2.0}));
}

// independent of the banded solver: the natural cubic spline through the fitted values must
// satisfy the minimiser's euler-lagrange condition y_i - f_i = lambda * (jump of f''' at t_i),
// with f''' = 0 outside [t_0, t_n-1].
TEST(SmoothingSpline, FitSatisfiesOptimalityCondition) {
  const std::size_t n = 40;
  const auto t = jittered_times(n, 0.5, 0.05, 41);
  Gaussian rng(43);
  std::vector<double> y;
  for (double ti : t) y.push_back(true_curve(ti) + 30.0 * rng());
  for (double lambda : {1e-6, 1e-4, 1e-2}) {
    const auto f = smooth_spline(t, y, with_lambda(lambda)).fitted;
    // second derivatives of the natural interpolating spline (thomas algorithm).
    std::vector<double> h(n - 1), diag(n, 1.0), upper(n, 0.0), lower(n, 0.0), rhs(n, 0.0);
    for (std::size_t i = 0; i + 1 < n; ++i) h[i] = t[i + 1] - t[i];
    for (std::size_t i = 1; i + 1 < n; ++i) {
      lower[i] = h[i - 1] / 6.0;
      diag[i] = (h[i - 1] + h[i]) / 3.0;
      upper[i] = h[i] / 6.0;
      rhs[i] = (f[i + 1] - f[i]) / h[i] - (f[i] - f[i - 1]) / h[i - 1];
    }
    for (std::size_t i = 1; i < n; ++i) {
      const double w = lower[i] / diag[i - 1];
      diag[i] -= w * upper[i - 1];
      rhs[i] -= w * rhs[i - 1];
    }
    std::vector<double> second(n);
    second[n - 1] = rhs[n - 1] / diag[n - 1];
    for (std::size_t i = n - 1; i-- > 0;) second[i] = (rhs[i] - upper[i] * second[i + 1]) / diag[i];

    double worst = 0, scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const double third_after = i + 1 < n ? (second[i + 1] - second[i]) / h[i] : 0.0;
      const double third_before = i > 0 ? (second[i] - second[i - 1]) / h[i - 1] : 0.0;
      worst = std::max(worst, std::abs(y[i] - f[i] - lambda * (third_after - third_before)));
      scale = std::max(scale, std::abs(y[i] - f[i]));
    }
    EXPECT_GT(scale, 1.0) << "lambda " << lambda;  // a real smoothing, not interpolation
    EXPECT_LT(worst, 1e-7 * scale) << "lambda " << lambda;
  }
}

// near-coincident samples (spacing ratio 1e9) are beyond double precision for the trace: this
// must be reported, not returned as a number.
TEST(SmoothingSpline, NearCoincidentSamplesAreReported) {
  const std::size_t n = 200;
  std::vector<double> t(n), y(n);
  for (std::size_t i = 0; i < n; ++i) {
    t[i] = i == 0 ? 0.0 : t[i - 1] + (i % 10 == 0 ? 1.0 : 1e-9);
    y[i] = 100.0 * std::sin(0.05 * static_cast<double>(i)) + static_cast<double>(i % 7);
  }
  EXPECT_THROW(smooth_spline(t, y, with_df(10.0)), std::runtime_error);
  const auto r = smooth_spline(t, y, with_lambda(1.0));
  EXPECT_TRUE(std::isnan(r.degrees_of_freedom));
  EXPECT_TRUE(std::isnan(r.gcv_score));
  for (double f : r.fitted) {
    EXPECT_GE(f, *std::min_element(y.begin(), y.end()));
    EXPECT_LE(f, *std::max_element(y.begin(), y.end()));
  }
}

TEST(SmoothingSpline, FastTraceMatchesDenseHatMatrix) {
  const std::size_t n = 25;
  auto clustered = jittered_times(n, 3.0, 0.07, 31);
  // a pair 1e-5 s apart: spacing ratio ~1e4, still well within reach.
  const double shift = clustered[12] - clustered[11] - 1e-5;
  for (std::size_t i = 12; i < n; ++i) clustered[i] -= shift;
  for (const auto& t : {jittered_times(n, 3.0, 0.07, 31), clustered}) {
    for (double lambda : {1e-7, 1e-4, 3e-3, 1.0}) {
      // A is linear in y: column k is the fit to the k-th unit vector.
      double dense_trace = 0;
      std::vector<std::vector<double>> columns;
      for (std::size_t k = 0; k < n; ++k) {
        std::vector<double> unit(n, 0.0);
        unit[k] = 1.0;
        columns.push_back(smooth_spline(t, unit, with_lambda(lambda)).fitted);
        dense_trace += columns.back()[k];
      }
      const auto r = smooth_spline(t, t, with_lambda(lambda));  // tr A does not depend on y
      EXPECT_NEAR(r.degrees_of_freedom, dense_trace, 1e-8) << "lambda " << lambda;
      // the hat matrix is symmetric.
      double asymmetry = 0;
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < i; ++j) {
          asymmetry = std::max(asymmetry, std::abs(columns[i][j] - columns[j][i]));
        }
      }
      EXPECT_LT(asymmetry, 1e-10) << "lambda " << lambda;
    }
  }
}

}  // namespace
}  // namespace talus::analysis
