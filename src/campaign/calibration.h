#pragma once
// a calibration sweep, as the paper calibrated epsilon on the flow thickness: a sweep of one
// key over values (campaign/sweep.h: a pool or mpi ranks, resumable), `seeds` cases a value, a
// metric of each run's summary.json compared by its mean with the 95 % interval of the mean.
// the value whose mean comes closest to the target is named, with the values that cannot be
// told from it at these seeds (the interval of the difference of means holds 0).
// DIR/cases/<key>=<value>/seed<S>/ hold the runs; DIR/calibration.csv, calibration.json and
// calibration.png the comparison, beside the sweep's own tables.
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

#include "campaign/statistics.h"

namespace talus::campaign {

class MpiWorld;

struct CalibrationOptions {
  std::filesystem::path scenario;
  std::vector<std::string> overrides;  // --set, applied before the swept key
  std::string key;                     // e.g. contact.restitution
  std::vector<std::string> values;     // toml values of the key
  std::string metric;                  // dotted path into summary.json, e.g. flow_state.thickness_m
  double target = 0;
  int seeds = 1;
  int jobs = 1;     // cases at once on this machine
  int threads = 1;  // threads of each case
  std::filesystem::path out;
  bool force = false;
  std::ostream* log = nullptr;
};

// the 95 % interval of the difference of two means (welch: unequal variances, satterthwaite's
// degrees of freedom); NaN bounds when either has fewer than two values.
struct Difference {
  double mean = 0, low = 0, high = 0;
  bool distinguishable() const { return low > 0 || high < 0; }
};
Difference difference(const Statistics& a, const Statistics& b);

struct CalibrationValue {
  std::string value;
  std::vector<double> metric;  // per seed
  Statistics stats;
  Difference against_best;
  bool target_inside = false;  // the target lies within the mean's 95 % interval
};

struct CalibrationResult {
  int exit_code = 0;                             // the sweep's (sweep.h)
  std::vector<CalibrationValue> values;          // in the order given
  std::string best;                              // the value whose mean is closest to the target
  std::vector<std::string> not_distinguishable;  // others the seeds cannot tell from the best
};

// `world` null: a local pool; else the cases over mpi ranks (rank 0 gets the result).
CalibrationResult calibrate(const CalibrationOptions& options, const MpiWorld* world = nullptr);

}  // namespace talus::campaign
