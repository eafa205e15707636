#pragma once
// the automatic time step: dt = C_dt min over contact pairs of sqrt(m_eff / k_n) for the
// smallest grain (grain-grain and grain-wall, body masses: the real inertia), then lowered so
// that every sampling interval holds a whole number of steps.
#include <vector>

#include "engine/model.h"
#include "engine/wall.h"

namespace talus {

struct TimeStep {
  double dt;                // unit: s
  double contact_time;      // unit: s, min sqrt(m_eff / k_n)
  long steps_per_interval;  // whole steps per sampling interval
  // how far dt sits below the leapfrog stability limit 2 sqrt(m_eff / k_n) of the stiffest pair.
  double margin() const { return 2 * contact_time / dt; }
};

double contact_time_scale(const Model& model, const ClumpTemplate& shape, double smallest_diameter,
                          const std::vector<WallMaterial>& walls);

TimeStep choose_time_step(double contact_time, double dt_factor, double sampling_interval);

}  // namespace talus
