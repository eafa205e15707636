#pragma once
// the share of rotation in the grains' kinetic energy, from energy.csv.
#include <cstddef>
#include <vector>

#include "io/csv_table.h"

namespace talus::analysis {

// rotational / total kinetic energy over time (the paper's figure 2a). the mean is over the
// flow: rows whose total is at least in_motion_fraction of the largest total, up to the first
// row after the largest that falls below it. a deposit at rest keeps a noise-floor energy
// (~1e-7 J against ~100 J in the flow) whose ratio means nothing, and a mean over all rows
// would be mostly that; grains thrown over the end wall fall on without end, and their energy
// after the deposit stopped is not the flow's.
constexpr double in_motion_fraction = 0.01;
struct EnergyRatio {
  std::vector<double> t_s;
  std::vector<double> rotational_fraction;  // NaN where the total is 0
  double mean = 0;                          // over the rows in motion; NaN when there are none
  std::size_t rows_used = 0;                // rows in motion
  double in_motion_j = 0;                   // unit: J, the total a row needs to count
  double flow_end_s = 0;  // unit: s, the first row after the peak below in_motion_j (NaN: none)
};

// energy.csv: t, E_translational, E_rotational (J). throws io::InputError on a missing column.
EnergyRatio energy_ratio(const io::CsvTable& energy);

}  // namespace talus::analysis
