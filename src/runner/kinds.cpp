// the scenario kinds talus knows: scenario.kind selects one (keys.cpp lists the choices).
#include "runner/flume_kind.h"
#include "runner/scenario_kind.h"
#include "scenario/keys.h"

namespace talus::runner {

std::unique_ptr<ScenarioKind> make_kind(const scenario::ScenarioSpec& spec) {
  if (spec.scenario.kind == "flume") return make_flume_kind(spec);
  throw scenario::ScenarioError("scenario.kind = \"" + spec.scenario.kind + "\": not a kind",
                                "scenario.kind");
}

}  // namespace talus::runner
