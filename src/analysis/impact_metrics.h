#pragma once
// the paper's impact measures of a wall-force record (DESIGN 3): each curve is smoothed, then
// read for its peak, the time of the peak, the first load and the residual; the impulse comes
// from the raw record.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "analysis/smoothing_spline.h"
#include "io/csv_table.h"

namespace talus::analysis {

struct ImpactOptions {
  SmoothingOptions smoothing;         // one lambda or df for every curve; neither: gcv per curve
  double residual_window_s = 0.5;     // the residual is the mean over this final stretch
  double first_load_fraction = 0.02;  // first load: the smoothed curve first above this * peak
};

// one curve (F_i in N/m, F_total in N/m, M in N*m/m); values in the curve's own unit.
struct CurveMetrics {
  std::string name;
  std::vector<double> smoothed;  // at the record's times
  double peak = 0;               // largest smoothed value
  double peak_time_s = 0;        // its time (the first, on a tie)
  // where the smoothed curve first rises above first_load_fraction * peak, interpolated
  // linearly between samples; none when the peak is not positive (a segment never loaded).
  std::optional<double> first_load_time_s;
  double residual = 0;            // mean smoothed value over the final window
  std::size_t residual_rows = 0;  // samples in that window
  double lambda_s3 = 0;           // smoothing used
  double degrees_of_freedom = 0;
};

// throws std::invalid_argument for a residual window that is not > 0, a fraction outside (0, 1),
// a lambda < 0 or a df <= 2; smooth_spline's own checks (sizes, increasing t, n >= 3, df <= n)
// apply.
CurveMetrics curve_metrics(std::string name, std::span<const double> t_s,
                           std::span<const double> values, const ImpactOptions& options);

// integral of y dt when each row holds the mean over the interval that ends at its time: the
// sum of y_i (t_i - t_{i-1}); the first row's interval is taken equal to the second's
// (t_1 - t_0), as the grid is uniform. for forces in N/m the result is in N*s/m.
double interval_impulse(std::span<const double> t_s, std::span<const double> values);

struct ImpactMetrics {
  std::vector<double> t_s;
  std::vector<CurveMetrics> curves;    // every column but t, in the file's order
  double total_impulse_N_s_per_m = 0;  // of the raw F_total
  const CurveMetrics& curve(std::string_view name) const;  // throws std::out_of_range
};

// wall_forces.csv: t, F1..Fn, F_total, M (any segment count). F_total is smoothed on its own,
// so with gcv its smoothed curve need not equal the sum of the smoothed segments. throws
// io::InputError (naming the file) when t or F_total is missing, there are fewer than 3 rows or the
// times do not increase; std::invalid_argument for bad options.
ImpactMetrics impact_metrics(const io::CsvTable& wall_forces, const ImpactOptions& options);

// the unit of a wall_forces.csv column: "N*m/m" for M, "N/m" for the forces.
std::string curve_unit(std::string_view name);

}  // namespace talus::analysis
