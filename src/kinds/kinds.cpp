#include "kinds/kinds.h"

#include "flume/flume_kind.h"
#include "flume/keys.h"
#include "scenario/keys.h"
#include "scenario/kind_table.h"

namespace talus::kinds {

void add_known_kinds() {
  static const bool added = (scenario::add_kind_table(flume::kind_table()), true);
  (void)added;
}

std::unique_ptr<runner::ScenarioKind> make_kind(const scenario::ScenarioSpec& spec) {
  if (spec.scenario.kind == "flume") return flume::make_flume_kind(spec);
  throw scenario::ScenarioError("scenario.kind = \"" + spec.scenario.kind + "\": not a kind",
                                "scenario.kind");
}

runner::RunResult run_scenario(const scenario::ScenarioSpec& spec,
                               const runner::RunOptions& options) {
  return runner::run_kind(make_kind(spec), spec, options);
}

runner::RunResult resume_run(const runner::RunOptions& options) {
  return runner::resume_run(options, make_kind);
}

}  // namespace talus::kinds
