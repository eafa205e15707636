#pragma once
// summary.json: every metric of a run with its unit, the smoothing used, the flow state, the
// energy ratio, the comparison with the paper and, in compare mode, a "compare" block.
#include <nlohmann/json.hpp>

#include "analysis/report.h"
#include "flume/paper_comparison.h"

namespace talus::analysis {

// numbers rounded to 6 significant digits (relative differences to 0.1 %), what report.html
// shows too; NaN and unset as null. `b` is the compared run, or null.
nlohmann::ordered_json summary_json(const RunAnalysis& a, const RunAnalysis* b,
                                    const flume::PaperComparison& paper,
                                    const ReportOptions& options);

}  // namespace talus::analysis
