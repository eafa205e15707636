#pragma once
// the report of a results folder: the paper's data treatment of its records, written back into
// the folder as summary.json, smoothed.csv, figures/*.png and report.html.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "analysis/energy_ratio.h"
#include "analysis/impact_metrics.h"
#include "analysis/run_record.h"
#include "flume/flow_state.h"
#include "flume/paper_comparison.h"
#include "io/csv_table.h"

namespace talus::analysis {

// an option left unset takes the run's scenario value (run.json's scenario.report), else the
// default: gcv per curve and a 0.5 s residual window.
struct ReportOptions {
  std::optional<double> lambda_s3;           // one smoothing for every curve; wins over df
  std::optional<double> degrees_of_freedom;  // neither given: gcv per curve
  std::optional<double> residual_window_s;
  std::optional<double> flow_state_time_s;  // unset: the smoothed F_total peak
  double flow_pool_half_window_s = 0.05;    // records pooled around that time: +-50 ms, 21 of them
  std::optional<std::filesystem::path> compare_dir;  // a second run overlaid (e.g. spheres)
  std::optional<std::filesystem::path>
      paper_values;  // unset: io::share_dir().data/paper-values.json
};

// a barrier upstream of the end wall (run.json "barriers"): its record wall_forces_<name>.csv
// measured as the end wall's, and the mass past it (overflow.csv).
struct BarrierAnalysis {
  std::string name;
  nlohmann::json geometry;  // run.json's entry: x_m, height_m, inclination_deg, segments, ...
  io::CsvTable forces;
  ImpactMetrics impact;
};

// an obstacle of run.json's "obstacles": the magnitude of its force in obstacles.csv, N,
// smoothed and read as a wall's curve (peak, time of peak, residual).
struct ObstacleAnalysis {
  std::string name;
  nlohmann::json geometry;  // run.json's entry: lower_m, upper_m, moment_point_m, ...
  CurveMetrics force;       // of |F| = sqrt(Fx^2 + Fy^2 + Fz^2), N
};

// a net of run.json's "net" (net.csv): the load its anchors carry, its magnitude and its
// downslope share (N, smoothed and read as a wall's curve), and its deflection, the mass past
// it and the wires' energies.
struct NetAnalysis {
  std::string name;
  nlohmann::json geometry;      // run.json's entry: the fitted mesh, its counts and mass
  CurveMetrics anchor_force;    // |sum of the anchors' loads|, N
  CurveMetrics anchor_force_x;  // its downslope component, N
  // |sum of the anchors' loads - the nodes' weight|, N: what the grains (and the net's own
  // motion) put on it, apart from the weight a mass-scaled net carries
  CurveMetrics grain_load;
  double deflection_peak_m = 0, deflection_peak_time_s = 0, deflection_final_m = 0;
  double mass_past_kg = 0;                                     // at the end
  double elastic_j = 0, plastic_j = 0, broken_j = 0;           // at the end
  double broken_wires = 0;                                     // at the end
  std::vector<double> t_s, deflection_m, mass_past_series_kg;  // net.csv's rows, for the figure
  std::vector<double> raw_force;                               // |F| per row, N
};

// overflow.csv: kg of grains past each barrier (the end wall last) over time.
struct Overflow {
  std::vector<std::string> names;
  std::vector<double> t_s;
  std::vector<std::vector<double>> mass_kg;  // per barrier, per row
};

// one results folder, read and measured.
struct RunAnalysis {
  std::filesystem::path dir;
  std::string label;         // the folder's name and grain shape, for legends and tables
  RunRecord run;             // run.json's keys
  io::CsvTable wall_forces;  // the raw record
  ImpactMetrics impact;
  std::optional<flume::FlowState> flow;               // none without a (non-empty) flow_window.csv
  std::optional<flume::PooledFlowState> pooled_flow;  // the records around the same time
  // the incoming flow: pooled around the record with the most grains in the window (the
  // flow's body passing it), what the wall design formulas take for h, v and rho. at the
  // total-force peak of a short sample the window may hold a last grain or two.
  std::optional<flume::PooledFlowState> incoming_flow;
  EnergyRatio energy;
  std::vector<BarrierAnalysis> barriers;    // upstream of the end wall; none in the paper's tests
  std::optional<Overflow> overflow;         // runs with barriers
  std::vector<ObstacleAnalysis> obstacles;  // runs with obstacles
  std::optional<NetAnalysis> net;           // runs with a net

  flume::TalusHeadline headline() const;
};

// throws io::InputError when a file or a run.json key the analysis needs is missing or malformed.
RunAnalysis analyse_run(const std::filesystem::path& dir, const ReportOptions& options);

// the one entry point: analyses `dir` (and options.compare_dir) and writes into `dir`
//   summary.json   every metric with its unit, the smoothing used, the flow state, the energy
//                  ratio, the comparison with the paper and, in compare mode, a "compare" block
//   smoothed.csv   the smoothed curves, with wall_forces.csv's header
//   figures/       plot_data.json and segment_forces.png, total_force_moment.png,
//                  flow_state.png, energy_ratio.png (drawn by share/plot_report.py)
//   report.html    the figures and tables; every number in it carries data-key, the json
//                  pointer of the same number in summary.json
// each file is written as NAME.part and renamed into place. reported numbers are rounded to 6
// significant digits (relative differences to 0.1 %), in summary.json and report.html alike.
// summary.json and smoothed.csv are written before the figures, so a missing python
// (io::PythonError) still leaves them. throws io::InputError for bad input folders,
// std::invalid_argument for bad options.
void write_report(const std::filesystem::path& dir, const ReportOptions& options = {});

}  // namespace talus::analysis
