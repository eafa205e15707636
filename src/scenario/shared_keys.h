#pragma once
// the keys every kind shares, in blocks a kind's table lists beside its own (kind_table.h):
// scenario.kind, the grains, the contact law, the run and the report.
#include <string>
#include <vector>

#include "scenario/keys.h"

namespace talus::scenario {

// scenario.kind, with the kind's own meaning and the names it answers to.
Key kind_key(std::string meaning, std::vector<std::string> choices);
std::vector<Key> grain_keys();
std::vector<Key> contact_keys();
std::vector<Key> run_keys();
std::vector<Key> report_keys();

}  // namespace talus::scenario
