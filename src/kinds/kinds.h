#pragma once
// the scenario kinds talus knows (the flume, src/flume/), and the runs that start from a spec:
// scenario.kind picks the kind, its key table reads the scenario. a new kind is a folder of its
// own, its table added in add_known_kinds and one line in make_kind.
#include <memory>

#include "runner/run_driver.h"
#include "runner/scenario_kind.h"
#include "scenario/spec.h"

namespace talus::kinds {

// adds every known kind's key table to the scenario layer's (kind_table.h); once, before a
// scenario is read (talus's main, a test's set-up). calling it again changes nothing.
void add_known_kinds();

// the kind a scenario names in scenario.kind.
std::unique_ptr<runner::ScenarioKind> make_kind(const scenario::ScenarioSpec& spec);

// a new run of the scenario's kind into options.out.
runner::RunResult run_scenario(const scenario::ScenarioSpec& spec,
                               const runner::RunOptions& options);

// continues the run in options.out from its checkpoint.bin, as the kind its scenario names.
runner::RunResult resume_run(const runner::RunOptions& options);

}  // namespace talus::kinds
