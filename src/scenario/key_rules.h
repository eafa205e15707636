#pragma once
// the rules between keys: each key's own range is in its table; a rule ties a pair (or group)
// of keys that can contradict each other. a scenario is checked against every rule of its
// kind's table (kind_table.h) before any work, and a contradiction is refused naming the keys
// and their values. here: the shared rules, in blocks a kind's table lists beside its own.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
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

// the grading; the run's whole sampling intervals; the report's window and smoothing.
std::vector<KeyRule> grain_rules();
std::vector<KeyRule> run_rules();
std::vector<KeyRule> report_rules();

// the rules of a kind's table.
const std::vector<KeyRule>& key_rules(std::string_view kind = default_kind);

// the first rule of its kind the spec breaks, as a ScenarioError ("where: key: what").
void validate(const ScenarioSpec& spec, const std::string& where);

// the rules of a kind as comment lines for `talus keys`.
std::string key_rules_text(std::string_view kind = default_kind);

}  // namespace talus::scenario
