#include "scenario/test_name.h"

#include <fmt/format.h>

#include <cmath>

namespace talus::scenario {

std::string test_name(const ScenarioSpec& s) {
  return fmt::format("L{}-H{}-a{}", std::lround(s.sample.length * 100),
                     std::lround(s.sample.height * 100), std::lround(s.flume.slope_deg));
}

}  // namespace talus::scenario
