#pragma once
// the curves at full precision, as files: smoothed.csv, and figures/plot_data.json, what
// tools/plot_report.py draws.
#include <nlohmann/json.hpp>
#include <string>

#include "analysis/report.h"

namespace talus::analysis {

// smoothed.csv: wall_forces.csv's header, each smoothed curve at its times (9 digits).
std::string smoothed_csv(const RunAnalysis& a);

// raw and smoothed curves, the flow state's profile, the energy ratio, each barrier's total and
// the overflow; of `a`, and of the compared run `b` (or null) after it.
nlohmann::ordered_json plot_data_json(const RunAnalysis& a, const RunAnalysis* b);

}  // namespace talus::analysis
