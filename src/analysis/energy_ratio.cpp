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
  std::size_t peak = 0;
  for (std::size_t i = 0; i < out.t_s.size(); ++i)
    if (translational[i] + rotational[i] > largest) {
      largest = translational[i] + rotational[i];
      peak = i;
    }
  out.in_motion_j = in_motion_fraction * largest;
  // the flow ends at the first row after the peak below the threshold: a grain thrown over
  // the end wall falls on, and its growing energy would count the deposit's rows again.
  std::size_t end = out.t_s.size();
  for (std::size_t i = peak; i < out.t_s.size(); ++i)
    if (translational[i] + rotational[i] < out.in_motion_j) {
      end = i;
      break;
    }
  out.flow_end_s = end < out.t_s.size() ? out.t_s[end] : nan;
  double sum = 0;
  out.rotational_fraction.reserve(out.t_s.size());
  for (std::size_t i = 0; i < out.t_s.size(); ++i) {
    const double total = translational[i] + rotational[i];
    if (!(total > 0)) {
      out.rotational_fraction.push_back(nan);  // at rest the ratio is undefined
      continue;
    }
    out.rotational_fraction.push_back(rotational[i] / total);
    if (total < out.in_motion_j || i >= end) continue;
    sum += out.rotational_fraction.back();
    ++out.rows_used;
  }
  out.mean = out.rows_used ? sum / static_cast<double>(out.rows_used) : nan;
  return out;
}

}  // namespace talus::analysis
