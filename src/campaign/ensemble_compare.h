#pragma once
// two ensembles metric by metric (or two sweeps, point by point of the same label): the
// difference of the means with welch's 95 % interval. the check that a numerics change which
// alters the bytes leaves the statistics as they were (docs/performance.md).
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "campaign/statistics.h"

namespace talus::campaign {

struct MetricDifference {
  std::string point;   // the point's label (its own in each of two lone points: the first's)
  std::string metric;  // summary.json's path, as ensemble.json names it
  std::string unit;
  Statistics a, b;
  Difference d;  // a - b
};

// the interval holds 0; false too when it cannot be told (fewer than 2 values a side).
bool holds_zero(const Difference& d);
// fewer than 2 values on a side: no interval.
bool cannot_tell(const Difference& d);

struct EnsembleComparison {
  std::vector<MetricDifference> rows;  // the points' order in a, each point's metrics in a's
  std::vector<std::string> only_in_a, only_in_b;  // point labels, or metrics as POINT: METRIC
  std::size_t differing() const;                  // rows whose interval excludes 0
};

// two parsed ensemble.json. two lone points are compared whatever their labels (an ensemble
// of one build against one of another); otherwise the points of the same label.
EnsembleComparison compare_ensembles(const nlohmann::json& a, const nlohmann::json& b);

// the same from two folders' ensemble.json; io::InputError naming a file missing or not an
// ensemble's.
EnsembleComparison compare_ensemble_folders(const std::filesystem::path& a,
                                            const std::filesystem::path& b);

// a markdown table, a row a metric: the two means with their n, the difference and its
// interval, and a mark where the interval excludes 0; then what was in one folder only.
std::string comparison_table(const EnsembleComparison& c, const std::string& name_a,
                             const std::string& name_b);

}  // namespace talus::campaign
