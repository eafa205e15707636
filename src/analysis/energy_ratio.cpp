#include "analysis/energy_ratio.h"

#include <algorithm>
#include <limits>

namespace talus::analysis {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}

EnergyRatio energy_ratio(const io::CsvTable& energy) {
  EnergyRatio out;
  out.t_s = energy.column("t");
  const auto& translational = energy.column("E_translational");
  const auto& rotational = energy.column("E_rotational");
  double largest = 0;
  for (std::size_t i = 0; i < out.t_s.size(); ++i)
    largest = std::max(largest, translational[i] + rotational[i]);
  out.in_motion_j = in_motion_fraction * largest;
  double sum = 0;
  out.rotational_fraction.reserve(out.t_s.size());
  for (std::size_t i = 0; i < out.t_s.size(); ++i) {
    const double total = translational[i] + rotational[i];
    if (!(total > 0)) {
      out.rotational_fraction.push_back(nan);  // at rest the ratio is undefined
      continue;
    }
    out.rotational_fraction.push_back(rotational[i] / total);
    if (total < out.in_motion_j) continue;
    sum += out.rotational_fraction.back();
    ++out.rows_used;
  }
  out.mean = out.rows_used ? sum / static_cast<double>(out.rows_used) : nan;
  return out;
}

}  // namespace talus::analysis
