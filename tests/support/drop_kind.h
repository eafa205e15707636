#pragma once
// a second scenario kind, for tests only, beside the flume: a ball dropped on a plate. its
// table holds the shared keys and rules and its own, none of the flume's.
#include <any>

#include "scenario/key_makers.h"
#include "scenario/key_rules.h"
#include "scenario/keys.h"
#include "scenario/kind_table.h"
#include "scenario/shared_keys.h"

namespace talus::testing {

// the kind's own section: a ball dropped from a height.
struct DropSections {
  double height = 0.1;  // drop.height, m
};

inline DropSections& drop(scenario::ScenarioSpec& s) {
  if (!std::any_cast<DropSections>(&s.sections)) s.sections = DropSections{};
  return *std::any_cast<DropSections>(&s.sections);
}

inline scenario::KindTable drop_table() {
  std::vector<scenario::Key> keys = {
      scenario::kind_key("a ball dropped on a plate (a test's kind)", {"drop"}),
      scenario::key::positive("drop.height", "m, of the ball's centre above the plate",
                              [](scenario::ScenarioSpec& s) -> double& { return drop(s).height; })};
  for (auto block :
       {scenario::grain_keys, scenario::contact_keys, scenario::run_keys, scenario::report_keys})
    for (scenario::Key& k : block()) keys.push_back(std::move(k));
  std::vector<scenario::KeyRule> rules;
  for (auto block : {scenario::grain_rules, scenario::run_rules, scenario::report_rules})
    for (scenario::KeyRule& r : block()) rules.push_back(std::move(r));
  return {"drop", std::move(keys), std::move(rules)};
}

}  // namespace talus::testing
