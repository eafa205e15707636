#include "runner/thread_governor.h"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>

namespace talus::runner {
namespace {

// a window of 0.5 s wall: long enough for the scheduler's time slices (~4 ms) to show.
constexpr std::chrono::milliseconds window{500};
// a thread preempted more often than this is sharing its core. measured on the 2-core vm: 26-36
// a second alone (the kernel's and the vm's own work), 42 beside two niced runs (which take
// little), 80-130 beside a busy core or a second 2-thread run.
constexpr double preemptions_per_second = 60;
// the first probe back to all threads after giving way, then doubling to at most a minute.
constexpr std::chrono::seconds first_backoff{5}, longest_backoff{60};

// each thread's involuntary context switches so far, in the team of `threads`.
std::vector<double> team_switches(int threads) {
  std::vector<double> switches(threads, 0.0);
#pragma omp parallel num_threads(threads)
  {
    rusage usage{};
    getrusage(RUSAGE_THREAD, &usage);
    switches[omp_get_thread_num()] = static_cast<double>(usage.ru_nivcsw);
  }
  return switches;
}

}  // namespace

ThreadGovernor::ThreadGovernor(int threads, std::ostream* log)
    : threads_(threads), current_(threads), log_(log), backoff_(first_backoff) {
  if (threads_ > 1) start_window(Clock::now());
}

void ThreadGovernor::start_window(Clock::time_point now) {
  window_start_ = now;
  switches_start_ = team_switches(current_);
}

void ThreadGovernor::use(int threads) {
  current_ = threads;
  omp_set_num_threads(threads);
}

void ThreadGovernor::check() {
  if (threads_ <= 1) return;
  const Clock::time_point now = Clock::now();
  const std::chrono::duration<double> elapsed = now - window_start_;
  if (elapsed < window) return;
  (current_ == 1 ? seconds_on_one_ : seconds_on_all_) += elapsed.count();
  if (current_ == 1) {
    if (now < probe_due_) return start_window(now);
    use(threads_);  // a probe: are the cores free again?
    return start_window(now);
  }
  const std::vector<double> switches = team_switches(current_);
  double most = 0;
  for (size_t i = 0; i < switches.size() && i < switches_start_.size(); ++i)
    most = std::max(most, (switches[i] - switches_start_[i]) / elapsed.count());
  // TALUS_GOVERNOR_TRACE set: each window's reading on stderr, to see this machine's rates.
  if (std::getenv("TALUS_GOVERNOR_TRACE"))
    fmt::print(stderr, "governor: {} threads, most preemptions {:.0f}/s\n", current_, most);
  if (most <= preemptions_per_second) {
    backoff_ = first_backoff;  // the cores are ours
    return start_window(now);
  }
  ++give_ways_;
  if (log_ && give_ways_ == 1)
    *log_ << fmt::format(
        "  the cores are busy ({:.0f} preemptions a second): 1 thread until they are free\n", most);
  use(1);
  probe_due_ = now + std::chrono::duration_cast<Clock::duration>(backoff_);
  backoff_ = std::min<std::chrono::duration<double>>(backoff_ * 2, longest_backoff);
  start_window(now);
}

nlohmann::json ThreadGovernor::summary() const {
  return {{"threads", threads_},
          {"wall_s_on_all_threads", seconds_on_all_},
          {"wall_s_on_one_thread", seconds_on_one_},
          {"gave_way", give_ways_}};
}

}  // namespace talus::runner
