#include "analysis/impact_metrics.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace talus::analysis {
namespace {

void validate(const ImpactOptions& options) {
  if (!(options.residual_window_s > 0) || !std::isfinite(options.residual_window_s))
    throw std::invalid_argument(
        fmt::format("residual window must be > 0 s, got {}", options.residual_window_s));
  if (!(options.first_load_fraction > 0 && options.first_load_fraction < 1))
    throw std::invalid_argument(
        fmt::format("first-load fraction must be in (0, 1), got {}", options.first_load_fraction));
  // the bound df <= n depends on the record and is left to smooth_spline.
  const auto& s = options.smoothing;
  if (s.lambda && !(*s.lambda >= 0 && std::isfinite(*s.lambda)))
    throw std::invalid_argument(
        fmt::format("smoothing lambda must be >= 0 s^3, got {}", *s.lambda));
  if (s.degrees_of_freedom && !(*s.degrees_of_freedom > 2 && std::isfinite(*s.degrees_of_freedom)))
    throw std::invalid_argument(
        fmt::format("smoothing degrees of freedom must be > 2, got {}", *s.degrees_of_freedom));
}

std::optional<double> first_crossing(std::span<const double> t, std::span<const double> y,
                                     double threshold) {
  for (std::size_t i = 0; i < y.size(); ++i) {
    if (!(y[i] > threshold)) continue;
    if (i == 0) return t[0];
    // the crossing lies between the previous sample (at or below) and this one (above).
    const double share = (threshold - y[i - 1]) / (y[i] - y[i - 1]);
    return t[i - 1] + share * (t[i] - t[i - 1]);
  }
  return std::nullopt;
}

}  // namespace

CurveMetrics curve_metrics(std::string name, std::span<const double> t_s,
                           std::span<const double> values, const ImpactOptions& options) {
  validate(options);
  SmoothingResult fit = smooth_spline(t_s, values, options.smoothing);

  CurveMetrics m;
  m.name = std::move(name);
  m.lambda_s3 = fit.lambda;
  m.degrees_of_freedom = fit.degrees_of_freedom;
  m.smoothed = std::move(fit.fitted);
  const auto peak = std::max_element(m.smoothed.begin(), m.smoothed.end());
  m.peak = *peak;
  m.peak_time_s = t_s[static_cast<std::size_t>(peak - m.smoothed.begin())];
  if (m.peak > 0)
    m.first_load_time_s = first_crossing(t_s, m.smoothed, options.first_load_fraction * m.peak);

  // a row stands for the interval ending at its time, so the window holds the rows whose
  // intervals end after t_end - window; half a spacing of slack keeps float noise in the times
  // from moving a row in or out.
  const double spacing = t_s[t_s.size() - 1] - t_s[t_s.size() - 2];
  const double window_start = t_s.back() - options.residual_window_s + 0.5 * spacing;
  double sum = 0;
  for (std::size_t i = 0; i < t_s.size(); ++i) {
    if (t_s[i] <= window_start) continue;
    sum += m.smoothed[i];
    ++m.residual_rows;
  }
  m.residual = sum / static_cast<double>(m.residual_rows);  // the last row is always in
  return m;
}

double interval_impulse(std::span<const double> t_s, std::span<const double> values) {
  if (t_s.size() != values.size())
    throw std::invalid_argument(
        fmt::format("impulse: {} times but {} values", t_s.size(), values.size()));
  if (t_s.size() < 2) throw std::invalid_argument("impulse: need at least 2 rows");
  double sum = values[0] * (t_s[1] - t_s[0]);
  for (std::size_t i = 1; i < t_s.size(); ++i) sum += values[i] * (t_s[i] - t_s[i - 1]);
  return sum;
}

const CurveMetrics& ImpactMetrics::curve(std::string_view name) const {
  for (const auto& c : curves)
    if (c.name == name) return c;
  throw std::out_of_range(fmt::format("no curve '{}'", name));
}

ImpactMetrics impact_metrics(const io::CsvTable& wall_forces, const ImpactOptions& options) {
  validate(options);
  ImpactMetrics out;
  out.t_s = wall_forces.column("t");
  const std::vector<double>& total = wall_forces.column("F_total");  // before any smoothing
  if (out.t_s.size() < 3)
    throw io::InputError(fmt::format("{}: {} rows, the analysis needs at least 3",
                                     wall_forces.source().string(), out.t_s.size()));
  for (const std::string& name : wall_forces.names()) {
    if (name == "t") continue;
    try {
      out.curves.push_back(curve_metrics(name, out.t_s, wall_forces.column(name), options));
    } catch (const std::invalid_argument& e) {
      // a bad record (times not increasing, ...) is the file's fault: say which file.
      throw io::InputError(
          fmt::format("{}: column {}: {}", wall_forces.source().string(), name, e.what()));
    }
  }
  out.total_impulse_N_s_per_m = interval_impulse(out.t_s, total);
  return out;
}

std::string curve_unit(std::string_view name) {
  return name == "M" ? "N*m/m" : "N/m";
}

}  // namespace talus::analysis
