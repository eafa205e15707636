#pragma once
// a calibration sweep, as the paper calibrated epsilon on the flow thickness: one scenario run
// for each value of one key (and each seed), as many at once as the threads allow, a metric
// read from each run's summary.json, and the value whose mean comes closest to a target.
// DIR/cases/<key>=<value>_seed<s>/ hold the runs; DIR/calibration.csv, calibration.json and
// calibration.png the sweep.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace talus::runner {

struct CalibrationOptions {
  std::filesystem::path scenario;
  std::vector<std::string> overrides;  // --set, applied before the swept key
  std::string key;                     // e.g. contact.restitution
  std::vector<std::string> values;     // toml values of the key
  std::string metric;                  // dotted path into summary.json, e.g. flow_state.thickness_m
  double target = 0;
  int seeds = 1;
  int threads = 1;  // cases run at once, one thread each
  std::filesystem::path out;
  bool force = false;
  std::ostream* log = nullptr;
};

struct CalibrationCase {
  std::string value;
  long long seed = 0;
  double metric = 0;
};

struct CalibrationResult {
  std::vector<CalibrationCase> cases;  // in the order of values, then seeds
  std::vector<double> mean;            // per value
  std::string best;                    // the value whose mean is closest to the target
};

CalibrationResult calibrate(const CalibrationOptions& options);

}  // namespace talus::runner
