#include "analysis/smoothing_spline.h"

// notation follows green & silverman ch. 2. with n knots and m = n - 2 interior knots:
//   Q (n x m): column j holds 1/h_j, -1/h_j - 1/h_{j+1}, 1/h_{j+1} in rows j, j+1, j+2
//   R (m x m): tridiagonal, R_jj = (h_j + h_{j+1}) / 3, R_j,j+1 = h_{j+1} / 6
// the fit solves B gamma = Q'y with B = R + lambda Q'Q (pentadiagonal) and f = y - lambda Q gamma.
// the hat matrix is A = I - lambda Q B^-1 Q', so with S = B^-1
//   n - tr A = lambda tr(Q'Q S)   and, since lambda Q'Q = B - R,   tr A - 2 = tr(R S);
// both need only the five central diagonals of S (hutchinson & de hoog 1985), and the smaller
// of the two is used so that df is accurate near n and near 2 alike.
//
// numerics:
// - t is mapped to u = (t - t_0) / span so the spacing is O(1/n) whatever the units
//   (lambda_u = lambda / span^3).
// - the least-squares line is removed from y first: the spline reproduces lines exactly, so
//   only the residual has to pass through the solver.
// - B is not factored as it stands: Q'Q is a fourth difference with condition ~ n^4, and an LDL'
//   of B lost ~1e-4 relative accuracy at n = 5000 and large lambda. instead B = U'U comes from
//   givens rotations of the banded least-squares problem
//     min_xi || [sqrt(lambda) Q; G] xi - [y; 0] ||,   G'G = R,   xi = sqrt(lambda) gamma,
//   whose condition is only ~ n^2 (the same O(n) work, a few rotations per row).

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>

namespace talus::analysis {
namespace {

// shortest round-trip text of a double, for error messages.
std::string to_text(double value) {
  char buffer[64];
  auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (error != std::errc()) return "?";
  return std::string(buffer, end);
}

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument("smooth_spline: " + message);
}

void validate(std::span<const double> t, std::span<const double> y,
              const SmoothingOptions& options) {
  if (t.size() != y.size()) {
    fail("t and y differ in size (" + std::to_string(t.size()) + " vs " + std::to_string(y.size()) +
         ")");
  }
  const std::size_t n = t.size();
  if (n < 3) fail("need at least 3 samples, got " + std::to_string(n));
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i])) fail("t[" + std::to_string(i) + "] is not finite: " + to_text(t[i]));
    if (!std::isfinite(y[i])) fail("y[" + std::to_string(i) + "] is not finite: " + to_text(y[i]));
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (!(t[i] > t[i - 1])) {
      fail("t must be strictly increasing, but t[" + std::to_string(i) + "] = " + to_text(t[i]) +
           " <= t[" + std::to_string(i - 1) + "] = " + to_text(t[i - 1]));
    }
  }
  if (options.lambda && !(std::isfinite(*options.lambda) && *options.lambda >= 0)) {
    fail("lambda must be finite and >= 0, got " + to_text(*options.lambda));
  }
  if (options.degrees_of_freedom) {
    const double df = *options.degrees_of_freedom;
    if (!(df > 2 && df <= static_cast<double>(n))) {
      fail("degrees_of_freedom must be in (2, n = " + std::to_string(n) + "], got " + to_text(df));
    }
  }
}

// what one lambda gives, all O(n).
struct Evaluation {
  double degrees_of_freedom = 0;  // tr A
  double gcv = 0;                 // n RSS / (n - tr A)^2 (y^2)
  bool trace_reliable = true;     // false when the two trace identities disagree (see below)
};

// the two routes to the trace must add up: lambda tr(Q'Q S) + tr(R S) = m. on sane spacing they
// agree to ~1e-8 m even at n = 5000; spacing ratios beyond ~1e6 (near-coincident samples)
// make B so ill-conditioned that the band of S, and with it tr A, is lost first.
constexpr double kTraceConsistency = 1e-5;  // relative to m

class SplineSmoother {
 public:
  SplineSmoother(std::span<const double> t, std::span<const double> y)
      : n_(t.size()), m_(n_ - 2), span_(t.back() - t.front()), y_(y.begin(), y.end()) {
    // spacing in units of the span (dimensionless, sums to 1).
    std::vector<double> h(n_ - 1);
    for (std::size_t i = 0; i + 1 < n_; ++i) h[i] = (t[i + 1] - t[i]) / span_;
    min_spacing_ = *std::min_element(h.begin(), h.end());
    max_spacing_ = *std::max_element(h.begin(), h.end());

    // least-squares line on u; centring keeps the sums well conditioned.
    std::vector<double> u(n_);
    for (std::size_t i = 0; i < n_; ++i) u[i] = (t[i] - t.front()) / span_;
    double u_mean = 0, y_mean = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      u_mean += u[i];
      y_mean += y[i];
    }
    u_mean /= static_cast<double>(n_);
    y_mean /= static_cast<double>(n_);
    double suu = 0, suy = 0;
    for (std::size_t i = 0; i < n_; ++i) {
      suu += (u[i] - u_mean) * (u[i] - u_mean);
      suy += (u[i] - u_mean) * (y[i] - y_mean);
    }
    const double slope = suy / suu;
    residual_.resize(n_);
    for (std::size_t i = 0; i < n_; ++i) residual_[i] = y[i] - (y_mean + slope * (u[i] - u_mean));

    // Q columns, R bands and its cholesky factor G (upper bidiagonal, G'G = R).
    q_upper_.resize(m_);
    q_middle_.resize(m_);
    q_lower_.resize(m_);
    r_diag_.resize(m_);
    r_off_.assign(m_, 0.0);
    for (std::size_t j = 0; j < m_; ++j) {
      q_upper_[j] = 1.0 / h[j];
      q_lower_[j] = 1.0 / h[j + 1];
      q_middle_[j] = -q_upper_[j] - q_lower_[j];
      r_diag_[j] = (h[j] + h[j + 1]) / 3.0;
      if (j + 1 < m_) r_off_[j] = h[j + 1] / 6.0;
    }
    g_diag_.resize(m_);
    g_off_.assign(m_, 0.0);
    for (std::size_t j = 0; j < m_; ++j) {
      // R is strictly diagonally dominant (h/3 + h'/3 > h/6 + h'/6), so the root is real.
      const double carried = j >= 1 ? g_off_[j - 1] * g_off_[j - 1] : 0.0;
      g_diag_[j] = std::sqrt(r_diag_[j] - carried);
      if (j + 1 < m_) g_off_[j] = r_off_[j] / g_diag_[j];
    }

    // Q'Q bands (for the trace) and Q'y (for the lambda = 0 limit of gcv).
    qtq_diag_.resize(m_);
    qtq_off1_.assign(m_, 0.0);
    qtq_off2_.assign(m_, 0.0);
    qty_.resize(m_);
    for (std::size_t j = 0; j < m_; ++j) {
      qtq_diag_[j] =
          q_upper_[j] * q_upper_[j] + q_middle_[j] * q_middle_[j] + q_lower_[j] * q_lower_[j];
      // columns j and j+1 share rows j+1, j+2; columns j and j+2 share row j+2.
      if (j + 1 < m_)
        qtq_off1_[j] = q_middle_[j] * q_upper_[j + 1] + q_lower_[j] * q_middle_[j + 1];
      if (j + 2 < m_) qtq_off2_[j] = q_lower_[j] * q_upper_[j + 2];
      qty_[j] = q_upper_[j] * residual_[j] + q_middle_[j] * residual_[j + 1] +
                q_lower_[j] * residual_[j + 2];
    }

    u_diag_.resize(m_);
    u_off1_.resize(m_);
    u_off2_.resize(m_);
    rotated_rhs_.resize(m_);
    solution_.resize(m_);
    y_minus_f_.resize(n_);
    inv_diag_.resize(m_);
    inv_off1_.resize(m_);
    inv_off2_.resize(m_);
  }

  std::size_t size() const { return n_; }
  double span() const { return span_; }
  double min_spacing() const { return min_spacing_; }  // / span
  double max_spacing() const { return max_spacing_; }  // / span

  // lambda in span units (lambda / span^3). leaves y - f in place for fitted().
  Evaluation evaluate(double lambda_u) {
    const double root_lambda = std::sqrt(lambda_u);
    factor(root_lambda);

    // U xi = rotated rhs, then y - f = lambda Q gamma = sqrt(lambda) Q xi.
    solution_ = rotated_rhs_;
    back_substitute(solution_);
    apply_q(solution_, root_lambda, y_minus_f_);

    // central band of S = B^-1 = U^-1 U^-T from U S = U^-T, where U^-T is lower triangular
    // with diagonal 1/U_ii, so for j >= i (run backwards from the last row):
    //   S_ij = (delta_ij / U_ii - U_i,i+1 S_i+1,j - U_i,i+2 S_i+2,j) / U_ii.
    for (std::size_t j = m_; j-- > 0;) {
      const double s_11 = j + 1 < m_ ? inv_diag_[j + 1] : 0.0;
      const double s_12 = j + 1 < m_ ? inv_off1_[j + 1] : 0.0;
      const double s_22 = j + 2 < m_ ? inv_diag_[j + 2] : 0.0;
      inv_off2_[j] = -(u_off1_[j] * s_12 + u_off2_[j] * s_22) / u_diag_[j];
      inv_off1_[j] = -(u_off1_[j] * s_11 + u_off2_[j] * s_12) / u_diag_[j];
      inv_diag_[j] =
          (1.0 / u_diag_[j] - u_off1_[j] * inv_off1_[j] - u_off2_[j] * inv_off2_[j]) / u_diag_[j];
    }
    double trace_qtq_s = 0, trace_r_s = 0;
    for (std::size_t j = 0; j < m_; ++j) {
      trace_qtq_s += qtq_diag_[j] * inv_diag_[j] + 2.0 * qtq_off1_[j] * inv_off1_[j] +
                     2.0 * qtq_off2_[j] * inv_off2_[j];
      trace_r_s += r_diag_[j] * inv_diag_[j] + 2.0 * r_off_[j] * inv_off1_[j];
    }
    const double n = static_cast<double>(n_);
    const double residual_df_direct = lambda_u * trace_qtq_s;  // n - tr A
    const double m = static_cast<double>(m_);
    Evaluation result;
    result.trace_reliable = std::abs(residual_df_direct + trace_r_s - m) <= kTraceConsistency * m;
    double residual_df;  // n - tr A, from whichever side is accurate
    if (residual_df_direct <= trace_r_s) {
      residual_df = residual_df_direct;
      result.degrees_of_freedom = n - residual_df;
    } else {
      residual_df = (n - 2.0) - trace_r_s;
      result.degrees_of_freedom = 2.0 + trace_r_s;
    }

    // gcv = n sum ((y - f)_i / (n - tr A))^2; dividing first keeps the squares clear of
    // underflow at tiny lambda, where both go like lambda.
    double sum = 0;
    if (lambda_u > 0) {
      for (double r : y_minus_f_) sum += (r / residual_df) * (r / residual_df);
    } else {
      // the lambda -> 0+ limit: (y - f) / (n - tr A) -> Q gamma_0 / tr(Q'Q S) with
      // gamma_0 = R^-1 Q'y (here U = G, so the semi-normal solve is well conditioned).
      std::vector<double> gamma(qty_);
      forward_substitute_transposed(gamma);
      back_substitute(gamma);
      std::vector<double> q_gamma(n_);
      apply_q(gamma, 1.0, q_gamma);
      for (double r : q_gamma) sum += (r / trace_qtq_s) * (r / trace_qtq_s);
    }
    result.gcv = n * sum;
    return result;
  }

  // f at the knots for the lambda of the last evaluate().
  std::vector<double> fitted() const {
    std::vector<double> f(n_);
    for (std::size_t i = 0; i < n_; ++i) f[i] = y_[i] - y_minus_f_[i];
    return f;
  }

 private:
  // B = U'U with U upper triangular, two superdiagonals: the rows of [sqrt(lambda) Q; G] are
  // rotated into U one at a time, in order of their first column, so each needs only a few
  // rotations before it lands on an empty row of U.
  void factor(double root_lambda) {
    std::fill(u_diag_.begin(), u_diag_.end(), 0.0);
    std::fill(u_off1_.begin(), u_off1_.end(), 0.0);
    std::fill(u_off2_.begin(), u_off2_.end(), 0.0);
    std::fill(rotated_rhs_.begin(), rotated_rhs_.end(), 0.0);
    for (std::size_t column = 0; column < m_; ++column) {
      if (column == 0) {
        // Q rows 0 and 1 also start in column 0.
        add_row(0, root_lambda * q_upper_[0], 0.0, 0.0, residual_[0]);
        add_row(0, root_lambda * q_middle_[0], m_ > 1 ? root_lambda * q_upper_[1] : 0.0, 0.0,
                residual_[1]);
      }
      // Q row column + 2 meets columns column .. column + 2.
      const std::size_t row = column + 2;
      add_row(column, root_lambda * q_lower_[column],
              column + 1 < m_ ? root_lambda * q_middle_[column + 1] : 0.0,
              column + 2 < m_ ? root_lambda * q_upper_[column + 2] : 0.0, residual_[row]);
      add_row(column, g_diag_[column], g_off_[column], 0.0, 0.0);
    }
  }

  // one row with entries w0, w1, w2 in columns start .. start + 2 and right-hand side rhs.
  void add_row(std::size_t start, double w0, double w1, double w2, double rhs) {
    for (std::size_t k = start; k < m_; ++k) {
      if (w0 != 0.0) {
        if (u_diag_[k] == 0.0) {
          // rows of U are never zero on the diagonal once set, so this one is free.
          u_diag_[k] = w0;
          u_off1_[k] = w1;
          u_off2_[k] = w2;
          rotated_rhs_[k] = rhs;
          return;
        }
        const double radius = std::hypot(u_diag_[k], w0);
        const double c = u_diag_[k] / radius, s = w0 / radius;
        u_diag_[k] = radius;
        const double u1 = u_off1_[k], u2 = u_off2_[k], z = rotated_rhs_[k];
        u_off1_[k] = c * u1 + s * w1;
        u_off2_[k] = c * u2 + s * w2;
        rotated_rhs_[k] = c * z + s * rhs;
        w1 = c * w1 - s * u1;
        w2 = c * w2 - s * u2;
        rhs = c * rhs - s * z;
      }
      // column k is eliminated; slide the window one column right, unless nothing is left.
      if (w1 == 0.0 && w2 == 0.0) return;
      w0 = w1;
      w1 = w2;
      w2 = 0.0;
    }
    // what is left of rhs is this row's share of the least-squares residual, not needed.
  }

  // x <- U^-1 x.
  void back_substitute(std::vector<double>& x) const {
    for (std::size_t j = m_; j-- > 0;) {
      double v = x[j];
      if (j + 1 < m_) v -= u_off1_[j] * x[j + 1];
      if (j + 2 < m_) v -= u_off2_[j] * x[j + 2];
      x[j] = v / u_diag_[j];
    }
  }

  // x <- U^-T x.
  void forward_substitute_transposed(std::vector<double>& x) const {
    for (std::size_t j = 0; j < m_; ++j) {
      double v = x[j];
      if (j >= 1) v -= u_off1_[j - 1] * x[j - 1];
      if (j >= 2) v -= u_off2_[j - 2] * x[j - 2];
      x[j] = v / u_diag_[j];
    }
  }

  // out = scale * Q x; row i of Q meets columns i-2, i-1, i.
  void apply_q(const std::vector<double>& x, double scale, std::vector<double>& out) const {
    for (std::size_t i = 0; i < n_; ++i) {
      double v = 0;
      if (i < m_) v += q_upper_[i] * x[i];
      if (i >= 1 && i - 1 < m_) v += q_middle_[i - 1] * x[i - 1];
      if (i >= 2) v += q_lower_[i - 2] * x[i - 2];
      out[i] = scale * v;
    }
  }

  std::size_t n_, m_;
  double span_;  // s
  double min_spacing_ = 0, max_spacing_ = 0;
  std::vector<double> y_;                             // the data
  std::vector<double> residual_;                      // y minus its least-squares line
  std::vector<double> q_upper_, q_middle_, q_lower_;  // Q column j, rows j, j+1, j+2
  std::vector<double> r_diag_, r_off_, g_diag_, g_off_;
  std::vector<double> qtq_diag_, qtq_off1_, qtq_off2_, qty_;
  std::vector<double> u_diag_, u_off1_, u_off2_, rotated_rhs_;  // B = U'U
  std::vector<double> solution_;                                // xi = sqrt(lambda) gamma
  std::vector<double> y_minus_f_;
  std::vector<double> inv_diag_, inv_off1_, inv_off2_;  // band of S = B^-1
};

// beyond this, lambda_u only adds rounding (the fit is the least-squares line), and sqrt(lambda)
// times Q stays far from overflow.
constexpr double kMaxLambdaUnit = 1e200;
// below this the fit is the interpolant to the last bit, and lambda-scaled terms would sink
// into subnormals; such a lambda is treated as 0 (which also gives the gcv limit).
constexpr double kMinLambdaUnit = 1e-200;

// search bounds on lambda_u: from far below the knot-spacing scale (kernel bandwidth
// (lambda_u / n)^(1/4) << spacing, df ~ n) to far above the span scale (bandwidth >> span,
// df ~ 2).
double lower_search_lambda(const SplineSmoother& s) {
  const double h = s.min_spacing();
  return std::max(1e-6 * h * h * h, 1e-100);
}
double upper_search_lambda(const SplineSmoother& s) {
  return 1e6 * static_cast<double>(s.size());
}

[[noreturn]] void throw_unreliable_trace(const SplineSmoother& smoother, double lambda_u) {
  const double span = smoother.span();
  throw std::runtime_error(
      "smooth_spline: the trace of the hat matrix cannot be computed reliably at lambda = " +
      to_text(lambda_u * span * span * span) + " s^3: the sample spacing is too uneven " +
      "(largest / smallest spacing = " + to_text(smoother.max_spacing() / smoother.min_spacing()) +
      "); merge near-coincident samples or pass lambda directly");
}

double gcv_lambda(SplineSmoother& smoother) {
  const double log_lo = std::log10(lower_search_lambda(smoother));
  const double log_hi = std::log10(upper_search_lambda(smoother));
  constexpr double kStep = 0.25;  // decades
  const int steps = static_cast<int>(std::ceil((log_hi - log_lo) / kStep));

  // a lambda whose trace is unreliable is never chosen.
  auto gcv_at = [&](double log_lambda) {
    const Evaluation e = smoother.evaluate(std::pow(10.0, log_lambda));
    return e.trace_reliable ? e.gcv : std::numeric_limits<double>::infinity();
  };

  // coarse scan: gcv can have several local minima, so take the best grid point; exact ties
  // (data exactly on a line: gcv = 0 throughout) go to the smoother fit.
  int best = 0;
  double best_gcv = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= steps; ++k) {
    const double g = gcv_at(log_lo + k * kStep);
    if (g <= best_gcv) {
      best_gcv = g;
      best = k;
    }
  }
  if (!(best_gcv < std::numeric_limits<double>::infinity())) {
    throw_unreliable_trace(smoother, std::pow(10.0, log_lo));
  }
  double best_log = log_lo + best * kStep;

  // golden-section refinement between the neighbours of the best grid point.
  double a = log_lo + std::max(best - 1, 0) * kStep;
  double b = log_lo + std::min(best + 1, steps) * kStep;
  const double inv_phi = (std::sqrt(5.0) - 1.0) / 2.0;
  double x1 = b - inv_phi * (b - a), x2 = a + inv_phi * (b - a);
  double g1 = gcv_at(x1), g2 = gcv_at(x2);
  while (b - a > 1e-7) {
    if (g1 < g2) {
      b = x2;
      x2 = x1;
      g2 = g1;
      x1 = b - inv_phi * (b - a);
      g1 = gcv_at(x1);
    } else {
      a = x1;
      x1 = x2;
      g1 = g2;
      x2 = a + inv_phi * (b - a);
      g2 = gcv_at(x2);
    }
  }
  if (std::min(g1, g2) < best_gcv) best_log = g1 < g2 ? x1 : x2;
  return std::pow(10.0, best_log);
}

// lambda_u with tr A = target; tr A falls monotonically with lambda.
double df_lambda(SplineSmoother& smoother, double target_df) {
  if (target_df >= static_cast<double>(smoother.size())) return 0.0;
  auto df_at = [&](double log_lambda) {
    const Evaluation e = smoother.evaluate(std::pow(10.0, log_lambda));
    if (!e.trace_reliable) throw_unreliable_trace(smoother, std::pow(10.0, log_lambda));
    return e.degrees_of_freedom;
  };

  // bracket by climbing a decade at a time from small lambda, where the trace is always sound,
  // so that the large-lambda end is only visited when the target needs it.
  const double log_min = std::log10(1e-100), log_max = std::log10(kMaxLambdaUnit);
  double log_lo = std::log10(lower_search_lambda(smoother));
  while (log_lo > log_min && df_at(log_lo) < target_df) log_lo = std::max(log_lo - 4, log_min);
  double log_hi = log_lo;
  while (log_hi < log_max && df_at(log_hi) > target_df) {
    log_lo = log_hi;
    log_hi = std::min(log_hi + 1, log_max);
  }

  // bisection on log lambda; stops far inside the 1e-3 relative tolerance.
  double log_mid = 0.5 * (log_lo + log_hi);
  for (int k = 0; k < 200; ++k) {
    log_mid = 0.5 * (log_lo + log_hi);
    const double df = df_at(log_mid);
    if (std::abs(df - target_df) <= 1e-9 * target_df || log_hi - log_lo < 1e-13) break;
    if (df > target_df) {
      log_lo = log_mid;
    } else {
      log_hi = log_mid;
    }
  }
  return std::pow(10.0, log_mid);
}

}  // namespace

SmoothingResult smooth_spline(std::span<const double> t, std::span<const double> y,
                              const SmoothingOptions& options) {
  validate(t, y, options);
  SplineSmoother smoother(t, y);
  const double span_cubed = smoother.span() * smoother.span() * smoother.span();  // s^3

  SmoothingResult result;
  double lambda_u = 0;
  if (options.lambda) {
    result.lambda = *options.lambda;
    lambda_u = std::min(*options.lambda / span_cubed, kMaxLambdaUnit);
    if (lambda_u < kMinLambdaUnit) lambda_u = 0;
  } else if (options.degrees_of_freedom) {
    lambda_u = df_lambda(smoother, *options.degrees_of_freedom);
    result.lambda = lambda_u * span_cubed;
  } else {
    lambda_u = gcv_lambda(smoother);
    result.lambda = lambda_u * span_cubed;
  }

  const Evaluation at = smoother.evaluate(lambda_u);
  result.fitted = smoother.fitted();
  // only a given lambda can get here with an unreliable trace; the fit itself is still sound.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  result.degrees_of_freedom = at.trace_reliable ? at.degrees_of_freedom : nan;
  result.gcv_score = at.trace_reliable ? at.gcv : nan;
  return result;
}

}  // namespace talus::analysis
