#include "engine/thread_split.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

namespace talus {
namespace {

// the threads' ranges move towards equal times: a thread that took 3 s over half the
// list and one that took 1 s over the other half. with the time spread evenly over each range,
// equal shares (2 s) meet at a third of the list; the split moves halfway there.
TEST(ThreadSplit, MovesHalfwayToEqualTimes) {
  std::vector<double> split{0.0, 0.5, 1.0};
  balance_split(split, {3.0, 1.0});
  EXPECT_NEAR(split[1], 0.5 * (0.5 + 1.0 / 3.0), 1e-15);
  EXPECT_EQ(split[0], 0.0);
  EXPECT_EQ(split[2], 1.0);
  // repeated with times that follow the work, it settles where the work is equal.
  for (int i = 0; i < 60; ++i) {
    const double left = 3.0 * std::min(split[1], 0.5) / 0.5 + (split[1] > 0.5 ? split[1] - 0.5 : 0);
    const double right = 3.0 + 0.5 - left;  // 3 s of work in [0, 0.5), 0.5 s in [0.5, 1)
    balance_split(split, {left, right});
  }
  EXPECT_NEAR(3.0 * split[1] / 0.5, 1.75, 1e-6);  // both threads 1.75 s
  // three threads, one idle range: the boundaries stay ordered within the list.
  std::vector<double> three{0.0, 1.0 / 3, 2.0 / 3, 1.0};
  balance_split(three, {0.0, 2.0, 1.0});
  EXPECT_LE(0.0, three[1]);
  EXPECT_LE(three[1], three[2]);
  EXPECT_LE(three[2], 1.0);
}

// a loop through split_for covers its range once, in contiguous ranges, for any team, and the
// split it leaves holds the team's fractions in order.
TEST(ThreadSplit, CoversTheLoopOnceForAnyTeam) {
  const int before = omp_get_max_threads();
  for (const int team : {1, 2, 3}) {
    omp_set_num_threads(team);
    ThreadSplit split;
    for (int pass = 0; pass < 5; ++pass) {
      std::vector<int> seen(1001, 0);
      split_for(split, 1001, [&](long begin, long end) {
        for (long i = begin; i < end; ++i) ++seen[i];
        // uneven work, so that the split moves.
        volatile double sink = 0;
        for (long i = 0; i < (begin == 0 ? 200000 : 1000); ++i) sink = sink + 1;
      });
      EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 1001) << "team " << team;
      ASSERT_EQ(split.at.size(), static_cast<size_t>(team) + 1);
      EXPECT_EQ(split.at.front(), 0.0);
      EXPECT_EQ(split.at.back(), 1.0);
      EXPECT_TRUE(std::is_sorted(split.at.begin(), split.at.end()));
    }
  }
  omp_set_num_threads(before);
}

}  // namespace
}  // namespace talus
