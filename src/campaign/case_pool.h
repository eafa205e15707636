#pragma once
// runs a plan's cases: each one an ordinary run (run_scenario into its folder), resumed from
// its checkpoint if one was stopped, skipped if finished, so a sweep restarted after a signal
// or a kill continues where it was. a pool of `jobs` cases at once on this machine, each with
// `threads` threads; the mpi pool (mpi_pool.h) hands the same cases to ranks.
#include <chrono>
#include <filesystem>
#include <mutex>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "campaign/case_plan.h"

namespace talus::campaign {

struct PoolOptions {
  int jobs = 1;                   // cases at once on this machine (this rank)
  int threads = 1;                // threads of each case
  double checkpoint_every = 0.5;  // simulated s: what a kill -9 can lose of a case
  std::ostream* log = nullptr;    // one line per case started and finished, with an eta
};

enum class CaseStatus { finished_before, ran, failed, interrupted };

struct CaseOutcome {
  CaseStatus status = CaseStatus::failed;
  double wall_s = 0;
  int exit_code = 0;  // as `talus run` would exit: 1 failure, 2 bad input, 3 diverged
  std::string error;  // failed: the message
  int signal = 0;     // interrupted: the signal
};

// what a case's folder holds. throws runner::OutputError when it holds a run of another
// scenario (the message names the first key that differs).
enum class CaseState { absent, started, resumable, unreported, finished };
CaseState case_state(const std::filesystem::path& dir, const Case& c);

// one case, whatever its state; exceptions become the outcome.
CaseOutcome run_case(const std::filesystem::path& root, const Case& c, const PoolOptions& o);

// hands out the cases in plan order and prints the progress of the whole plan.
class CaseQueue {
 public:
  CaseQueue(const std::vector<Case>& cases, const std::filesystem::path& root, const PoolOptions& o,
            int slots);
  std::optional<std::size_t> next();  // none once all are out or a stop is asked for
  void done(std::size_t i, const CaseOutcome& outcome);
  void stop() { stopped_ = true; }
  std::vector<CaseOutcome> outcomes() const { return outcomes_; }

 private:
  using clock = std::chrono::steady_clock;
  const std::vector<Case>& cases_;
  PoolOptions o_;
  int slots_;
  std::mutex lock_;
  std::size_t next_ = 0, finished_ = 0, ran_ = 0;
  double ran_seconds_ = 0;
  bool stopped_ = false;
  std::vector<CaseOutcome> outcomes_;
  std::vector<std::optional<clock::time_point>> started_;
  std::string eta() const;
};

// every case through a local pool of o.jobs workers; outcomes in plan order.
std::vector<CaseOutcome> run_cases(const std::filesystem::path& root,
                                   const std::vector<Case>& cases, const PoolOptions& o);

}  // namespace talus::campaign
