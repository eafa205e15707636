#include "inputs.h"

#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "flume/keys.h"
#include "flume/sample.h"
#include "flume/test_name.h"
#include "runner/checkpoint.h"
#include "scenario/key_rules.h"
#include "scenario/keys.h"
#include "scenario/kind_table.h"
#include "scenario/scenario_file.h"

namespace talus::fuzz {
namespace {

[[noreturn]] void broken(const std::string& what) {
  std::fprintf(stderr, "talus fuzz: %s\n", what.c_str());
  std::abort();
}

// the flume's table, the one kind the readers hold (talus adds it in src/kinds/kinds.cpp).
void add_flume_table() {
  static const bool added = (scenario::add_kind_table(flume::kind_table()), true);
  (void)added;
}

}  // namespace

void scenario_input(std::string_view bytes) {
  add_flume_table();
  const std::string text(bytes);
  std::vector<std::string> overrides;
  for (size_t at = 0; at < text.size();) {
    const size_t end = std::min(text.find('\n', at), text.size());
    if (text.compare(at, 5, "#set ") == 0) overrides.push_back(text.substr(at + 5, end - at - 5));
    at = end + 1;
  }
  scenario::ScenarioSpec spec;
  try {
    spec = scenario::parse_scenario(text, "fuzz.toml", overrides);
  } catch (const scenario::ScenarioError&) {
    return;  // refused, with a message: what bad input should get
  }
  // what a run does with an accepted scenario before any work: its name, its grain count, its
  // resolved form (run.json, a checkpoint), read back as a resumed run does.
  (void)flume::test_name(spec);
  if (flume::eq6_grain_count(spec) < 0) broken("a negative grain count");
  const nlohmann::json resolved = scenario::resolved_json(spec);
  scenario::ScenarioSpec back;
  try {
    back = scenario::spec_from_json(resolved);
    scenario::validate(back, "read back");
  } catch (const scenario::ScenarioError& e) {
    broken(std::string("an accepted scenario is refused when read back: ") + e.what());
  }
  if (scenario::resolved_json(back) != resolved)
    broken("an accepted scenario reads back as another: " + resolved.dump());
}

void checkpoint_input(std::string_view bytes) {
  if (bytes.empty()) return;
  add_flume_table();
  const std::string rest(bytes.substr(1));
  const std::string file = (bytes[0] & 1) ? runner::frame_checkpoint_payload(rest) : rest;
  runner::Checkpoint c;
  try {
    c = runner::parse_checkpoint(file, "fuzz.bin");
  } catch (const runner::CheckpointError&) {
    return;
  }
  // what resume does next with the scenario and the progress it holds.
  try {
    const scenario::ScenarioSpec spec =
        scenario::spec_from_json(nlohmann::json::parse(c.scenario_json));
    const nlohmann::json progress = nlohmann::json::parse(c.progress_json);
    (void)spec, (void)progress;
  } catch (const nlohmann::json::exception&) {
  } catch (const scenario::ScenarioError&) {
  }
}

}  // namespace talus::fuzz
