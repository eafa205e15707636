#pragma once
// a scenario key: dotted name, type, unit, accepted range, and where in the spec it lands; each
// kind's table lists its keys (kind_table.h). the file parser and --set both go through it, so
// both give the same errors.
#include <toml++/toml.h>

#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/spec.h"

namespace talus::scenario {

// bad input: the message names the file or flag, the key and the accepted range.
struct ScenarioError : std::runtime_error {
  ScenarioError(const std::string& message, std::string key_name)
      : std::runtime_error(message), key(std::move(key_name)) {}
  std::string key;
};

// fields: double, std::optional<double>, std::int64_t, std::string, std::vector<double>, and
// an array of tables (toml's [[name]]): a list of entries, each entry a struct whose fields are
// the keys of `entry_keys` (leaf names).
enum class KeyKind { number, optional_number, integer, text, number_list, table_list };

struct Key {
  std::string name;
  KeyKind kind = KeyKind::number;
  std::string meaning;  // with its unit
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false, max_open = false;  // an open bound excludes its value
  std::vector<std::string> choices;         // for text keys
  std::function<void*(ScenarioSpec&)> field;
  bool path = false;  // text: a path from the scenario file's folder (from --set: the working one)
  // table_list only: the keys of one entry, each with `member` (the field in an entry), and
  // the list's size and entries in the spec.
  std::vector<Key> entry_keys;
  std::function<void*(void* entry)> member;  // of an entry key
  std::function<size_t(ScenarioSpec&)> entry_count;
  std::function<void(ScenarioSpec&, size_t)> resize_entries;
  std::function<void*(ScenarioSpec&, size_t)> entry;
};

// the keys of a kind's table (kind_table.h).
const std::vector<Key>& scenario_keys(std::string_view kind = default_kind);
const Key* find_key(std::string_view name, std::string_view kind = default_kind);
std::string nearest_key(std::string_view name, std::string_view kind = default_kind);
// the candidate nearest to `name` by edit distance, on the whole or its last dotted part.
std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates);

// what a key accepts, in words: "a number in (0, inf]", "\"dyad\" or \"sphere\"".
std::string range_text(const Key& key);

// sets one key of entry `index` of an array of tables (`list`, [[name]]) from a toml value:
// --set name[index].leaf=value on an entry the file made. ScenarioError naming the key for an
// entry the list does not hold or a leaf it does not have.
void set_entry_key(ScenarioSpec& spec, const Key& list, size_t index, const std::string& leaf,
                   const toml::node& value, const std::string& where);

// sets one key from a toml value; `where` names the source ("file.toml:12:5", "--set");
// `folder` is the one a path key's relative value is taken from ("": the working folder).
void set_key(ScenarioSpec& spec, const Key& key, const toml::node& value, const std::string& where,
             const std::string& folder = "");

// where a dotted name ("flume.slope_deg") sits in nested json ("/flume/slope_deg"): the one
// spelling of that rule, for the scenario's keys and for names in summary.json alike.
nlohmann::json::json_pointer json_pointer_of(std::string_view dotted_name);

// the whole resolved scenario as nested json, every key of its kind with its value (unset
// optionals: null).
nlohmann::json resolved_json(const ScenarioSpec& spec);

// the inverse of resolved_json (a checkpoint's scenario), through the table of the kind it
// names; throws ScenarioError as set_key does.
ScenarioSpec spec_from_json(const nlohmann::json& resolved);

// none when a recorded scenario (run.json's, a checkpoint's) is `wanted` as this talus reads
// it, else the first key that differs, "key = a where <wanted_name> has b". a key an older talus
// did not have takes its default, which keeps the older behaviour (the rule for a new key), so
// a run made before the key was added still counts; a record that no longer reads is compared
// as found.
std::optional<std::string> scenario_difference(const nlohmann::json& recorded,
                                               const ScenarioSpec& wanted,
                                               std::string_view wanted_name);

// every key of a kind with its default, unit and range, as a commented toml file.
std::string defaults_toml(std::string_view kind = default_kind);

}  // namespace talus::scenario
