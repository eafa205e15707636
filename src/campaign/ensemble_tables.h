#pragma once
// the tables of a sweep, read from its cases' summary.json and smoothed.csv: per point and
// metric the statistics over the seeds (ensemble.csv, ensemble.json; there also each point's
// mean minus the first point's, with welch's interval), the paper's question of
// how variable segment loads are against the total (variability.csv), and the ensemble-mean
// smoothed curves with their 95 % band (curves/<point>.csv, drawn by share/plot_ensemble.py).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/case_plan.h"
#include "campaign/case_pool.h"
#include "campaign/statistics.h"

namespace talus::campaign {

// one number a run's summary.json gives: a dotted path and its unit.
struct Metric {
  std::string name;  // "curves.F_total.peak", "flow_state.froude"
  std::string unit;
};

// the metrics of a summary, in its order: each curve's peak, time of peak, first load and
// residual; each curve's lag behind the total's peak (ms); the impulse; the flow thickness,
// velocity and froude number.
std::vector<Metric> metrics_of(const nlohmann::ordered_json& summary);

// NaN where the summary has null (e.g. no grain in the flow window) or lacks the metric.
double metric_value(const nlohmann::ordered_json& summary, const std::string& name);

struct PointTable {
  std::string label;
  std::string test;                 // the first finished case's summary.json "test"
  std::vector<std::string> cases;   // those that gave a summary
  std::vector<std::string> failed;  // those that did not, with why
  std::vector<Metric> metrics;
  std::vector<Statistics> stats;            // per metric
  std::vector<std::vector<double>> values;  // per metric, per case
};

// reads every finished case of the plan (outcomes: why the others are missing).
std::vector<PointTable> point_tables(const std::filesystem::path& root, const Plan& plan,
                                     const std::vector<CaseOutcome>& outcomes);

// writes ensemble.csv, ensemble.json, variability.csv and curves/*.csv into root (no curve
// file for a point with a case kept without its smoothed.csv); then the figures
// (figures/*.png) where a plotting interpreter is found (else says so on `log`).
void write_tables(const std::filesystem::path& root, const Plan& plan,
                  const std::vector<PointTable>& tables, std::ostream* log);

}  // namespace talus::campaign
