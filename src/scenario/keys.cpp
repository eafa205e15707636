#include "scenario/keys.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/quote.h"
#include "scenario/kind_table.h"

namespace talus::scenario {
namespace {

bool in_range(const Key& key, double v) {
  if (!std::isfinite(v)) return false;
  if (key.min_open ? !(v > key.min) : !(v >= key.min)) return false;
  if (key.max_open ? !(v < key.max) : !(v <= key.max)) return false;
  return true;
}

std::optional<double> as_number(const toml::node& value) {
  if (auto v = value.as_floating_point()) return v->get();
  if (auto v = value.as_integer()) return static_cast<double>(v->get());
  return std::nullopt;
}

[[noreturn]] void fail(const Key& key, const std::string& where, const std::string& got) {
  throw ScenarioError(fmt::format("{}: {} = {}: expected {} ({})", where, key.name, got,
                                  range_text(key), key.meaning),
                      key.name);
}

std::string show(const toml::node& value) {
  std::ostringstream out;
  value.visit([&](auto&& v) { out << v; });
  return io::quoted(out.str());
}

size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string range_text(const Key& key) {
  if (key.kind == KeyKind::table_list) return "an array of tables";
  if (key.kind == KeyKind::text) {
    if (key.choices.empty()) return "a text";
    std::string out;
    for (const auto& c : key.choices) out += (out.empty() ? "" : " or ") + ("\"" + c + "\"");
    return out;
  }
  auto bound = [](double v) {
    return std::isinf(v) ? std::string(v > 0 ? "inf" : "-inf") : fmt::format("{:g}", v);
  };
  const std::string what = key.kind == KeyKind::integer ? "an integer" : "a number";
  return fmt::format("{} in {}{}, {}{}", what, key.min_open ? "(" : "[", bound(key.min),
                     bound(key.max), key.max_open ? ")" : "]");
}

const std::vector<Key>& scenario_keys(std::string_view kind) {
  return kind_table(kind).keys;
}

const Key* find_key(std::string_view name, std::string_view kind) {
  for (const Key& k : scenario_keys(kind))
    if (k.name == name) return &k;
  return nullptr;
}

std::string nearest_name(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string* best = nullptr;
  size_t best_distance = ~size_t{0};
  for (const std::string& c : candidates) {
    // compare against the whole name and its last part, so "slope" finds flume.slope_deg.
    const std::string_view leaf = std::string_view(c).substr(c.rfind('.') + 1);
    const size_t d = std::min(edit_distance(name, c), edit_distance(name, leaf) + 1);
    if (d < best_distance) best_distance = d, best = &c;
  }
  return best ? *best : std::string();
}

std::string nearest_key(std::string_view name, std::string_view kind) {
  std::vector<std::string> names;
  for (const Key& k : scenario_keys(kind)) names.push_back(k.name);
  return nearest_name(name, names);
}

namespace {

// the key's value from a toml value into `field`; `name` is how errors call it (an entry's
// key: "flume.obstacles[0].size").
void set_value(const Key& key_in, const std::string& name, void* field, const toml::node& value,
               const std::string& where, const std::string& folder) {
  Key key_named;
  const Key* named = &key_in;
  if (name != key_in.name) {
    key_named = key_in;
    key_named.name = name;
    named = &key_named;
  }
  const Key& key = *named;
  switch (key.kind) {
    case KeyKind::number:
    case KeyKind::optional_number: {
      const auto v = as_number(value);
      if (!v || !in_range(key, *v)) fail(key, where, show(value));
      if (key.kind == KeyKind::number)
        *static_cast<double*>(field) = *v;
      else
        *static_cast<std::optional<double>*>(field) = *v;
      break;
    }
    case KeyKind::integer: {
      const auto v = value.as_integer();
      if (!v || !in_range(key, static_cast<double>(v->get()))) fail(key, where, show(value));
      *static_cast<std::int64_t*>(field) = v->get();  // every integer key is 64-bit
      break;
    }
    case KeyKind::text: {
      const auto v = value.as_string();
      // a text key without choices takes any text (a path).
      if (!v || (!key.choices.empty() &&
                 std::find(key.choices.begin(), key.choices.end(), v->get()) == key.choices.end()))
        fail(key, where, show(value));
      std::string text = v->get();
      if (key.path && !folder.empty() && !text.empty() && std::filesystem::path(text).is_relative())
        text = (std::filesystem::path(folder) / text).lexically_normal().string();
      *static_cast<std::string*>(field) = std::move(text);
      break;
    }
    case KeyKind::number_list: {
      const auto list = value.as_array();
      // an empty list is the unset value, as `talus keys` prints it (no table, no barriers).
      if (!list) fail(key, where, show(value));
      std::vector<double> out;
      for (const toml::node& item : *list) {
        const auto v = as_number(item);
        if (!v || !in_range(key, *v)) fail(key, where, show(value));
        out.push_back(*v);
      }
      *static_cast<std::vector<double>*>(field) = std::move(out);
      break;
    }
    case KeyKind::table_list:
      break;  // set_key's own
  }
}

}  // namespace

void set_key(ScenarioSpec& spec, const Key& key, const toml::node& value, const std::string& where,
             const std::string& folder) {
  if (key.kind != KeyKind::table_list) {
    set_value(key, key.name, key.field(spec), value, where, folder);
    return;
  }
  // an array of tables: the entries replace the list's (a file's, or an earlier --set's).
  const toml::array* list = value.as_array();
  if (!list || (!list->is_array_of_tables() && !list->empty()))
    throw ScenarioError(fmt::format("{}: {} = {}: expected an array of tables ([[{}]]) ({})", where,
                                    key.name, show(value), key.name, key.meaning),
                        key.name);
  key.resize_entries(spec, 0);
  key.resize_entries(spec, list->size());
  for (size_t i = 0; i < list->size(); ++i) {
    void* entry = key.entry(spec, i);
    for (const auto& [leaf, node] : *list->at(i).as_table()) {
      const std::string name = fmt::format("{}[{}].{}", key.name, i, leaf.str());
      // a file's entry key is told by its own line; --set's by the flag.
      const auto& at = node.source();
      const std::string leaf_where =
          at.path ? fmt::format("{}:{}:{}", *at.path, at.begin.line, at.begin.column) : where;
      // a structured binding is not captured by a lambda in every compiler (clang's fuzz build).
      const std::string leaf_name(leaf.str());
      const auto known = std::find_if(key.entry_keys.begin(), key.entry_keys.end(),
                                      [&](const Key& k) { return k.name == leaf_name; });
      if (known == key.entry_keys.end()) {
        std::vector<std::string> names;
        for (const Key& k : key.entry_keys) names.push_back(k.name);
        throw ScenarioError(
            fmt::format("{}: unknown key '{}' (did you mean '{}[{}].{}'? `talus "
                        "keys` lists them all)",
                        leaf_where, name, key.name, i, nearest_name(leaf.str(), names)),
            name);
      }
      set_value(*known, name, known->member(entry), node, leaf_where, folder);
    }
  }
}

void set_entry_key(ScenarioSpec& spec, const Key& list, size_t index, const std::string& leaf,
                   const toml::node& value, const std::string& where) {
  const std::string name = fmt::format("{}[{}].{}", list.name, index, leaf);
  if (index >= list.entry_count(spec))
    throw ScenarioError(fmt::format("{}: {}: {} holds {} entries: the file makes an entry, --set "
                                    "changes its keys",
                                    where, name, list.name, list.entry_count(spec)),
                        name);
  const auto known = std::find_if(list.entry_keys.begin(), list.entry_keys.end(),
                                  [&](const Key& k) { return k.name == leaf; });
  if (known == list.entry_keys.end()) {
    std::vector<std::string> names;
    for (const Key& k : list.entry_keys) names.push_back(k.name);
    throw ScenarioError(fmt::format("{}: unknown key '{}' (did you mean '{}[{}].{}'? `talus keys` "
                                    "lists them all)",
                                    where, name, list.name, index, nearest_name(leaf, names)),
                        name);
  }
  set_value(*known, name, known->member(list.entry(spec, index)), value, where, "");
}

nlohmann::json::json_pointer json_pointer_of(std::string_view dotted_name) {
  std::string pointer = "/";
  pointer += dotted_name;
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  return nlohmann::json::json_pointer(pointer);
}

nlohmann::json value_json(const Key& key, void* field);

nlohmann::json resolved_json(const ScenarioSpec& spec_in) {
  ScenarioSpec spec = spec_in;  // the accessors hand out mutable references
  nlohmann::json out = nlohmann::json::object();
  for (const Key& key : scenario_keys(spec.scenario.kind)) {
    if (key.kind == KeyKind::table_list) {
      // none: left out, so that a scenario without entries records as it did before the key.
      if (key.entry_count(spec) == 0) continue;
      nlohmann::json entries = nlohmann::json::array();
      for (size_t i = 0; i < key.entry_count(spec); ++i) {
        nlohmann::json entry = nlohmann::json::object();
        for (const Key& k : key.entry_keys)
          entry[k.name] = value_json(k, k.member(key.entry(spec, i)));
        entries.push_back(entry);
      }
      out[json_pointer_of(key.name)] = entries;
      continue;
    }
    out[json_pointer_of(key.name)] = value_json(key, key.field(spec));
  }
  return out;
}

namespace {
// a json value as toml, for set_key (a recorded scenario read back): `add` takes the value.
toml::array toml_array(const nlohmann::json& v);
toml::table toml_table(const nlohmann::json& v);
template <class Add>
void add_toml(const nlohmann::json& v, Add&& add) {
  if (v.is_number_integer()) {
    add(v.get<std::int64_t>());
  } else if (v.is_number()) {
    add(v.get<double>());
  } else if (v.is_string()) {
    add(v.get<std::string>());
  } else if (v.is_boolean()) {
    add(v.get<bool>());
  } else if (v.is_array()) {
    add(toml_array(v));
  } else if (v.is_object()) {
    add(toml_table(v));
  }
}
toml::array toml_array(const nlohmann::json& v) {
  toml::array list;
  for (const auto& x : v) add_toml(x, [&](auto&& item) { list.push_back(std::move(item)); });
  return list;
}
toml::table toml_table(const nlohmann::json& v) {
  toml::table table;
  for (const auto& [name, x] : v.items())
    add_toml(x, [&, n = name](auto&& item) { table.insert(n, std::move(item)); });
  return table;
}
}  // namespace

nlohmann::json value_json(const Key& key, void* field) {
  {
    nlohmann::json value;
    switch (key.kind) {
      case KeyKind::number:
        value = *static_cast<double*>(field);
        break;
      case KeyKind::optional_number: {
        const auto& v = *static_cast<std::optional<double>*>(field);
        value = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
        break;
      }
      case KeyKind::integer:
        value = *static_cast<std::int64_t*>(field);
        break;
      case KeyKind::text:
        value = *static_cast<std::string*>(field);
        break;
      case KeyKind::number_list:
        value = *static_cast<std::vector<double>*>(field);
        break;
      case KeyKind::table_list:
        break;  // resolved_json's own
    }
    return value;
  }
}

ScenarioSpec spec_from_json(const nlohmann::json& resolved) {
  const nlohmann::json::json_pointer kind_at = json_pointer_of("scenario.kind");
  const std::string kind = resolved.contains(kind_at) && resolved.at(kind_at).is_string()
                               ? resolved.at(kind_at).get<std::string>()
                               : std::string(default_kind);
  ScenarioSpec spec;
  for (const Key& key : scenario_keys(kind)) {
    const nlohmann::json::json_pointer pointer = json_pointer_of(key.name);
    if (!resolved.contains(pointer) || resolved.at(pointer).is_null()) continue;
    if (resolved.at(pointer).is_array() && resolved.at(pointer).empty()) continue;
    const nlohmann::json& v = resolved.at(pointer);
    const std::string where = "checkpoint scenario";
    if (v.is_number_integer()) {
      set_key(spec, key, toml::value<std::int64_t>(v.get<std::int64_t>()), where);
    } else if (v.is_number()) {
      set_key(spec, key, toml::value<double>(v.get<double>()), where);
    } else if (v.is_string()) {
      set_key(spec, key, toml::value<std::string>(v.get<std::string>()), where);
    } else if (v.is_array()) {
      set_key(spec, key, toml_array(v), where);
    }
  }
  return spec;
}

std::string defaults_toml(std::string_view kind) {
  ScenarioSpec spec;
  spec.scenario.kind = kind;
  const nlohmann::json values = resolved_json(spec);
  std::string out = "# every talus scenario key with its default (talus keys)\n";
  std::string section;
  for (const Key& key : scenario_keys(kind)) {
    const std::string table = key.name.substr(0, key.name.rfind('.'));
    const std::string leaf = key.name.substr(key.name.rfind('.') + 1);
    if (table != section) {
      out += "\n[" + table + "]\n";
      section = table;
    }
    if (key.kind == KeyKind::table_list) {
      // none by default (the empty list); an entry's keys, each with its default, commented.
      out += fmt::format("{} = []  # {}; {}, each entry a [[{}]] table of:\n", leaf, key.meaning,
                         range_text(key), key.name);
      ScenarioSpec scratch = spec;
      key.resize_entries(scratch, 1);
      for (const Key& k : key.entry_keys) {
        const nlohmann::json v = value_json(k, k.member(key.entry(scratch, 0)));
        out += fmt::format("#   {} = {}  # {}; {}\n", k.name, v.is_null() ? "(unset)" : v.dump(),
                           k.meaning, range_text(k));
      }
      continue;
    }
    const nlohmann::json& v = values.at(json_pointer_of(key.name));
    const std::string shown = v.is_null() ? "" : v.dump();
    out += fmt::format("{}{} = {}  # {}; {}\n", v.is_null() ? "# " : "", leaf,
                       v.is_null() ? "(unset)" : shown, key.meaning, range_text(key));
  }
  return out;
}

std::optional<std::string> scenario_difference(const nlohmann::json& recorded,
                                               const ScenarioSpec& wanted_spec,
                                               std::string_view wanted_name) {
  nlohmann::json found = recorded;
  try {
    found = resolved_json(spec_from_json(recorded));
  } catch (const ScenarioError&) {
  }
  const nlohmann::json wanted = resolved_json(wanted_spec);
  if (found == wanted) return std::nullopt;
  for (const Key& k : scenario_keys(wanted_spec.scenario.kind)) {
    const nlohmann::json::json_pointer at = json_pointer_of(k.name);
    const nlohmann::json a = found.contains(at) ? found.at(at) : nlohmann::json();
    const nlohmann::json b = wanted.contains(at) ? wanted.at(at) : nlohmann::json();
    if (a != b)
      return fmt::format("{} = {} where {} has {}", k.name, a.dump(), wanted_name, b.dump());
  }
  return "a scenario of another talus version";
}

}  // namespace talus::scenario
