#include "campaign/case_pool.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <thread>

#include "analysis/report.h"
#include "io/python.h"
#include "kinds/kinds.h"
#include "runner/checkpoint.h"
#include "runner/folder_lock.h"
#include "runner/output_files.h"
#include "runner/run_driver.h"
#include "runner/stop_request.h"
#include "scenario/keys.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

void check_scenario(const fs::path& dir, const json& found, const Case& c) {
  if (const auto difference = scenario::scenario_difference(found, c.spec, "the sweep's case"))
    throw runner::OutputError(fmt::format(
        "{}: holds a run of another scenario ({}); give --force to replace the whole sweep",
        dir.string(), *difference));
}

json read_json(const fs::path& file) {
  std::ifstream in(file);
  return json::parse(in);
}

}  // namespace

CaseState case_state(const fs::path& dir, const Case& c) {
  std::error_code ec;
  if (!fs::exists(dir, ec)) return CaseState::absent;
  if (fs::exists(dir / "run.json", ec)) {
    json run;
    try {
      run = read_json(dir / "run.json");
    } catch (const json::exception& e) {
      throw runner::OutputError(
          fmt::format("{}: unreadable: {}", (dir / "run.json").string(), e.what()));
    }
    check_scenario(dir, run.value("scenario", json()), c);
    return fs::exists(dir / "summary.json", ec) ? CaseState::finished : CaseState::unreported;
  }
  if (fs::exists(dir / "checkpoint.bin", ec)) {
    const runner::Checkpoint checkpoint = runner::read_checkpoint(dir / "checkpoint.bin");
    check_scenario(dir, json::parse(checkpoint.scenario_json), c);
    return CaseState::resumable;
  }
  return CaseState::started;
}

CaseOutcome run_case(const fs::path& root, const Case& c, const PoolOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir = root / c.dir;
  CaseOutcome outcome;
  try {
    const CaseState state = case_state(dir, c);
    if (state == CaseState::finished) {
      outcome.status = CaseStatus::finished_before;
      return outcome;
    }
    // the case's run and its report under one lock: no other process writes it meanwhile.
    const runner::FolderLock lock(dir);
    runner::RunOptions run;
    run.out = dir;
    run.threads = o.threads;
    run.checkpoint_every = o.checkpoint_every;
    run.force = true;  // a case started and killed before its first checkpoint starts again
    if (state == CaseState::resumable) kinds::resume_run(run);
    if (state == CaseState::absent || state == CaseState::started) kinds::run_scenario(c.spec, run);
    try {
      analysis::write_report(dir);
    } catch (const io::PythonError&) {
      // summary.json and smoothed.csv are written before the figures: the tables have them.
    }
    outcome.status = CaseStatus::ran;
  } catch (const runner::Interrupted& e) {
    outcome.status = CaseStatus::interrupted;
    outcome.signal = e.signal;
  } catch (const runner::DivergenceError& e) {
    outcome.error = e.what();
    outcome.exit_code = 3;
  } catch (const runner::WriteError& e) {
    outcome.error = e.what();
    outcome.exit_code = 4;
  } catch (const runner::OutputError& e) {
    outcome.error = e.what();
    outcome.exit_code = 2;
  } catch (const runner::CheckpointError& e) {
    outcome.error = e.what();
    outcome.exit_code = 2;
  } catch (const std::exception& e) {
    outcome.error = e.what();
    outcome.exit_code = 1;
  }
  outcome.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

CaseQueue::CaseQueue(const std::vector<Case>& cases, const fs::path& root, const PoolOptions& o,
                     int slots)
    : cases_(cases),
      o_(o),
      slots_(std::max(1, slots)),
      outcomes_(cases.size()),
      started_(cases.size()) {
  std::size_t finished = 0;
  for (const Case& c : cases) {
    std::error_code ec;
    finished += fs::exists(root / c.dir / "summary.json", ec) ? 1 : 0;
  }
  if (o_.log)
    *o_.log << fmt::format("sweep: {} cases, {} finished before; {} at a time, {} thread{} each\n",
                           cases.size(), finished, slots_, o_.threads, o_.threads == 1 ? "" : "s")
            << std::flush;
}

std::optional<std::size_t> CaseQueue::next() {
  std::lock_guard<std::mutex> guard(lock_);
  if (stopped_ || runner::stop_signal() != 0 || next_ >= cases_.size()) return std::nullopt;
  started_[next_] = clock::now();
  return next_++;
}

std::string CaseQueue::eta() const {
  if (ran_ == 0) return "";
  const double mean = ran_seconds_ / static_cast<double>(ran_);
  double left = static_cast<double>(cases_.size() - next_) * mean;
  for (std::size_t i = 0; i < cases_.size(); ++i)
    if (started_[i])
      left +=
          std::max(0.0, mean - std::chrono::duration<double>(clock::now() - *started_[i]).count());
  left /= slots_;
  return left < 120 ? fmt::format("; eta {:.0f} s", left)
                    : fmt::format("; eta {:.0f} min", left / 60);
}

void CaseQueue::done(std::size_t i, const CaseOutcome& outcome) {
  std::lock_guard<std::mutex> guard(lock_);
  outcomes_[i] = outcome;
  started_[i].reset();
  ++finished_;
  if (outcome.status == CaseStatus::ran) ++ran_, ran_seconds_ += outcome.wall_s;
  if (outcome.status == CaseStatus::interrupted) stopped_ = true;
  if (!o_.log) return;
  const std::string what =
      outcome.status == CaseStatus::finished_before ? "finished before"
      : outcome.status == CaseStatus::ran
          ? (outcome.wall_s < 120 ? fmt::format("done in {:.1f} s", outcome.wall_s)
                                  : fmt::format("done in {:.1f} min", outcome.wall_s / 60))
      : outcome.status == CaseStatus::interrupted ? "stopped (checkpoint written)"
                                                  : "FAILED: " + outcome.error;
  *o_.log << fmt::format("  [{}/{}] {}: {}{}\n", finished_, cases_.size(), cases_[i].name(), what,
                         eta())
          << std::flush;
}

std::vector<CaseOutcome> run_cases(const fs::path& root, const std::vector<Case>& cases,
                                   const PoolOptions& o) {
  const int workers = std::max(1, std::min<int>(o.jobs, static_cast<int>(cases.size())));
  CaseQueue queue(cases, root, o, workers);
  if (workers == 1) {
    // one case at a time runs on this thread: openmp teams started from another thread ran a
    // 2-thread case at 0.6 of its speed (1,215 against 1,989 steps/s, libgomp).
    while (const auto i = queue.next()) queue.done(*i, run_case(root, cases[*i], o));
    return queue.outcomes();
  }
  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w)
    pool.emplace_back([&] {
      while (const auto i = queue.next()) queue.done(*i, run_case(root, cases[*i], o));
    });
  for (auto& t : pool) t.join();
  return queue.outcomes();
}

}  // namespace talus::campaign
