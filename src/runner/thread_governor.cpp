#include "runner/thread_governor.h"

#include <fmt/format.h>
#include <omp.h>
#include <sys/resource.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace talus::runner {
namespace {

// the window of wall time a reading spans. a thread beside a spinning program waits about half
// of any span of the scheduler's slices (~4 ms): 0.1 s shows it, and a probe of the cores
// that finds them still taken costs little. a count of preemptions needs longer to settle.
constexpr std::chrono::milliseconds wait_window{100}, preemption_window{500};
// a thread that waited for a core over a fifth of the window shares it: a spinning program on
// one of two cores makes its thread wait about half the time; alone, the kernel's own work
// takes a few per cent at most (measured on the 2-core vm: docs/performance.md).
constexpr double waiting_share = 0.2;
// where the kernel keeps no schedstat: a thread preempted more often than this is sharing its
// core. measured on the 2-core vm: 26-36 a second alone, 42 beside two niced runs, 80-130
// beside a busy core or a second 2-thread run; but up to 68 alone on another day's vm, which
// is why the waits are read first.
constexpr double preemptions_per_second = 60;
// a run on 1 thread takes its threads back when this share of the cores they need stood free
// over a window.
constexpr double free_share = 0.8;
// after giving way, the least time on 1 thread before the threads are taken back: 1 s, then
// doubling while each return finds the cores still shared (a machine whose free cores do not
// make a free team: one core taken of many), to at most a minute.
constexpr std::chrono::seconds first_backoff{1}, longest_backoff{60};

// the calling thread's run-queue delay so far (s), or a negative number where it is unknown.
double waited_so_far() {
  std::FILE* f = std::fopen("/proc/thread-self/schedstat", "r");
  if (!f) return -1;
  unsigned long long on_cpu_ns = 0, waited_ns = 0;
  const int read = std::fscanf(f, "%llu %llu", &on_cpu_ns, &waited_ns);
  std::fclose(f);
  return read == 2 ? static_cast<double>(waited_ns) * 1e-9 : -1;
}

// each thread's waits and switches so far, in the team of `threads`.
TeamReading read_team(int threads) {
  std::vector<double> waited(threads, 0.0), switches(threads, 0.0);
  bool known = true;
#pragma omp parallel num_threads(threads) reduction(&& : known)
  {
    rusage usage{};
    getrusage(RUSAGE_THREAD, &usage);
    switches[omp_get_thread_num()] = static_cast<double>(usage.ru_nivcsw);
    const double w = waited_so_far();
    waited[omp_get_thread_num()] = w;
    known = known && w >= 0;
  }
  if (!known) waited.clear();
  return {std::move(waited), std::move(switches)};
}

}  // namespace

std::string reading_text(const CoreShare& s) {
  return s.by_wait ? fmt::format("a thread waited {:.0f} % of the time for a core", 100 * s.most)
                   : fmt::format("{:.0f} preemptions a second", s.most);
}

CoreShare core_share(const TeamReading& start, const TeamReading& end, double wall_s) {
  const bool by_wait = !start.waited_s.empty() && start.waited_s.size() == end.waited_s.size();
  const std::vector<double>& from = by_wait ? start.waited_s : start.switches;
  const std::vector<double>& to = by_wait ? end.waited_s : end.switches;
  double most = 0;
  for (size_t i = 0; i < from.size() && i < to.size(); ++i)
    most = std::max(most, (to[i] - from[i]) / wall_s);
  return {by_wait, most, most > (by_wait ? waiting_share : preemptions_per_second)};
}

MachineTimes stat_times(const char* text, bool niced_are_free) {
  MachineTimes t;
  for (const char* line = text; line && std::strncmp(line, "cpu", 3) == 0;) {  // cpu lines first
    if (line[3] != ' ') {
      ++t.cpus;  // "cpu0 ...": one core
    } else {
      // "cpu  user nice system idle iowait irq softirq steal ...": the whole machine.
      double field[8] = {};
      const int n = std::sscanf(line + 3, "%lf %lf %lf %lf %lf %lf %lf %lf", &field[0], &field[1],
                                &field[2], &field[3], &field[4], &field[5], &field[6], &field[7]);
      if (n < 5) break;
      for (int i = 0; i < n; ++i) t.all_ticks += field[i];
      t.free_ticks = (niced_are_free ? field[1] : 0) + field[3] + field[4];
    }
    line = std::strchr(line, '\n');
    if (line) ++line;
  }
  if (t.all_ticks <= 0) t.cpus = 0;
  return t;
}

MachineTimes machine_times() {
  std::FILE* f = std::fopen("/proc/stat", "r");
  if (!f) return {};
  // the cpu lines come first, under 100 bytes a core: 64 KiB holds those of ~600 cores.
  static thread_local char text[1 << 16];
  const std::size_t n = std::fread(text, 1, sizeof text - 1, f);
  std::fclose(f);
  text[n] = 0;
  errno = 0;
  const int nice = getpriority(PRIO_PROCESS, 0);  // -1 is also a priority: errno tells
  return stat_times(text, errno == 0 && nice <= 0);
}

double free_cores(const MachineTimes& start, const MachineTimes& end) {
  const double all = end.all_ticks - start.all_ticks;
  if (start.cpus == 0 || end.cpus != start.cpus || !(all > 0)) return 0;
  return (end.free_ticks - start.free_ticks) / all * end.cpus;
}

ThreadGovernor::ThreadGovernor(int threads, std::ostream* log)
    : threads_(threads),
      current_(threads),
      log_(log),
      trace_(std::getenv("TALUS_GOVERNOR_TRACE") != nullptr),
      backoff_(first_backoff) {
  if (threads_ > 1) start_window(Clock::now());
}

int team_size(double free, int current, int most) {
  // a thread for each core that stood free; free_share of a core counts as one (the kernel's
  // own work, a reading's edges).
  const int more = static_cast<int>(std::floor(free + 1 - free_share));
  return std::clamp(current + std::max(more, 0), 1, most);
}

void ThreadGovernor::start_window(Clock::time_point now, const TeamReading* team,
                                  const MachineTimes* times) {
  window_start_ = now;
  // what the window's end is set against: the team's waits where there is a team, the
  // machine's free cores where the run has fewer threads than its own; the last window's end
  // readings where it took them (the team's only while the thread count is unchanged).
  if (current_ > 1) start_reading_ = team ? *team : read_team(current_);
  if (current_ < threads_) start_times_ = times ? *times : machine_times();
}

void ThreadGovernor::use(int threads) {
  current_ = threads;
  omp_set_num_threads(threads);
}

void ThreadGovernor::check() {
  if (threads_ <= 1) return;
  const Clock::time_point now = Clock::now();
  const std::chrono::duration<double> elapsed = now - window_start_;
  const bool on_one = current_ == 1;
  const bool by_wait = !start_reading_.waited_s.empty();  // the kernel keeps schedstat
  if (elapsed < (by_wait && !on_one ? wait_window : preemption_window)) return;
  (on_one                 ? seconds_on_one_
   : current_ == threads_ ? seconds_on_all_
                          : seconds_on_fewer_) += elapsed.count();
  const bool counts_cores = start_times_.cpus > 0 && current_ < threads_;
  if (on_one) {
    if (now < probe_due_) return start_window(now);
    // the machine's own count of free cores where it keeps one: no window on a shared core
    // to find it still shared, and a team of the cores that stood free (one core taken of
    // many leaves the others theirs). without it, a probe with all threads.
    int team = threads_;
    MachineTimes end_times;
    if (counts_cores) {
      end_times = machine_times();
      const double free = free_cores(start_times_, end_times);
      if (trace_) fmt::print(stderr, "governor: 1 thread, {:.2f} cores free\n", free);
      team = team_size(free, 1, threads_);
    }
    use(team);
    return start_window(now, nullptr, counts_cores ? &end_times : nullptr);
  }
  const TeamReading end_team = read_team(current_);
  const CoreShare share = core_share(start_reading_, end_team, elapsed.count());
  if (trace_) fmt::print(stderr, "governor: {} threads, {}\n", current_, reading_text(share));
  if (!share.taken) {
    backoff_ = first_backoff;  // the cores are ours
    // a team smaller than the run's own grows by the cores that stood free beside it.
    const int before = current_;
    MachineTimes end_times;
    if (counts_cores) {
      end_times = machine_times();
      use(team_size(free_cores(start_times_, end_times), current_, threads_));
    }
    return start_window(now, current_ == before ? &end_team : nullptr,
                        counts_cores ? &end_times : nullptr);
  }
  ++give_ways_;
  if (log_ && give_ways_ == 1)
    *log_ << fmt::format(
        "  the cores are busy ({}): 1 thread, then as many as there are free cores\n",
        reading_text(share));
  use(1);
  probe_due_ = now + std::chrono::duration_cast<Clock::duration>(backoff_);
  backoff_ = std::min<std::chrono::duration<double>>(backoff_ * 2, longest_backoff);
  start_window(now);
}

nlohmann::json ThreadGovernor::summary() const {
  return {{"threads", threads_},
          {"wall_s_on_all_threads", seconds_on_all_},
          {"wall_s_on_one_thread", seconds_on_one_},
          {"wall_s_on_fewer_threads", seconds_on_fewer_},
          {"gave_way", give_ways_},
          {"sign", start_reading_.waited_s.empty() ? "preemptions" : "run-queue wait"}};
}

}  // namespace talus::runner
