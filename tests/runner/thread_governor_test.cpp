#include "runner/thread_governor.h"

#include <gtest/gtest.h>

namespace talus::runner {
namespace {

// two threads over a window of 0.5 s wall: the waits (s) and switches each had at its end,
// against none at its start.
CoreShare over_half_a_second(std::vector<double> waited_s, std::vector<double> switches) {
  const TeamReading start{waited_s.empty() ? std::vector<double>{} : std::vector<double>(2, 0.0),
                          std::vector<double>(2, 0.0)};
  return core_share(start, {std::move(waited_s), std::move(switches)}, 0.5);
}

TEST(ThreadGovernor, AThreadThatWaitsForItsCoreAFifthOfTheTimeSharesIt) {
  // alone, preempted often but briefly (the kernel's own work): 70 a second, 1 % waiting.
  CoreShare alone = over_half_a_second({0.005, 0.002}, {35, 20});
  EXPECT_TRUE(alone.by_wait);
  EXPECT_NEAR(alone.most, 0.01, 1e-12);
  EXPECT_FALSE(alone.taken);
  // beside a spinning program on one core: that core's thread waits half the time.
  CoreShare beside = over_half_a_second({0.001, 0.25}, {5, 60});
  EXPECT_NEAR(beside.most, 0.5, 1e-12);
  EXPECT_TRUE(beside.taken);
  // either side of the bound.
  EXPECT_FALSE(over_half_a_second({0.099, 0}, {0, 0}).taken);
  EXPECT_TRUE(over_half_a_second({0.101, 0}, {0, 0}).taken);
}

TEST(ThreadGovernor, WithoutTheKernelsWaitsThePreemptionsDecide) {
  CoreShare quiet = over_half_a_second({}, {25, 29});
  EXPECT_FALSE(quiet.by_wait);
  EXPECT_NEAR(quiet.most, 58, 1e-12);
  EXPECT_FALSE(quiet.taken);
  CoreShare busy = over_half_a_second({}, {10, 31});
  EXPECT_NEAR(busy.most, 62, 1e-12);
  EXPECT_TRUE(busy.taken);
  EXPECT_EQ(reading_text(busy), "62 preemptions a second");
  EXPECT_EQ(reading_text(over_half_a_second({0.2, 0}, {0, 0})),
            "a thread waited 40 % of the time for a core");
}

TEST(ThreadGovernor, TheFreeCoresAreTheIdleAndNicedShareOfTheMachine) {
  // two cpus over 100 ticks each: 150 busy at the default priority, 10 niced, 40 idle.
  const MachineTimes start{1000, 5000, 2}, end{1000 + 10 + 40, 5000 + 200, 2};
  EXPECT_NEAR(free_cores(start, end), 0.5, 1e-12);
  // one core spinning beside the run's own thread: nothing free, nothing to take back.
  EXPECT_NEAR(free_cores(start, {1000, 5200, 2}), 0, 1e-12);
  // no reading, or a machine whose cpus changed between the two: no core is counted free.
  EXPECT_EQ(free_cores({}, end), 0);
  EXPECT_EQ(free_cores(start, {1200, 5200, 3}), 0);
  // the file's text: niced time is free to a run at the default priority, not to a niced one.
  const char* text =
      "cpu  100 10 50 30 10 0 0 0 0 0\ncpu0 50 5 25 15 5 0 0 0 0 0\n"
      "cpu1 50 5 25 15 5 0 0 0 0 0\nintr 12345 0 0\n";
  const MachineTimes plain = stat_times(text, true), niced = stat_times(text, false);
  EXPECT_EQ(plain.cpus, 2);
  EXPECT_EQ(plain.all_ticks, 200);
  EXPECT_EQ(plain.free_ticks, 10 + 30 + 10);
  EXPECT_EQ(niced.free_ticks, 30 + 10);
  EXPECT_EQ(stat_times("intr 1 2\n", true).cpus, 0);
  // this machine's own reading adds up.
  const MachineTimes now = machine_times();
  if (now.cpus > 0) {
    EXPECT_GT(now.all_ticks, 0);
    EXPECT_LE(now.free_ticks, now.all_ticks);
  }
}

TEST(ThreadGovernor, ATeamTakesAThreadForEachCoreThatStoodFree) {
  // 2 cores, 2 threads, one core busy beside the run's own thread: stay on 1.
  EXPECT_EQ(team_size(0.05, 1, 2), 1);
  EXPECT_EQ(team_size(0.79, 1, 2), 1);
  // the busy core freed (0.8 of a core counts as one): both threads.
  EXPECT_EQ(team_size(0.8, 1, 2), 2);
  EXPECT_EQ(team_size(1.0, 1, 2), 2);
  // 16 cores, one taken by another program: 15 threads, not 1 and not 16.
  EXPECT_EQ(team_size(14.1, 1, 16), 15);
  // that program ends: the team of 15 sees one core free beside it and grows to 16, no more.
  EXPECT_EQ(team_size(1.0, 15, 16), 16);
  EXPECT_EQ(team_size(5.0, 15, 16), 16);
  // more threads asked than cores (4 on 2): a team of the cores there are.
  EXPECT_EQ(team_size(0.97, 1, 4), 2);
  EXPECT_EQ(team_size(0.02, 2, 4), 2);
  // a reading a tick below zero grows nothing and shrinks nothing.
  EXPECT_EQ(team_size(-0.01, 3, 4), 3);
}

}  // namespace
}  // namespace talus::runner
