#pragma once
// a sweep or an ensemble from start to tables: its folder checked and marked, its cases run
// (a local pool, or over mpi ranks), then the tables of every point. rerun into the same
// folder, it skips finished cases and resumes stopped ones, so the tables come out the same
// however often it was stopped.
#include <filesystem>
#include <ostream>

#include "campaign/case_plan.h"
#include "campaign/case_pool.h"
#include "campaign/ensemble_tables.h"

namespace talus::campaign {

class MpiWorld;

struct SweepOptions {
  std::filesystem::path out;
  bool force = false;  // replace a sweep of another plan in `out`
  // run nothing: the tables of the cases finished so far (a sweep still running elsewhere,
  // or stopped), the others listed as not finished.
  bool tables_only = false;
  PoolOptions pool;
};

// DIR/sweep.json records the plan. a folder is taken when it is new, empty, holds a sweep of
// the same plan (seeds may differ: the cases common to both are kept), or holds only cases/
// (cases made by `talus run` into the layout count when their scenario is the case's).
// throws runner::OutputError otherwise, or for a case folder holding another scenario's run.
void prepare_sweep_folder(const std::filesystem::path& out, const Plan& plan, bool force);

struct SweepResult {
  // 0 all cases finished, 128 + signal when stopped (run it again to continue), else the
  // worst case's (1 failed, 2 bad input, 3 diverged).
  int exit_code = 0;
  std::vector<PointTable> tables;  // of the finished cases; empty on ranks other than 0
};

// `world` null: the local pool.
SweepResult run_sweep(const Plan& plan, const SweepOptions& options, const MpiWorld* world);

}  // namespace talus::campaign
