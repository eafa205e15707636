#pragma once
// the statistics of one metric over an ensemble's seeds: what a designer reads off a scatter
// of runs. the interval is the mean's (student t with n - 1 degrees of freedom), not the
// spread of single runs.
#include <cstddef>
#include <vector>

namespace talus::campaign {

struct Statistics {
  std::size_t n = 0;
  double mean = 0;
  double sd = 0;         // sample standard deviation (n - 1); NaN for n < 2
  double ci95_half = 0;  // half width of the mean's 95 % interval; NaN for n < 2
  double cv = 0;         // sd / |mean|; NaN for n < 2 or a zero mean
  double min = 0, max = 0;
};

// NaN entries (a metric a run could not give) are left out and n counts the rest; no entry
// left: n = 0 and every field NaN.
Statistics describe(const std::vector<double>& values);

// the difference of two ensembles' means, a.mean - b.mean, and its welch 95 % interval: the
// t of the welch-satterthwaite degrees of freedom rounded down to a whole number, so the
// interval is never narrower than welch's. both spreads zero: the interval is the difference.
struct Difference {
  double difference = 0;
  double low = 0, high = 0;  // NaN when either ensemble has fewer than 2 values
  double dof = 0;            // welch's, before the rounding; NaN likewise or when both sd are 0
};
Difference welch(const Statistics& a, const Statistics& b);

// t such that P(|T| < t) = 0.95 for student's t with `dof` degrees of freedom (dof > 0; not
// a whole number).
double t95(double dof);

}  // namespace talus::campaign
