#include "flume/net_rules.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "flume/net.h"
#include "flume/spec.h"

namespace talus::flume {
namespace {

using scenario::Contradiction;
using scenario::KeyRule;
using scenario::ScenarioSpec;
using Found = std::optional<Contradiction>;

constexpr const char* list_key = "flume.nets";

std::string entry(size_t i, const char* leaf) {
  return fmt::format("flume.nets[{}].{}", i, leaf);
}

Found entries_whole(const ScenarioSpec& s) {
  const auto& list = sections(s).flume.nets;
  if (list.size() > 1)
    return Contradiction{list_key, fmt::format("flume.nets holds {} nets: one net a flume for now "
                                               "(its energies are the world's wires')",
                                               list.size())};
  for (size_t i = 0; i < list.size(); ++i) {
    const NetSpec& n = list[i];
    if (n.name.empty() || n.name.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTU"
                                                   "VWXYZ0123456789_-") != std::string::npos)
      return Contradiction{list_key,
                           fmt::format("{} = \"{}\": a name of letters, digits, '_' and '-' (it "
                                       "heads columns of anchors.csv and net.csv)",
                                       entry(i, "name"), n.name)};
    if (!n.x)
      return Contradiction{
          list_key, fmt::format("{} is unset: a net needs its foot on the base", entry(i, "x"))};
    if (n.strain.size() != n.stress.size())
      return Contradiction{
          list_key,
          fmt::format("{} holds {} points and {} {}: one stress for each strain",
                      entry(i, "strain"), n.strain.size(), entry(i, "stress"), n.stress.size())};
    for (size_t j = 1; j < n.strain.size(); ++j) {
      if (!(n.strain[j] > n.strain[j - 1]))
        return Contradiction{
            list_key, fmt::format("{}[{}] = {:g}: strains must increase (the one before is {:g})",
                                  entry(i, "strain"), j, n.strain[j], n.strain[j - 1])};
      if (n.stress[j] < n.stress[j - 1])
        return Contradiction{
            list_key,
            fmt::format("{}[{}] = {:g} Pa: stresses must not decrease (the one before is {:g})",
                        entry(i, "stress"), j, n.stress[j], n.stress[j - 1])};
    }
    // what the law itself refuses, beyond the above (its own words).
    for (const WireSpec& w : net_wires(n)) {
      const std::string error = wire_spec_error(w, fmt::format("flume.nets[{}]", i));
      if (!error.empty()) return Contradiction{list_key, error};
    }
  }
  return {};
}

Found between_gate_and_end(const ScenarioSpec& s) {
  const auto& list = sections(s).flume.nets;
  const FlumeSpec& f = sections(s).flume;
  const double gate = sections(s).sample.gate_position.value_or(sections(s).sample.length);
  for (size_t i = 0; i < list.size(); ++i) {
    const NetSpec& n = list[i];
    if (!n.x) continue;
    const double a = n.inclination_deg * std::numbers::pi / 180;
    const double top = *n.x + n.height / std::tan(a);  // unit: m, x of its top edge
    if (*n.x > gate && *n.x < f.length && top > gate && top < f.length && n.height <= f.height)
      continue;
    return Contradiction{
        list_key,
        fmt::format("{} = {:g} m: the net's face (foot at x = {:g} m, top edge at x = {:.4g} m, "
                    "height {:g} m) must lie between the gate (x = {:g} m) and the end wall "
                    "(flume.length = {:g} m), no higher than flume.height = {:g} m",
                    entry(i, "x"), *n.x, *n.x, top, n.height, gate, f.length, f.height)};
  }
  return {};
}

Found mesh_fits(const ScenarioSpec& s) {
  const auto& list = sections(s).flume.nets;
  for (size_t i = 0; i < list.size(); ++i) {
    try {
      place_net(list[i], sections(s).flume, i);
    } catch (const std::invalid_argument& e) {
      return Contradiction{list_key, e.what()};
    }
  }
  return {};
}

}  // namespace

std::vector<KeyRule> net_rules() {
  return {
      {{"flume.nets"},
       "one net, named, its foot x set, as many stresses as strains, its wire curve one the law "
       "runs (strains increasing, stresses never decreasing)",
       entries_whole},
      {{"flume.nets", "flume.length", "flume.height", "sample.length", "sample.gate_position"},
       "the net's face between the gate and the end wall, no higher than the flume",
       between_gate_and_end},
      {{"flume.nets", "flume.width"},
       "the net's mesh fitted to the flume: 3 rows or more of twists on its face, its nodes "
       "smaller than its fitted opening and twist",
       mesh_fits},
  };
}

}  // namespace talus::flume
