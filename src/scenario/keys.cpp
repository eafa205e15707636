#include "scenario/keys.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace talus::scenario {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// every factory below goes through this one: a key and where in the spec it lands.
template <class F>
Key make_key(std::string name, KeyKind kind, std::string meaning, double min, double max,
             bool min_open, bool max_open, std::vector<std::string> choices, F field) {
  return {std::move(name),
          kind,
          std::move(meaning),
          min,
          max,
          min_open,
          max_open,
          std::move(choices),
          [field](ScenarioSpec& s) -> void* { return &field(s); }};
}
template <class F>
Key number(std::string name, std::string meaning, double min, double max, bool min_open,
           bool max_open, F field) {
  return make_key(std::move(name), KeyKind::number, std::move(meaning), min, max, min_open,
                  max_open, {}, field);
}
// a length, time or modulus: > 0.
template <class F>
Key positive(std::string name, std::string meaning, F field) {
  return number(std::move(name), std::move(meaning), 0, inf, true, false, field);
}
template <class F>
Key angle(std::string name, std::string meaning, F field) {
  return number(std::move(name), std::move(meaning), 0, 90, false, true, field);
}
template <class F>
Key optional_positive(std::string name, std::string meaning, F field) {
  return make_key(std::move(name), KeyKind::optional_number, std::move(meaning), 0, inf, true,
                  false, {}, field);
}
template <class F>
Key text(std::string name, std::string meaning, std::vector<std::string> choices, F field) {
  return make_key(std::move(name), KeyKind::text, std::move(meaning), -inf, inf, false, false,
                  std::move(choices), field);
}
template <class F>
Key integer(std::string name, std::string meaning, double min, double max, F field) {
  return make_key(std::move(name), KeyKind::integer, std::move(meaning), min, max, false, false, {},
                  field);
}
template <class F>
Key number_list(std::string name, std::string meaning, double min, double max, F field) {
  return make_key(std::move(name), KeyKind::number_list, std::move(meaning), min, max, false, false,
                  {}, field);
}

std::vector<Key> surface_keys(const std::string& surface, SurfaceSpec WallsSpec::*member) {
  return {
      angle("walls." + surface + ".friction_deg", "degree, grain-" + surface + " friction angle",
            [member](ScenarioSpec& s) -> double& { return (s.walls.*member).friction_deg; }),
      optional_positive("walls." + surface + ".young_modulus",
                        "Pa, stiffness E of this surface (unset: walls.young_modulus)",
                        [member](ScenarioSpec& s) -> std::optional<double>& {
                          return (s.walls.*member).young_modulus;
                        })};
}

std::vector<Key> build_keys() {
  using S = ScenarioSpec;
  std::vector<Key> k = {
      text("scenario.kind",
           "which scenario kind runs it (src/runner/kinds.cpp): the flume test of the paper",
           {"flume"}, [](S& s) -> std::string& { return s.scenario.kind; }),
      positive("flume.length", "m, base 0 <= x <= length; the end wall stands at x = length",
               [](S& s) -> double& { return s.flume.length; }),
      positive("flume.width", "m, between the side walls",
               [](S& s) -> double& { return s.flume.width; }),
      positive("flume.height", "m, of the side, back and end walls",
               [](S& s) -> double& { return s.flume.height; }),
      angle("flume.slope_deg", "degree, inclination: g = 9.81 (sin a, 0, -cos a) m/s^2",
            [](S& s) -> double& { return s.flume.slope_deg; }),
      integer("flume.segment_count", "force-measuring segments of the end wall, 1 = bottom", 1,
              1000, [](S& s) -> std::int64_t& { return s.flume.segment_count; }),
      positive("flume.segment_height", "m, height of each segment (along a barrier's face)",
               [](S& s) -> double& { return s.flume.segment_height; }),
      number_list("flume.barriers.x",
                  "m, foot of each barrier upstream of the end wall, downstream of the gate", 0,
                  inf, [](S& s) -> std::vector<double>& { return s.flume.barriers.x; }),
      number_list("flume.barriers.height", "m, top of each barrier above the base", 0, inf,
                  [](S& s) -> std::vector<double>& { return s.flume.barriers.height; }),
      number_list("flume.barriers.inclination_deg",
                  "degree, each face against the downslope base: 90 normal to it, < 90 leaning "
                  "downslope (unset: 90)",
                  1, 179,
                  [](S& s) -> std::vector<double>& { return s.flume.barriers.inclination_deg; }),
      number_list("flume.barriers.segment_count",
                  "sensor segments of each barrier from its foot (unset: as many of "
                  "flume.segment_height as its face holds)",
                  1, 1000,
                  [](S& s) -> std::vector<double>& { return s.flume.barriers.segment_count; }),
      optional_positive("walls.young_modulus",
                        "Pa, wall stiffness E_wall (unset: 10 x grain.young_modulus)",
                        [](S& s) -> std::optional<double>& { return s.walls.young_modulus; }),
      positive("sample.length", "m, L: length of the sample box behind the gate",
               [](S& s) -> double& { return s.sample.length; }),
      positive("sample.height", "m, H: height of the sample box",
               [](S& s) -> double& { return s.sample.height; }),
      positive("sample.unit_weight", "N/m^3, gamma_t: the sample's specific weight (eq. 6)",
               [](S& s) -> double& { return s.sample.unit_weight; }),
      optional_positive("sample.gate_position", "m, x of the gate (unset: sample.length)",
                        [](S& s) -> std::optional<double>& { return s.sample.gate_position; }),
      text("sample.mass_basis",
           "\"grading\": eq. 6's count of grains drawn from the grading, weighing what they "
           "weigh (1.11 x V_t gamma_t for 10-20 mm uniform in number; the readme's ensemble, "
           "calibration and campaign tables); \"eq6\": their sizes scaled by one factor so "
           "that the sample weighs the count x one D50 sphere = V_t gamma_t, as the paper "
           "states (the readme's paper tables, tools/paper-tables.sh)",
           {"grading", "eq6"}, [](S& s) -> std::string& { return s.sample.mass_basis; }),
      text("sample.packing",
           "a settled_grains.csv (as a run writes at the end of settling) to start the flow "
           "from, its grains as they lie, instead of placing and settling a sample; a path "
           "from the working directory (\"\": place and settle)",
           {}, [](S& s) -> std::string& { return s.sample.packing; }),
      text("grain.shape", "\"dyad\": two-sphere clump of aspect 3/2; \"sphere\"",
           {"dyad", "sphere"}, [](S& s) -> std::string& { return s.grain.shape; }),
      optional_positive(
          "grain.d50",
          "m, D50 of eq. 6 and the flow measures (unset: 0.015 m, or the psd table's D50 by mass)",
          [](S& s) -> std::optional<double>& { return s.grain.d50; }),
      positive("grain.d_min", "m, smallest diameter (uniform in number when no table)",
               [](S& s) -> double& { return s.grain.d_min; }),
      positive("grain.d_max", "m, largest diameter", [](S& s) -> double& { return s.grain.d_max; }),
      positive("grain.unit_weight", "N/m^3, gamma_s; grain density = gamma_s / 9.81",
               [](S& s) -> double& { return s.grain.unit_weight; }),
      positive("grain.young_modulus", "Pa, E: sphere stiffness k_i = E d_i",
               [](S& s) -> double& { return s.grain.young_modulus; }),
      angle("grain.friction_deg", "degree, grain-grain friction angle (the paper is silent)",
            [](S& s) -> double& { return s.grain.friction_deg; }),
      text("grain.psd.basis", "\"number\" or \"mass\": what the table's passing percent counts",
           {"number", "mass"}, [](S& s) -> std::string& { return s.grain.psd.basis; }),
      number_list("grain.psd.diameters", "m, ascending sieve sizes of the grading table", 0, inf,
                  [](S& s) -> std::vector<double>& { return s.grain.psd.diameters; }),
      number_list("grain.psd.passing_percent", "%, passing at each diameter, 0 first and 100 last",
                  0, 100, [](S& s) -> std::vector<double>& { return s.grain.psd.passing_percent; }),
      number("contact.restitution", "normal restitution of the clamped head-on collision", 0, 1,
             true, false, [](S& s) -> double& { return s.contact.restitution; }),
      number("contact.kt_over_kn", "tangential / normal stiffness", 0, inf, true, false,
             [](S& s) -> double& { return s.contact.kt_over_kn; }),
      text("contact.damping_mass",
           "\"body\": m_eff of the bodies (rebounds at epsilon); \"member\": of the member spheres "
           "as yade",
           {"body", "member"}, [](S& s) -> std::string& { return s.contact.damping_mass; }),
      text("contact.dashpot",
           "\"stepped\": damping solved for the time step, the head-on rebound is epsilon at any "
           "run.dt_factor up to 0.3; \"continuous\": the continuous law's, short of epsilon by "
           "o(dt), as yade (docs/convergence.md)",
           {"stepped", "continuous"}, [](S& s) -> std::string& { return s.contact.dashpot; }),
      text("contact.friction_rule",
           "grain-wall friction angle: \"own\", the wall's; \"min\", the smaller of the grain's "
           "and the wall's, as yade combines two materials",
           {"own", "min"}, [](S& s) -> std::string& { return s.contact.friction_rule; }),
      number("settling.damping", "numerical damping while settling (yade's NewtonIntegrator)", 0, 1,
             false, true, [](S& s) -> double& { return s.settling.damping; }),
      positive("settling.speed_threshold", "m/s, settling ends when the fastest grain is slower",
               [](S& s) -> double& { return s.settling.speed_threshold; }),
      positive("settling.max_time", "s, settling ends at the latest after this",
               [](S& s) -> double& { return s.settling.max_time; }),
      positive("run.flow_time", "s, simulated after the gate is removed",
               [](S& s) -> double& { return s.run.flow_time; }),
      positive("run.sampling_interval", "s, wall forces are means over it; one output row each",
               [](S& s) -> double& { return s.run.sampling_interval; }),
      number("run.dt_factor", "C_dt: dt = C_dt min sqrt(m_eff / k_n)", 0, 1, true, false,
             [](S& s) -> double& { return s.run.dt_factor; }),
      integer("run.seed", "seed of the sample's sizes, positions and orientations", 0, 9.007e15,
              [](S& s) -> std::int64_t& { return s.run.seed; }),
      positive("run.skin",
               "m, verlet skin: lists are rebuilt when a pair left out could touch (speed only)",
               [](S& s) -> double& { return s.run.skin; }),
      integer("run.sort_interval",
              "least steps between spatial sorts of the grains in memory (0: never; speed only)", 0,
              1e9, [](S& s) -> std::int64_t& { return s.run.sort_interval; }),
      optional_positive(
          "report.smoothing_lambda",
          "s^3, smoothing spline lambda for every curve (unset: smoothing_df, else gcv)",
          [](S& s) -> std::optional<double>& { return s.report.smoothing_lambda; }),
      // a spline of 2 degrees of freedom is the straight line: it needs more.
      make_key("report.smoothing_df", KeyKind::optional_number,
               "effective degrees of freedom of every curve's spline instead", 2, inf, true, false,
               {}, [](S& s) -> std::optional<double>& { return s.report.smoothing_df; }),
      positive("report.residual_window", "s, the residual is the mean over this final stretch",
               [](S& s) -> double& { return s.report.residual_window; }),
  };
  for (auto [name, member] : {std::pair{"base", &WallsSpec::base},
                              {"sides", &WallsSpec::sides},
                              {"back", &WallsSpec::back},
                              {"end", &WallsSpec::end},
                              {"gate", &WallsSpec::gate},
                              {"barrier", &WallsSpec::barrier}}) {
    for (Key& key : surface_keys(name, member)) k.push_back(std::move(key));
  }
  return k;
}

std::string range_text(const Key& key) {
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
  std::string s = out.str();
  return s.size() > 60 ? s.substr(0, 57) + "..." : s;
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

const std::vector<Key>& scenario_keys() {
  static const std::vector<Key> keys = build_keys();
  return keys;
}

const Key* find_key(std::string_view name) {
  for (const Key& k : scenario_keys())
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

std::string nearest_key(std::string_view name) {
  std::vector<std::string> names;
  for (const Key& k : scenario_keys()) names.push_back(k.name);
  return nearest_name(name, names);
}

void set_key(ScenarioSpec& spec, const Key& key, const toml::node& value,
             const std::string& where) {
  void* field = key.field(spec);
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
      *static_cast<std::string*>(field) = v->get();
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
  }
}

nlohmann::json::json_pointer json_pointer_of(std::string_view dotted_name) {
  std::string pointer = "/";
  pointer += dotted_name;
  std::replace(pointer.begin(), pointer.end(), '.', '/');
  return nlohmann::json::json_pointer(pointer);
}

nlohmann::json resolved_json(const ScenarioSpec& spec_in) {
  ScenarioSpec spec = spec_in;  // the accessors hand out mutable references
  nlohmann::json out = nlohmann::json::object();
  for (const Key& key : scenario_keys()) {
    void* field = key.field(spec);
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
    }
    out[json_pointer_of(key.name)] = value;
  }
  return out;
}

ScenarioSpec spec_from_json(const nlohmann::json& resolved) {
  ScenarioSpec spec;
  for (const Key& key : scenario_keys()) {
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
      toml::array list;
      for (const auto& x : v) list.push_back(x.get<double>());
      set_key(spec, key, list, where);
    }
  }
  return spec;
}

std::string defaults_toml() {
  ScenarioSpec spec;
  const nlohmann::json values = resolved_json(spec);
  std::string out = "# every talus scenario key with its default (talus keys)\n";
  std::string section;
  for (const Key& key : scenario_keys()) {
    const std::string table = key.name.substr(0, key.name.rfind('.'));
    const std::string leaf = key.name.substr(key.name.rfind('.') + 1);
    if (table != section) {
      out += "\n[" + table + "]\n";
      section = table;
    }
    const nlohmann::json& v = values.at(json_pointer_of(key.name));
    const std::string shown = v.is_null() ? "" : v.dump();
    out += fmt::format("{}{} = {}  # {}; {}\n", v.is_null() ? "# " : "", leaf,
                       v.is_null() ? "(unset)" : shown, key.meaning, range_text(key));
  }
  return out;
}

}  // namespace talus::scenario
