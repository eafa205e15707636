#include "flume/test_name.h"

#include <fmt/format.h>

#include <cmath>

namespace talus::flume {

using scenario::ScenarioSpec;

std::string test_name(const ScenarioSpec& s) {
  const std::string test = fmt::format("L{}-H{}-a{}", std::lround(sections(s).sample.length * 100),
                                       std::lround(sections(s).sample.height * 100),
                                       std::lround(sections(s).flume.slope_deg));
  // barriers upstream of the end wall make another test: no paper value is compared with it.
  const size_t barriers = sections(s).flume.barriers.x.size();
  if (barriers == 0) return test;
  return fmt::format("{}-with-{}-barrier{}", test, barriers, barriers > 1 ? "s" : "");
}

}  // namespace talus::flume
