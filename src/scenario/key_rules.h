#pragma once
// the rules between keys: each key's own range is in keys.cpp; here is every pair (or group)
// of keys that can contradict each other, in one table. a scenario is checked against all of
// them before any work, and a contradiction is refused naming the keys and their values.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "scenario/spec.h"

namespace talus::scenario {

// what breaks a rule: the key to blame (one of the rule's) and the values that contradict.
struct Contradiction {
  std::string key;
  std::string what;
};

struct KeyRule {
  std::vector<std::string> keys;  // the keys it ties together
  std::string holds;              // what must hold, in words (talus keys prints it)
  std::function<std::optional<Contradiction>(const ScenarioSpec&)> check;
};

const std::vector<KeyRule>& key_rules();

// the first rule the spec breaks, as a ScenarioError ("where: key: what").
void validate(const ScenarioSpec& spec, const std::string& where);

// the rules as comment lines for `talus keys`.
std::string key_rules_text();

}  // namespace talus::scenario
