// scenarios: a file (or toml text) with "key=value" overrides, read by the scenario layer as
// `talus run --set` reads them, so the errors are the command line's own.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "bindings.h"
#include "errors.h"
#include "scenario/key_rules.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace talus::python {
namespace {

using scenario::ScenarioError;
using scenario::ScenarioSpec;

// the command line names the source before a message that does not start with it.
template <class Read>
ScenarioSpec read_named(const std::string& source, Read read) {
  try {
    return read();
  } catch (const ScenarioError& e) {
    const std::string message = e.what();
    raise_input_error(message.rfind(source, 0) == 0 ? message : source + ": " + message, e.key);
  }
}

std::string kind_name(scenario::KeyKind kind) {
  switch (kind) {
    case scenario::KeyKind::number:
      return "number";
    case scenario::KeyKind::optional_number:
      return "optional_number";
    case scenario::KeyKind::integer:
      return "integer";
    case scenario::KeyKind::text:
      return "text";
    case scenario::KeyKind::number_list:
      return "number_list";
    case scenario::KeyKind::table_list:
      return "table_list";
  }
  return "";
}

// the key's unit: the first word of its meaning when that is a unit ("m, base ..." -> "m"),
// else "" (counts, choices, paths).
std::string unit_of(const std::string& meaning) {
  const size_t comma = meaning.find(", ");
  if (comma == std::string::npos || comma > 12) return "";
  const std::string head = meaning.substr(0, comma);
  if (head.find_first_of(" \"'(") != std::string::npos) return "";
  return head;
}

// every key of a kind: name, kind, default (json text; "null" when unset), unit, range, help.
py::list keys_of(const std::string& kind) {
  ScenarioSpec defaults;
  defaults.scenario.kind = kind;
  const nlohmann::json values = scenario::resolved_json(defaults);
  py::list out;
  for (const scenario::Key& key : scenario::scenario_keys(kind)) {
    py::dict row;
    row["name"] = key.name;
    row["kind"] = kind_name(key.kind);
    const auto at = scenario::json_pointer_of(key.name);
    row["default_json"] = values.contains(at) ? values.at(at).dump() : "[]";  // no entries: none
    row["unit"] = unit_of(key.meaning);
    row["range"] = scenario::range_text(key);
    row["min"] = key.min;
    row["max"] = key.max;
    row["choices"] = key.choices;
    row["help"] = key.meaning;
    out.append(row);
  }
  return out;
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<ScenarioSpec>(m, "Spec", "a validated scenario (the scenario layer's spec)")
      .def_property_readonly("kind", [](const ScenarioSpec& s) { return s.scenario.kind; })
      .def_property_readonly("sampling_interval",
                             [](const ScenarioSpec& s) { return s.run.sampling_interval; });
  m.def(
      "load_scenario",
      [](const std::filesystem::path& file, const std::vector<std::string>& overrides) {
        return read_named(file.string(), [&] { return scenario::load_scenario(file, overrides); });
      },
      py::arg("file"), py::arg("overrides") = std::vector<std::string>{},
      "reads a scenario file with \"key=value\" overrides, as talus run --set");
  m.def(
      "parse_scenario",
      [](const std::string& text, const std::string& name,
         const std::vector<std::string>& overrides) {
        return read_named(name, [&] { return scenario::parse_scenario(text, name, overrides); });
      },
      py::arg("text"), py::arg("name"), py::arg("overrides") = std::vector<std::string>{});
  m.def(
      "resolved_json", [](const ScenarioSpec& s) { return scenario::resolved_json(s).dump(); },
      "every key of the scenario's kind with its value, as run.json's \"scenario\" (json text)");
  m.def("keys", &keys_of, py::arg("kind") = std::string(scenario::default_kind));
  m.def(
      "keys_text",
      [](const std::string& kind) {
        return scenario::defaults_toml(kind) + scenario::key_rules_text(kind);
      },
      py::arg("kind") = std::string(scenario::default_kind), "what `talus keys` prints");
}

}  // namespace talus::python
