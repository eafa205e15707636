#pragma once
// scenario file (toml) -> validated spec. unknown keys, wrong types and values out of range
// are errors that name the file, line and column, and the key (with the nearest valid one).
#include <filesystem>
#include <string>
#include <vector>

#include "scenario/keys.h"
#include "scenario/spec.h"

namespace talus::scenario {

// applies one "key=value" (value in toml syntax; a bare word is taken as a string).
void apply_override(ScenarioSpec& spec, const std::string& assignment);

// reads the file (defaults for every key it leaves out), applies the overrides in order, and
// validates the result.
ScenarioSpec load_scenario(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides = {});

// the same from toml text (tests, and scenarios built in memory); `name` stands for the file.
ScenarioSpec parse_scenario(std::string_view text, const std::string& name,
                            const std::vector<std::string>& overrides = {});

// the kind a scenario file and its overrides name, read without the rest of it (a plan's keys
// are looked up in that kind's table before the scenario, which may be valid only with them,
// is loaded). a file that does not read names the default kind: its load then says why.
std::string scenario_kind_of(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides = {});

}  // namespace talus::scenario
