#pragma once
// each scenario kind's table of keys and rules: the shared ones (shared_keys.h, key_rules.h)
// and the kind's own. a scenario is read, checked, written and resolved through the table of
// the kind it names, so a kind sees no key or rule of another. the tables are added once, at
// start (talus adds its kinds' in src/kinds/kinds.cpp, a test may add one of its own).
#include <string>
#include <string_view>
#include <vector>

#include "scenario/key_rules.h"
#include "scenario/keys.h"

namespace talus::scenario {

struct KindTable {
  std::string kind;            // the name scenario.kind gives it
  std::vector<Key> keys;       // in the order `talus keys` prints them
  std::vector<KeyRule> rules;  // in the order they are checked
};

// adds a kind's table, or replaces the one of the same name.
void add_kind_table(KindTable table);

// the table of a kind. a kind no table was added for is read with the default kind's table,
// whose scenario.kind key then refuses the name; without that, with the shared keys and rules
// alone.
const KindTable& kind_table(std::string_view kind);

// the shared keys and rules alone (scenario.kind takes any name).
const KindTable& shared_table();

}  // namespace talus::scenario
