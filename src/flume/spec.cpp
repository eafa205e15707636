#include "flume/spec.h"

namespace talus::flume {

FlumeSections& sections(scenario::ScenarioSpec& spec) {
  if (!std::any_cast<FlumeSections>(&spec.sections)) spec.sections = FlumeSections{};
  return *std::any_cast<FlumeSections>(&spec.sections);
}

const FlumeSections& sections(const scenario::ScenarioSpec& spec) {
  static const FlumeSections defaults;
  const FlumeSections* own = std::any_cast<FlumeSections>(&spec.sections);
  return own ? *own : defaults;
}

}  // namespace talus::flume
