#pragma once
// a loop cut into one contiguous range a thread, where the ranges meet following the threads'
// times: equal ranges of bodies or pairs were not equal times (a range in a deposit touches
// more than one in the sparse front; on this vm one thread ran each pass 10-25 % slower than
// the other, on the same work). every item's arithmetic is its own, so no result depends on
// where the ranges meet. cost: two clock reads a thread and a pass.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace talus {

struct ThreadSplit {
  std::vector<double> at;    // team + 1 fractions of the loop, 0 .. 1, where the ranges meet
  std::vector<double> busy;  // unit: s, each thread's time over its range in the last pass
};

// the meeting points moved towards equal times: where each thread's share of the pass's time,
// spread evenly over its range, sums to k/used of the whole, then halfway there from where
// they were (a preempted thread's one slow pass then moves them by half).
inline void balance_split(std::vector<double>& split, const std::vector<double>& busy) {
  const size_t used = busy.size();
  double total = 0;  // unit: s
  for (double b : busy) total += b;
  if (used < 2 || !(total > 0)) return;
  std::vector<double> next(split);
  size_t r = 0;
  double below = 0;  // unit: s, the time of the ranges before range r
  for (size_t k = 1; k < used; ++k) {
    const double target = total * static_cast<double>(k) / static_cast<double>(used);
    while (r + 1 < used && below + busy[r] < target) below += busy[r++];
    const double within = busy[r] > 0 ? std::clamp((target - below) / busy[r], 0.0, 1.0) : 0.5;
    next[k] = split[r] + within * (split[r + 1] - split[r]);
  }
  for (size_t k = 1; k < used; ++k) split[k] = 0.5 * (split[k] + next[k]);
}

// range(begin, end) over [0, n) on a team of omp_get_max_threads(), each thread its own
// contiguous range, then the split balanced. a team smaller than asked for (never in practice)
// takes equal ranges and leaves the split as it was.
template <class Range>
void split_for(ThreadSplit& split, long n, const Range& range) {
  const int team = omp_get_max_threads();
  if (split.at.size() != static_cast<size_t>(team) + 1) {
    split.at.resize(team + 1);
    for (int t = 0; t <= team; ++t) split.at[t] = static_cast<double>(t) / team;
  }
  split.busy.assign(team, 0.0);
  int got = team;  // the team's size, as thread 0 saw it
#pragma omp parallel num_threads(team)
  {
    const long t = omp_get_thread_num(), used = omp_get_num_threads();
    const double started = omp_get_wtime();
    if (t == 0) got = static_cast<int>(used);
    const long begin = used == team ? std::lround(n * split.at[t]) : n * t / used;
    const long end = used == team ? std::lround(n * split.at[t + 1]) : n * (t + 1) / used;
    range(begin, end);
    if (t < team) split.busy[t] = omp_get_wtime() - started;
  }
  if (got == team) balance_split(split.at, split.busy);
}

}  // namespace talus
