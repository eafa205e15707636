#pragma once
// a calibration: a grid of key values (campaign/case_plan.h: one key or several), seeds a point,
// and targets for any metrics of summary.json (the paper's values for a test, by one file). each
// point's misfit weighs every metric by its own seeds' spread (campaign/misfit.h); the points are
// ranked, and those the seeds cannot tell from the best are named. the cases run as a sweep
// (campaign/sweep.h: a pool or mpi ranks, resumable, the same folders), so a sweep of the same
// plan is a calibration's cases and the other way round.
// DIR/calibration.csv and calibration.json hold the comparison, DIR/figures/calibration-*.png its
// misfit map and each metric against each key, beside the sweep's own tables.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "campaign/case_plan.h"
#include "campaign/ensemble_tables.h"
#include "campaign/statistics.h"
#include "campaign/sweep.h"

namespace talus::campaign {

class MpiWorld;

// one metric of summary.json and the value it should take.
struct Target {
  std::string metric;  // dotted path, e.g. flow_state.pooled.thickness_m
  double value = 0;
  std::string source;  // where the value comes from: "--target", "paper model: F1 peak"
};

// "METRIC=VALUE"; throws scenario::ScenarioError naming the text.
Target parse_target(const std::string& text);

// the paper's model values for `test` (data/paper-values.json): the peak and residual of every
// curve it gives and the flow thickness and velocity, read as talus' pooled flow state (the
// steadier of its two readings). lags are left out: the paper's clock has no stated origin.
// none when the file does not report the test.
std::vector<Target> paper_targets(const nlohmann::json& paper, const std::string& test);

// the metrics a run of `spec` writes into summary.json and the sweep's tables carry.
std::vector<std::string> run_metrics(const scenario::ScenarioSpec& spec);

// throws scenario::ScenarioError for a target no run writes (naming the nearest that one does)
// and for one metric given twice.
void check_targets(const std::vector<Target>& targets, const std::vector<std::string>& metrics);

// the plan of `talus calibrate`: a sweep file's (no `params`, no `seeds`: the file has its
// grid and seeds), or a scenario's grid of `params` ("KEY=V1,V2,..."; or one "KEY" with its
// `values`) at `seeds` a point (0: one). throws scenario::ScenarioError naming the flag.
Plan calibration_plan(const std::filesystem::path& source, const std::vector<std::string>& params,
                      const std::vector<std::string>& values,
                      const std::vector<std::string>& overrides, int seeds);

// whose seeds give a metric's spread in z: the point's own (n - 1 degrees of freedom; with two
// seeds that agree by chance a z of hundreds), or every point's pooled (steadier at few seeds,
// one spread for the whole grid).
enum class SpreadKind { own, pooled };

struct CalibrationOptions {
  Plan plan;  // grid_plan or read_sweep: its points are the candidates
  std::vector<Target> targets;
  SpreadKind spread = SpreadKind::own;
  SweepOptions sweep;  // folder, --force, the pool
  int draws = 4000;    // misfit draws a point for the best set
};

struct MetricFit {
  std::string metric;
  double target = 0;
  Statistics stats;   // over the point's seeds
  double spread = 0;  // the sd in z (the point's own or the pooled one)
  double z = 0;       // (mean - target) / spread; NaN without a spread
};

struct CalibrationPoint {
  std::string label;
  std::vector<Assignment> params;  // the point's grid values
  std::vector<MetricFit> fits;     // in the targets' order
  std::size_t seeds = 0;           // cases that gave a summary
  double misfit = 0;               // mean z^2; NaN: not ranked
  std::size_t rank = 0;            // 1 = the best; 0 = not ranked
  double share_not_worse = 0;      // of the draws, those at or below the best's
  bool in_best_set = false;        // the best, and those the seeds cannot tell from it
};

struct CalibrationResult {
  int exit_code = 0;                     // the sweep's (sweep.h)
  std::vector<CalibrationPoint> points;  // in the plan's order
  std::optional<std::size_t> best;       // index into points
  std::vector<std::size_t> ranking;      // points by misfit, the unranked left out
};

// the comparison alone, on a sweep's tables: every point's fits, misfit and draws.
CalibrationResult fit_points(const Plan& plan, const std::vector<PointTable>& tables,
                             const std::vector<Target>& targets, SpreadKind spread, int draws);

// checks the targets, runs the cases (`world` null: a local pool; else over mpi ranks, rank 0
// gets the result) and writes the tables and figures.
CalibrationResult calibrate(const CalibrationOptions& options, const MpiWorld* world = nullptr);

}  // namespace talus::campaign
