#pragma once
// the flow's thickness and velocity as the paper measures them (DESIGN 3): from the grains whose
// centres lie 0.40-0.50 m upstream of the end wall, recorded every 5 ms (flow_window.csv).
#include <cstddef>
#include <optional>
#include <vector>

#include "io/csv_table.h"

namespace talus::flume {

// the grains in the window at one record time.
struct WindowRecord {
  double t_s = 0;
  std::vector<double> z_m;      // centre heights above the base
  std::vector<double> v_x_mps;  // downslope velocities, same order
};

// flow_window.csv (t, grain, z, v_x) grouped by time, in increasing time. throws io::InputError
// when a column is missing.
std::vector<WindowRecord> window_records(const io::CsvTable& flow_window);

// the record whose time is nearest time_s (the earlier one on a tie). throws std::invalid_argument
// when there is none.
const WindowRecord& nearest_record(const std::vector<WindowRecord>& records, double time_s);

// the record with the most grains in the window (the earliest of equals): the body of the flow
// passing it. throws std::invalid_argument when there is none.
const WindowRecord& fullest_record(const std::vector<WindowRecord>& records);

struct FlowStateOptions {
  double d50_m = 0.015;
  double slope_deg = 0;
  double quantile = 0.9;  // the cumulative frequency read for the flow surface
  double gravity_mps2 = 9.81;
  // for the flow's bulk density: the sample's mean grain mass and the window's plan area
  // (its length along the flume times the width); 0: no density.
  double grain_mass_kg = 0;
  double window_area_m2 = 0;
};

// mean downslope velocity of the grains whose centres lie in [z_low_m, z_high_m).
struct ProfileBin {
  double z_low_m = 0, z_high_m = 0;
  std::size_t grains = 0;
  double mean_v_x_mps = 0;
};

struct FlowState {
  double requested_time_s = 0;
  double record_time_s = 0;
  std::size_t grains = 0;
  // the cumulative frequency curve: the k-th lowest height (k = 1..n) has frequency k / n.
  std::vector<double> heights_sorted_m;
  std::vector<double> cumulative_frequency;
  double quantile = 0.9;
  double height_at_quantile_m = 0;  // the lowest height whose frequency reaches the quantile
  double thickness_m = 0;           // height_at_quantile + D50/2
  double velocity_mps = 0;          // mean v_x of grains within +-D50/2 of that height
  std::size_t velocity_grains = 0;
  double froude = 0;                // v / sqrt(g h cos(slope)), h = thickness
  std::vector<ProfileBin> profile;  // bins of D50/2 from the base up; empty bins left out
};

// throws std::invalid_argument for an empty record, d50 <= 0, a quantile outside (0, 1] or a
// slope outside [0, 90).
FlowState flow_state(const WindowRecord& record, double requested_time_s,
                     const FlowStateOptions& options);

// the flow state pooled over every record within +-half_window_s of a time: the mean of each
// record's thickness and velocity and the standard error of those means (sd / sqrt(records)).
// one record is one look at ~100-200 grains, and the thickness read from it jumps by a grain
// (3.0, 2.4, 3.2, 4.0, 4.5 cm over five epsilons of one seed); records 5 ms apart are about
// one grain passage (d50 / v ~ 6 ms) apart, so their scatter is near independent and the error
// an estimate, not a bound.
struct PooledFlowState {
  double centre_s = 0, half_window_s = 0;
  std::size_t records = 0;
  double thickness_m = 0, thickness_se_m = 0;  // se: NaN for one record
  double velocity_mps = 0, velocity_se_mps = 0;
  double froude = 0;  // of the pooled thickness and velocity
  // grains in the window times the mean grain mass over the window's area times the thickness;
  // NaN without a grain mass. the mean mass, not each grain's: a record lists grains by id.
  double density_kg_m3 = 0, density_se_kg_m3 = 0;
};

// none when no record lies in the window. throws as flow_state does.
std::optional<PooledFlowState> pooled_flow_state(const std::vector<WindowRecord>& records,
                                                 double centre_s, double half_window_s,
                                                 const FlowStateOptions& options);

}  // namespace talus::flume
