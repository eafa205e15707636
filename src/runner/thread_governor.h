#pragma once
// threads that give way when their cores are taken. a run on T > 1 threads whose threads are
// preempted often (another program, or a second run, wants the same cores) stops waiting for
// a descheduled team mate at every barrier: it steps on 1 thread until a probe finds the
// cores free again. the results do not depend on the thread count (the same bytes); only the
// wall time does: two 2-thread runs on 2 cores went 37 times slower each without it.
#include <chrono>
#include <nlohmann/json.hpp>
#include <ostream>
#include <vector>

namespace talus::runner {

class ThreadGovernor {
 public:
  // `threads` the run's own; 1 leaves the governor idle.
  ThreadGovernor(int threads, std::ostream* log);
  // between steps, as often as convenient: looks at the cores once per window of wall time.
  void check();
  // wall s stepped on each thread count, and the switches: for timing.json.
  nlohmann::json summary() const;

 private:
  using Clock = std::chrono::steady_clock;
  int threads_, current_;
  std::ostream* log_;
  Clock::time_point window_start_, probe_due_;
  std::vector<double> switches_start_;  // involuntary context switches of each thread
  std::chrono::duration<double> backoff_;
  double seconds_on_one_ = 0, seconds_on_all_ = 0;
  int give_ways_ = 0;
  void start_window(Clock::time_point now);
  void use(int threads);
};

}  // namespace talus::runner
