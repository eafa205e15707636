#include "flume/flow_state.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <tuple>

namespace talus::flume {

std::vector<WindowRecord> window_records(const io::CsvTable& flow_window) {
  const auto& t = flow_window.column("t");
  const auto& z = flow_window.column("z");
  const auto& v = flow_window.column("v_x");
  flow_window.column("grain");  // required by the format, though only counted here
  // rows of one record share the same printed time, hence the same double.
  std::map<double, WindowRecord> by_time;
  for (std::size_t i = 0; i < t.size(); ++i) {
    WindowRecord& record = by_time[t[i]];
    record.t_s = t[i];
    record.z_m.push_back(z[i]);
    record.v_x_mps.push_back(v[i]);
  }
  std::vector<WindowRecord> records;
  records.reserve(by_time.size());
  for (auto& [time, record] : by_time) records.push_back(std::move(record));
  return records;
}

const WindowRecord& nearest_record(const std::vector<WindowRecord>& records, double time_s) {
  if (records.empty()) throw std::invalid_argument("flow window: no record to choose from");
  const WindowRecord* best = &records.front();
  for (const WindowRecord& r : records)
    if (std::abs(r.t_s - time_s) < std::abs(best->t_s - time_s)) best = &r;
  return *best;
}

const WindowRecord& fullest_record(const std::vector<WindowRecord>& records) {
  if (records.empty()) throw std::invalid_argument("flow window: no record to choose from");
  const WindowRecord* fullest = &records.front();
  for (const WindowRecord& r : records)
    if (r.z_m.size() > fullest->z_m.size()) fullest = &r;
  return *fullest;
}

FlowState flow_state(const WindowRecord& record, double requested_time_s,
                     const FlowStateOptions& options) {
  const std::size_t n = record.z_m.size();
  if (n == 0 || record.v_x_mps.size() != n)
    throw std::invalid_argument(fmt::format("flow window at t = {} s: no grains", record.t_s));
  if (!(options.d50_m > 0))
    throw std::invalid_argument(fmt::format("d50 must be > 0 m, got {}", options.d50_m));
  if (!(options.quantile > 0 && options.quantile <= 1))
    throw std::invalid_argument(
        fmt::format("quantile must be in (0, 1], got {}", options.quantile));
  if (!(options.slope_deg >= 0 && options.slope_deg < 90))
    throw std::invalid_argument(
        fmt::format("slope must be in [0, 90) degrees, got {}", options.slope_deg));

  FlowState s;
  s.requested_time_s = requested_time_s;
  s.record_time_s = record.t_s;
  s.grains = n;
  s.quantile = options.quantile;
  s.heights_sorted_m = record.z_m;
  std::sort(s.heights_sorted_m.begin(), s.heights_sorted_m.end());
  s.cumulative_frequency.resize(n);
  for (std::size_t k = 0; k < n; ++k)
    s.cumulative_frequency[k] = static_cast<double>(k + 1) / static_cast<double>(n);

  // the k-th height reaches frequency q when k >= q n; the small slack keeps q n = 9.000...02
  // from skipping a grain.
  const double needed = options.quantile * static_cast<double>(n) * (1 - 1e-12);
  const auto rank = static_cast<std::size_t>(std::ceil(needed));
  s.height_at_quantile_m = s.heights_sorted_m[std::max<std::size_t>(rank, 1) - 1];
  const double half_d50 = 0.5 * options.d50_m;
  s.thickness_m = s.height_at_quantile_m + half_d50;

  double v_sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (std::abs(record.z_m[i] - s.height_at_quantile_m) > half_d50) continue;
    v_sum += record.v_x_mps[i];
    ++s.velocity_grains;
  }
  s.velocity_mps =
      v_sum / static_cast<double>(s.velocity_grains);  // the grain at the height counts
  const double cos_slope = std::cos(options.slope_deg * std::numbers::pi / 180);
  s.froude = s.velocity_mps / std::sqrt(options.gravity_mps2 * s.thickness_m * cos_slope);

  // bins counted from the base; a centre below it (a grain pressed into the base) joins bin 0.
  std::map<long, std::pair<std::size_t, double>> bins;
  for (std::size_t i = 0; i < n; ++i) {
    const long bin = std::max(0L, static_cast<long>(std::floor(record.z_m[i] / half_d50)));
    bins[bin].first += 1;
    bins[bin].second += record.v_x_mps[i];
  }
  for (const auto& [bin, count_and_sum] : bins) {
    ProfileBin b;
    b.z_low_m = static_cast<double>(bin) * half_d50;
    b.z_high_m = static_cast<double>(bin + 1) * half_d50;
    b.grains = count_and_sum.first;
    b.mean_v_x_mps = count_and_sum.second / static_cast<double>(b.grains);
    s.profile.push_back(b);
  }
  return s;
}

std::optional<PooledFlowState> pooled_flow_state(const std::vector<WindowRecord>& records,
                                                 double centre_s, double half_window_s,
                                                 const FlowStateOptions& options) {
  std::vector<double> thickness, velocity, density;
  const bool weighed = options.grain_mass_kg > 0 && options.window_area_m2 > 0;
  for (const WindowRecord& r : records) {
    if (std::abs(r.t_s - centre_s) > half_window_s * (1 + 1e-9)) continue;
    const FlowState s = flow_state(r, centre_s, options);
    thickness.push_back(s.thickness_m);
    velocity.push_back(s.velocity_mps);
    density.push_back(weighed ? static_cast<double>(s.grains) * options.grain_mass_kg /
                                    (options.window_area_m2 * s.thickness_m)
                              : std::nan(""));
  }
  if (thickness.empty()) return std::nullopt;
  auto mean_and_se = [](const std::vector<double>& x) {
    const double n = static_cast<double>(x.size());
    const double mean = std::accumulate(x.begin(), x.end(), 0.0) / n;
    if (x.size() < 2) return std::pair{mean, std::nan("")};
    double squares = 0;
    for (double v : x) squares += (v - mean) * (v - mean);
    return std::pair{mean, std::sqrt(squares / (n - 1) / n)};
  };
  PooledFlowState p;
  p.centre_s = centre_s;
  p.half_window_s = half_window_s;
  p.records = thickness.size();
  std::tie(p.thickness_m, p.thickness_se_m) = mean_and_se(thickness);
  std::tie(p.velocity_mps, p.velocity_se_mps) = mean_and_se(velocity);
  std::tie(p.density_kg_m3, p.density_se_kg_m3) = mean_and_se(density);
  const double cos_slope = std::cos(options.slope_deg * std::numbers::pi / 180);
  p.froude = p.velocity_mps / std::sqrt(options.gravity_mps2 * p.thickness_m * cos_slope);
  return p;
}

}  // namespace talus::flume
