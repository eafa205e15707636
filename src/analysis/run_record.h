#pragma once
// run.json as the report reads it: the keys it needs, read once into plain fields. nothing
// else of the report looks a key up.
#include <exception>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace talus::analysis {

// a key only some runs need (the flow state's, with a flow window record): its value, or the
// error its reading gave, thrown when the report asks for it. a run without that record then
// reports as it would without the key.
template <typename T>
class KeyValue {
 public:
  static KeyValue of(T value) {
    KeyValue k;
    k.value_ = std::move(value);
    return k;
  }
  static KeyValue failed(std::exception_ptr error) {
    KeyValue k;
    k.error_ = std::move(error);
    return k;
  }
  const T& get() const {
    if (error_) std::rethrow_exception(error_);
    return value_.value();  // a default one (never read) throws std::bad_optional_access
  }

 private:
  std::optional<T> value_;
  std::exception_ptr error_;
};

// scenario.report as the run resolved it: each key a number, else unset.
struct ReportKeys {
  std::optional<double> smoothing_lambda;
  std::optional<double> smoothing_df;
  std::optional<double> residual_window;
};

// a barrier of run.json's "barriers": its name and its entry as written (x_m, height_m,
// inclination_deg, segments, ...), which summary.json copies.
struct BarrierEntry {
  std::string name;
  nlohmann::json geometry;
};

struct RunRecord {
  std::filesystem::path file;  // the run.json read, for messages
  std::string test;
  long long grains = 0;
  double sample_mass_kg = 0;
  std::string grain_shape;  // scenario.grain.shape; empty when not a string
  ReportKeys report;
  // every barrier, the end wall last; empty when the end wall is the only one.
  std::vector<BarrierEntry> barriers;
  // the obstacles of run.json's "obstacles" (obstacles.csv), their entries as written.
  std::vector<BarrierEntry> obstacles;
  // the net of run.json's "net" (anchors.csv, net.csv), its entry as written; none without.
  std::optional<BarrierEntry> net;

  // the flow state's keys. d50_m, slope_deg and width_m are required (io::InputError);
  // flow_window_m is the window's length, 0.1 m (the paper's 0.40-0.50 m) in older runs.
  KeyValue<double> d50_m;
  KeyValue<double> slope_deg;
  KeyValue<double> width_m;
  KeyValue<double> flow_window_m;
  // d50_m as summary.json gives it: NaN when absent, an error when not a number.
  KeyValue<double> reported_d50_m;
};

// dir/run.json. throws io::InputError naming the file when it cannot be opened or is no json
// object, when it is another kind's run than the flume's, and when test, grains or
// sample_mass_kg are missing or of the wrong type.
RunRecord read_run_record(const std::filesystem::path& dir);

}  // namespace talus::analysis
