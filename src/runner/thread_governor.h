#pragma once
// threads that give way when their cores are taken. a run on T > 1 threads whose threads wait
// for a core (another program, or a second run, wants the same cores) stops waiting for a
// descheduled team mate at every barrier: it steps on 1 thread, then on a team of as many
// threads as the machine shows cores free (up to T), growing as more stand free (or, where
// the machine keeps no count, a probe with all T finds them free). the results do not
// depend on the thread count (the same bytes); only the wall time does: two 2-thread runs on 2
// cores went 37 times slower each without it.
#include <chrono>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

namespace talus::runner {

// what each thread of a team has had so far: the seconds it waited for a core while it could
// run (the kernel's run-queue delay, /proc/thread-self/schedstat) and its involuntary context
// switches (the sign used where the kernel keeps no schedstat).
struct TeamReading {
  std::vector<double> waited_s;  // empty where the kernel does not tell
  std::vector<double> switches;
};

// the largest share of a window's wall time a thread waited for a core, or preemptions a
// second where the waits are unknown; `taken` whether that says the team shares its cores.
struct CoreShare {
  bool by_wait;  // false: by preemptions a second
  double most;   // the largest over the team's threads
  bool taken;
};
CoreShare core_share(const TeamReading& start, const TeamReading& end, double wall_s);

// the machine's cpu time so far (/proc/stat, in the kernel's ticks): all of it, and the part
// no one wanted at the run's priority (idle, waiting on a disk, and, for a run at the default
// priority, spent on niced programs, which give way to it; a run that is niced itself may
// find those its equals). cpus 0 where the kernel does not tell.
struct MachineTimes {
  double free_ticks = 0, all_ticks = 0;
  int cpus = 0;
};
MachineTimes stat_times(const char* proc_stat, bool niced_are_free);  // the file's text
MachineTimes machine_times();  // this machine's now, for this process's priority
// how many cores stood free between two readings: what a run on 1 thread looks at to take
// its threads back, without a probe that costs it a window on a shared core.
double free_cores(const MachineTimes& start, const MachineTimes& end);
// the threads a team of `current` may grow to when `free` cores stood free beside it: one
// for each, up to the run's `most` (16 threads with one core of 16 taken run on 15).
int team_size(double free, int current, int most);
std::string reading_text(const CoreShare&);  // for the log

class ThreadGovernor {
 public:
  // `threads` the run's own; 1 leaves the governor idle.
  ThreadGovernor(int threads, std::ostream* log);
  // between steps, as often as convenient: looks at the cores once per window of wall time.
  void check();
  // wall s stepped on each thread count, and the times it gave way: for timing.json.
  nlohmann::json summary() const;

 private:
  using Clock = std::chrono::steady_clock;
  int threads_, current_;
  std::ostream* log_;
  // TALUS_GOVERNOR_TRACE set: each window's reading on stderr, to see this machine's rates.
  bool trace_;
  Clock::time_point window_start_, probe_due_;
  TeamReading start_reading_;  // at the start of the last window on a team
  MachineTimes start_times_;   // at the start of the last window on fewer than all
  std::chrono::duration<double> backoff_;
  double seconds_on_one_ = 0, seconds_on_fewer_ = 0, seconds_on_all_ = 0;
  int give_ways_ = 0;
  // a window from `now`; `team` and `times`: the last window's end readings, where taken.
  void start_window(Clock::time_point now, const TeamReading* team = nullptr,
                    const MachineTimes* times = nullptr);
  void use(int threads);
};

}  // namespace talus::runner
