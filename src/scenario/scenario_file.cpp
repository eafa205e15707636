#include "scenario/scenario_file.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "io/input_file.h"
#include "io/quote.h"
#include "scenario/key_rules.h"

namespace talus::scenario {
namespace {

std::string position(const std::string& name, const toml::source_region& where) {
  return fmt::format("{}:{}:{}", name, where.begin.line, where.begin.column);
}

void unknown(const std::string& where, const std::string& key, std::string_view kind) {
  throw ScenarioError(
      fmt::format("{}: unknown key '{}' (did you mean '{}'? `talus keys` lists them all)", where,
                  io::quoted(key), nearest_key(key, kind)),
      key);
}

// "key=value" split, the value parsed as toml (a bare word as a string).
std::pair<std::string, toml::table> split_override(const std::string& assignment) {
  const size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ScenarioError(fmt::format("--set {}: expected key=value", io::quoted(assignment)),
                        io::quoted(assignment));
  const std::string value = assignment.substr(eq + 1);
  toml::table parsed;
  try {
    parsed = toml::parse("value = " + value);
  } catch (const toml::parse_error&) {
    // a bare word such as member: the value as a string.
    parsed = toml::table{{"value", value}};
  }
  return {assignment.substr(0, eq), std::move(parsed)};
}

// the kind the file and its overrides name, whose table reads them (a name that is not a text
// leaves the default, and its key refuses it).
std::string named_kind(const toml::table& file, const std::vector<std::string>& overrides) {
  std::string kind = file["scenario"]["kind"].value<std::string>().value_or(default_kind);
  for (const std::string& o : overrides) {
    if (o.rfind("scenario.kind=", 0) != 0) continue;
    kind = split_override(o).second["value"].value<std::string>().value_or(kind);
  }
  return kind;
}

void apply_table(ScenarioSpec& spec, const toml::table& table, const std::string& prefix,
                 const std::string& name) {
  // a path key's relative value is taken from the scenario file's folder.
  const std::string folder = std::filesystem::path(name).parent_path().string();
  const std::string& kind = spec.scenario.kind;
  for (const auto& [leaf, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(leaf.str()) : prefix + "." + std::string(leaf.str());
    const Key* known = find_key(key, kind);
    if (const toml::table* sub = node.as_table(); sub && !known) {
      // a table is a section only if some key lives under it.
      bool section = false;
      for (const Key& k : scenario_keys(kind)) section = section || k.name.rfind(key + ".", 0) == 0;
      if (!section) unknown(position(name, node.source()), key, kind);
      apply_table(spec, *sub, key, name);
      continue;
    }
    if (!known) unknown(position(name, node.source()), key, kind);
    set_key(spec, *known, node, position(name, node.source()), folder);
  }
}

}  // namespace

void apply_override(ScenarioSpec& spec, const std::string& assignment) {
  const auto [key, parsed] = split_override(assignment);
  const std::string where = "--set " + io::quoted(assignment);
  // name[i].leaf: a key of an entry of an array of tables.
  const size_t open = key.find('['), close = key.find("].");
  if (open != std::string::npos && close != std::string::npos && close > open + 1 &&
      key.find_first_not_of("0123456789", open + 1) == close) {
    const Key* list = find_key(key.substr(0, open), spec.scenario.kind);
    if (list && list->kind == KeyKind::table_list) {
      set_entry_key(spec, *list, std::stoul(key.substr(open + 1, close - open - 1)),
                    key.substr(close + 2), *parsed.get("value"), where);
      return;
    }
  }
  const Key* known = find_key(key, spec.scenario.kind);
  if (!known) unknown(where, key, spec.scenario.kind);
  set_key(spec, *known, *parsed.get("value"), where);
}

ScenarioSpec parse_scenario(std::string_view text, const std::string& name,
                            const std::vector<std::string>& overrides) {
  toml::table table;
  try {
    table = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw ScenarioError(fmt::format("{}: {}", position(name, e.source()), e.description()), "");
  }
  ScenarioSpec spec;
  spec.scenario.kind = named_kind(table, overrides);
  apply_table(spec, table, "", name);
  for (const std::string& o : overrides) apply_override(spec, o);
  validate(spec, overrides.empty() ? name : name + " with --set");
  return spec;
}

ScenarioSpec load_scenario(const std::filesystem::path& file,
                           const std::vector<std::string>& overrides) {
  if (const auto what = io::not_a_file(file))
    throw ScenarioError(fmt::format("{}: is {}, not a scenario file", file.string(), *what), "");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ScenarioError(fmt::format("{}: cannot read the scenario file", file.string()), "");
  std::stringstream text;
  text << in.rdbuf();
  return parse_scenario(text.str(), file.string(), overrides);
}

std::string scenario_kind_of(const std::filesystem::path& file,
                             const std::vector<std::string>& overrides) {
  toml::table table;
  if (!io::not_a_file(file)) {
    try {
      table = toml::parse_file(file.string());
    } catch (const toml::parse_error&) {
      // the load names the error
    }
  }
  return named_kind(table, overrides);
}

}  // namespace talus::scenario
