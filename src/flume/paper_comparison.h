#pragma once
// talus against the values Albaba et al. (2015) report (data/paper-values.json): the paper's
// model and, where it gives them, the experiment (Jiang & Towhata 2013).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace talus::flume {

// throws io::InputError when the file is missing or is not json with a "tests" object.
nlohmann::json load_paper_values(const std::filesystem::path& file);

// what one talus run gives for one wall_forces.csv column.
struct CurveHeadline {
  std::string name;  // "F1".."Fn", "F_total", "M"
  double peak = 0;   // N/m (N*m/m for M)
  double peak_time_s = 0;
  double residual = 0;
};

struct TalusHeadline {
  std::vector<CurveHeadline> curves;
  std::optional<double> flow_thickness_m;
  std::optional<double> flow_velocity_mps;
};

// talus - paper, and that over |paper| (none when the paper's value is 0).
struct Difference {
  double absolute = 0;
  std::optional<double> relative;
};

struct RunCell {
  std::optional<double> talus;  // none when this run lacks the quantity
  std::optional<Difference> vs_model, vs_experiment;
};

enum class QuantityKind {
  value,  // compared as it stands
  lag,    // a peak time minus the reference curve's peak time, ms
};

struct ComparisonRow {
  std::string key;    // e.g. "peak.F1", "residual.F_total", "lag.F3", "flow.thickness"
  std::string label;  // e.g. "F1 peak"
  std::string unit;   // "N/m", "N*m/m", "ms", "m", "m/s"
  QuantityKind kind = QuantityKind::value;
  std::optional<double> model, experiment;  // the paper's, when it gives them
  std::vector<RunCell> runs;                // one per talus run, in the order given
};

struct PaperComparison {
  std::string test;
  bool in_paper = false;
  // the curve whose peak time the lags are measured from: F1 where the paper gives F1's peak
  // time (model or experiment), else F_total.
  std::string lag_reference;
  std::vector<ComparisonRow> rows;
  std::vector<std::string> notes;  // the paper's remarks on this test, and the time-axis caveat
};

// rows: the peak and residual of every curve of the first run (and of any curve only the paper
// gives), the peak-time lags of every other curve, then the flow thickness and velocity. a test
// absent from paper["tests"] gives in_paper = false and rows with talus values alone.
PaperComparison compare_with_paper(const nlohmann::json& paper, const std::string& test,
                                   const std::vector<TalusHeadline>& runs);

}  // namespace talus::flume
