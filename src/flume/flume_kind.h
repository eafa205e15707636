#pragma once
// scenario kind "flume" (DESIGN 2): build the sample, settle it against the closed gate,
// remove the gate at t = 0, let it flow; records
//   wall_forces.csv  t, F1..Fn, F_total, M of the end wall's segments (N/m, N*m/m)
//   energy.csv       t, E_translational, E_rotational (J)
//   flow_window.csv  every 5 ms, the grains 0.40-0.50 m upstream of the end wall: t, grain, z, v_x
#include <memory>

#include "runner/scenario_kind.h"
#include "scenario/spec.h"

namespace talus::flume {

std::unique_ptr<runner::ScenarioKind> make_flume_kind(const scenario::ScenarioSpec& spec);

}  // namespace talus::flume
