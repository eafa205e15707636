#include "campaign/sweep.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>

#include "campaign/mpi_pool.h"
#include "io/atomic_write.h"
#include "runner/folder_lock.h"
#include "runner/output_files.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* sweep_marker = ".talus-sweep";

// what must match for a rerun to continue a sweep: all but the number of seeds.
json identity(const json& plan) {
  return {plan.at("scenario"), plan.at("set"), plan.at("points"), plan.at("first_seed")};
}

void remove_folder(const fs::path& out) {
  std::error_code ec;
  runner::remove_all_but_lock(out, ec);
  if (ec)
    throw runner::OutputError(
        fmt::format("--out {}: cannot remove the previous sweep: {}", out.string(), ec.message()));
}

}  // namespace

void prepare_sweep_folder(const fs::path& out, const Plan& plan, bool force) {
  std::error_code ec;
  const json wanted = plan.json();
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec))
      throw runner::OutputError(fmt::format("--out {}: exists and is not a folder", out.string()));
    if (fs::exists(out / "sweep.json", ec)) {
      json found;
      try {
        std::ifstream in(out / "sweep.json");
        found = json::parse(in);
      } catch (const json::exception& e) {
        throw runner::OutputError(
            fmt::format("{}: unreadable: {}", (out / "sweep.json").string(), e.what()));
      }
      if (identity(found) != identity(wanted)) {
        if (!force)
          throw runner::OutputError(fmt::format(
              "--out {}: holds a sweep of another plan (scenario, --set, grid or first seed "
              "differ); give --force to replace it, or another folder",
              out.string()));
        remove_folder(out);
      } else if (force) {
        remove_folder(out);
      }
    } else {
      // a sweep stopped between its marker and its sweep.json leaves the marker: still a sweep.
      for (const auto& entry : fs::directory_iterator(out, ec))
        if (entry.path().filename() != "cases" && entry.path().filename() != runner::lock_file &&
            entry.path().filename() != sweep_marker)
          throw runner::OutputError(fmt::format(
              "--out {}: the folder holds files that are not a talus sweep ({}); choose another "
              "folder",
              out.string(), entry.path().filename().string()));
      if (force) remove_folder(out);
    }
  }
  fs::create_directories(out, ec);
  if (ec)
    throw runner::OutputError(
        fmt::format("--out {}: cannot create the folder: {}", out.string(), ec.message()));
  // a case folder holding another scenario's run is refused now, before anything runs.
  for (const Case& c : plan.cases) case_state(out / c.dir, c);
  std::ofstream(out / sweep_marker) << "talus sweep folder\n";
  try {
    io::write_atomically(out / "sweep.json", wanted.dump(2) + "\n");
  } catch (const std::runtime_error& e) {
    throw runner::OutputError(e.what());
  }
}

namespace {

// the outcomes of a sweep that runs nothing: finished cases count, the others do not.
std::vector<CaseOutcome> finished_outcomes(const fs::path& out, const std::vector<Case>& cases) {
  std::vector<CaseOutcome> outcomes;
  for (const Case& c : cases) {
    CaseOutcome o;
    if (case_state(out / c.dir, c) == CaseState::finished)
      o.status = CaseStatus::finished_before;
    else
      o.error = "not finished (tables only)";
    outcomes.push_back(o);
  }
  return outcomes;
}

}  // namespace

SweepResult run_sweep(const Plan& plan, const SweepOptions& o, const MpiWorld* world) {
  const bool root_rank = !world || world->rank() == 0;
  int ready = 0;
  // rank 0 holds the sweep's folder from its preparation to its tables (each case its own);
  // tables only take no lock: they read finished cases and write whole files, which a sweep
  // still running rewrites when it ends.
  std::optional<runner::FolderLock> lock;
  if (root_rank) {
    try {
      if (!o.tables_only) lock.emplace(o.out);
      std::error_code ec;
      if (o.tables_only && !fs::exists(o.out / "sweep.json", ec))
        throw runner::OutputError(
            fmt::format("--out {}: holds no sweep to tabulate (--tables-only)", o.out.string()));
      prepare_sweep_folder(o.out, plan, o.force && !o.tables_only);
    } catch (const runner::OutputError& e) {
      std::cerr << "talus: " << e.what() << "\n";
      ready = 2;
    }
  }
  if (world) ready = world->broadcast(ready);
  if (ready != 0) return {ready, {}};

  std::vector<CaseOutcome> outcomes;
  if (o.tables_only) {
    if (root_rank) outcomes = finished_outcomes(o.out, plan.cases);
  } else {
    outcomes = world ? run_cases_mpi(o.out, plan.cases, o.pool, *world)
                     : run_cases(o.out, plan.cases, o.pool);
  }
  int code = 0;
  std::vector<PointTable> tables;
  if (root_rank) {
    std::size_t finished = 0;
    for (const CaseOutcome& c : outcomes) {
      if (o.tables_only) {
        finished += c.status == CaseStatus::finished_before;
        continue;
      }
      if (c.status == CaseStatus::interrupted) code = 128 + c.signal;
      if (c.status == CaseStatus::failed && code < 128) code = std::max(code, c.exit_code);
    }
    tables = point_tables(o.out, plan, outcomes);
    write_tables(o.out, plan, tables, o.pool.log);
    if (o.pool.log) {
      for (const PointTable& t : tables) {
        for (std::size_t k = 0; k < t.metrics.size(); ++k) {
          if (t.metrics[k].name != "curves.F_total.peak") continue;
          const Statistics& s = t.stats[k];
          const std::string name = t.label.empty() ? "ensemble" : t.label;
          if (s.n < 2)
            *o.pool.log << fmt::format("  {}: F_total peak {:.4g} {} ({} case)\n", name, s.mean,
                                       t.metrics[k].unit, s.n);
          else
            *o.pool.log << fmt::format(
                "  {}: F_total peak {:.4g} ± {:.2g} {} (95 % of the mean, "
                "{} cases, cv {:.1f} %)\n",
                name, s.mean, s.ci95_half, t.metrics[k].unit, s.n, 100 * s.cv);
        }
      }
      *o.pool.log << fmt::format("  tables: {}\n", (o.out / "ensemble.csv").string());
      if (o.tables_only)
        *o.pool.log << fmt::format("  tables only: {} of {} cases finished so far\n", finished,
                                   outcomes.size());
      if (code >= 128)
        *o.pool.log << "talus: stopped by a signal; run the same command again to continue\n";
    }
  }
  if (world) code = world->broadcast(code);
  return {code, std::move(tables)};
}

}  // namespace talus::campaign
