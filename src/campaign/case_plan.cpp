#include "campaign/case_plan.h"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "io/input_file.h"
#include "io/quote.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;
using scenario::ScenarioError;

std::string position(const fs::path& file, const toml::source_region& where) {
  return fmt::format("{}:{}:{}", file.string(), where.begin.line, where.begin.column);
}

// a value as --set takes it: numbers in their shortest exact form, strings quoted.
std::string toml_text(const toml::node& node) {
  if (const auto* v = node.as_floating_point()) return fmt::format("{}", v->get());
  if (const auto* v = node.as_integer()) return fmt::format("{}", v->get());
  if (const auto* v = node.as_boolean()) return v->get() ? "true" : "false";
  if (const auto* v = node.as_string()) {
    std::ostringstream text;
    text << *v;  // toml++ quotes and escapes it
    return text.str();
  }
  std::string text = "[";
  if (const auto* list = node.as_array())
    for (const toml::node& item : *list) text += (text.size() > 1 ? ", " : "") + toml_text(item);
  return text + "]";
}

// a label or folder name: the value without quotes.
std::string bare(const std::string& value) {
  if (value.size() >= 2 && value.front() == '"' && value.back() == '"')
    return value.substr(1, value.size() - 2);
  return value;
}

// the same value in two spellings: the same text unquoted, or the same number (0.3, 0.30).
bool same_value(const std::string& a, const std::string& b) {
  const auto unquoted = [](const std::string& v) {
    if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front())
      return v.substr(1, v.size() - 2);
    return v;
  };
  if (unquoted(a) == unquoted(b)) return true;
  try {
    std::size_t used_a = 0, used_b = 0;
    const double x = std::stod(a, &used_a), y = std::stod(b, &used_b);
    return used_a == a.size() && used_b == b.size() && x == y;
  } catch (const std::exception&) {
    return false;
  }
}

struct Leaf {
  std::string key;
  const toml::node* node;
};

bool is_range(const toml::table& t) {
  return t.contains("from") && t.contains("to") && t.contains("step") && t.size() == 3;
}

// the keys of a [set] or [grid] table, dotted, in the file's order. a table that is a range
// ({from, to, step}) is a leaf of the grid.
void leaves(const toml::table& table, const std::string& prefix, bool ranges, std::string_view kind,
            std::vector<Leaf>& out) {
  for (const auto& [name, node] : table) {
    const std::string key =
        prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    const toml::table* sub = node.as_table();
    if (sub && !(ranges && is_range(*sub)) && !scenario::find_key(key, kind)) {
      leaves(*sub, key, ranges, kind, out);
      continue;
    }
    out.push_back({key, &node});
  }
  std::stable_sort(out.begin(), out.end(), [](const Leaf& a, const Leaf& b) {
    const auto& x = a.node->source().begin;
    const auto& y = b.node->source().begin;
    return x.line != y.line ? x.line < y.line : x.column < y.column;
  });
}

// a key of the base scenario's kind (its table alone: a second kind sees none of the flume's).
const scenario::Key& known_key(const std::string& key, const std::string& where,
                               std::string_view kind) {
  const scenario::Key* k = scenario::find_key(key, kind);
  if (!k)
    throw ScenarioError(fmt::format("{}: unknown key '{}' (did you mean '{}'? `talus keys` lists "
                                    "them all)",
                                    where, io::quoted(key), scenario::nearest_key(key, kind)),
                        key);
  if (key == "run.seed")
    throw ScenarioError(fmt::format("{}: run.seed is set per case: give `seeds` (the first seed "
                                    "is the scenario's run.seed)",
                                    where),
                        key);
  return *k;
}

double number(const toml::table& range, const char* field, const std::string& key,
              const fs::path& file) {
  const toml::node* n = range.get(field);
  if (!n->is_number())
    throw ScenarioError(
        fmt::format("{}: {}.{} must be a number", position(file, n->source()), key, field), key);
  return n->value<double>().value();
}

// the values of one grid key, each checked against the key's type and range.
std::vector<std::string> grid_values(const Leaf& leaf, const fs::path& file,
                                     std::string_view kind) {
  const std::string where = position(file, leaf.node->source());
  const scenario::Key& key = known_key(leaf.key, where, kind);
  std::vector<std::string> values;
  scenario::ScenarioSpec scratch;
  auto check = [&](const toml::node& value, const std::string& at) {
    scenario::set_key(scratch, key, value, at);
    values.push_back(toml_text(value));
  };
  if (const toml::array* list = leaf.node->as_array()) {
    if (key.kind == scenario::KeyKind::number_list || key.kind == scenario::KeyKind::table_list)
      throw ScenarioError(fmt::format("{}: {} takes a list itself: a grid of lists is not "
                                      "supported",
                                      where, leaf.key),
                          leaf.key);
    for (const toml::node& value : *list) check(value, position(file, value.source()));
  } else if (const toml::table* range = leaf.node->as_table()) {
    const double from = number(*range, "from", leaf.key, file);
    const double to = number(*range, "to", leaf.key, file);
    const double step = number(*range, "step", leaf.key, file);
    if (!(step > 0) || !(to >= from))
      throw ScenarioError(
          fmt::format("{}: {} = {{ from = {}, to = {}, step = {} }}: needs step > 0 "
                      "and to >= from",
                      where, leaf.key, from, to, step),
          leaf.key);
    const double count = std::floor((to - from) / step + 1e-9) + 1;
    if (count > max_plan_cases)
      throw ScenarioError(
          fmt::format("{}: {} = {{ from = {}, to = {}, step = {} }}: {:.3g} values, more than a "
                      "plan may hold ({:.0f} cases); is the step a few zeros too small?",
                      where, leaf.key, from, to, step, count, max_plan_cases),
          leaf.key);
    for (double v : range_values(from, to, step)) check(toml::value<double>(v), where);
  } else {
    throw ScenarioError(fmt::format("{}: {} in [grid] takes a list of values or "
                                    "{{ from, to, step }}",
                                    where, leaf.key),
                        leaf.key);
  }
  if (values.empty())
    throw ScenarioError(fmt::format("{}: {} has no values", where, leaf.key), leaf.key);
  return values;
}

// the cases of the plan's points and seeds, each loaded and validated as `talus run` would.
void resolve_cases(Plan& plan) {
  const scenario::ScenarioSpec base = scenario::load_scenario(plan.scenario, plan.overrides);
  plan.first_seed = base.run.seed;
  for (std::size_t p = 0; p < plan.points.size(); ++p) {
    for (int s = 0; s < plan.seeds; ++s) {
      Case c;
      c.point = p;
      c.seed = plan.first_seed + s;
      std::vector<std::string> overrides = plan.overrides;
      for (const Assignment& a : plan.points[p].overrides) overrides.push_back(a.text());
      overrides.push_back(fmt::format("run.seed={}", c.seed));
      const fs::path seed_dir = fmt::format("seed{}", c.seed);
      c.dir = plan.points[p].label.empty() ? fs::path("cases") / seed_dir
                                           : fs::path("cases") / plan.points[p].label / seed_dir;
      try {
        c.spec = scenario::load_scenario(plan.scenario, overrides);
      } catch (const ScenarioError& e) {
        throw ScenarioError(fmt::format("case {}: {}", c.name(), e.what()), e.key);
      }
      plan.cases.push_back(std::move(c));
    }
  }
}

void check_seeds(int seeds, const std::string& where) {
  if (seeds < 1 || seeds > 100000)
    throw ScenarioError(fmt::format("{}: seeds = {}: must be 1 to 100000", where, seeds), "seeds");
}

}  // namespace

std::vector<double> range_values(double from, double to, double step) {
  std::vector<double> values;
  const double count = std::floor((to - from) / step + 1e-9);
  for (long long i = 0; i <= static_cast<long long>(count); ++i)
    values.push_back(std::stod(fmt::format("{:.12g}", from + static_cast<double>(i) * step)));
  return values;
}

nlohmann::json Plan::json() const {
  nlohmann::json points_json = nlohmann::json::array();
  for (const Point& p : points) {
    nlohmann::json set = nlohmann::json::array();
    for (const Assignment& a : p.overrides) set.push_back(a.text());
    points_json.push_back({{"label", p.label}, {"set", set}});
  }
  return {{"scenario", fs::absolute(scenario).lexically_normal().string()},
          {"set", overrides},
          {"points", points_json},
          {"seeds", seeds},
          {"first_seed", first_seed},
          {"cases", cases.size()}};
}

Plan grid_plan(const fs::path& scenario, const std::vector<std::string>& overrides,
               const std::vector<Axis>& axes, int seeds) {
  check_seeds(seeds, "seeds");
  for (const std::string& o : overrides)
    if (o.rfind("run.seed=", 0) == 0)
      throw ScenarioError(fmt::format("--set {}: the first seed is the scenario's run.seed; "
                                      "the cases take it and the next seeds - 1",
                                      io::quoted(o)),
                          "run.seed");
  const std::string kind = scenario::scenario_kind_of(scenario, overrides);
  Plan plan;
  plan.scenario = scenario;
  plan.overrides = overrides;
  plan.points = {Point{}};
  plan.seeds = seeds;
  double count = seeds;
  std::string product;  // "5 values of KEY x ... x 2 seeds"
  for (const Axis& axis : axes) {
    known_key(axis.key, "grid", kind);
    for (std::size_t i = 0; i < axis.values.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (same_value(axis.values[i], axis.values[j]))
          throw ScenarioError(
              fmt::format("grid {}: the value {} is given twice ({} and {}): each "
                          "point would be run twice into one folder",
                          axis.key, bare(axis.values[i]), axis.values[j], axis.values[i]),
              axis.key);
    count *= static_cast<double>(axis.values.size());
    product += fmt::format("{} values of {} x ", axis.values.size(), axis.key);
  }
  product += fmt::format("{} seeds", seeds);
  if (count > max_plan_cases)
    throw ScenarioError(fmt::format("the grid makes {:.3g} cases ({}), more than a plan may hold "
                                    "({:.0f})",
                                    count, product, max_plan_cases),
                        "grid");
  for (const Axis& axis : axes) {
    std::vector<Point> product;
    for (const Point& p : plan.points) {
      for (const std::string& v : axis.values) {
        Point q = p;
        q.overrides.push_back({axis.key, v});
        q.label += (q.label.empty() ? "" : ",") + axis.key + "=" + bare(v);
        product.push_back(std::move(q));
      }
    }
    plan.points = std::move(product);
  }
  resolve_cases(plan);
  return plan;
}

Plan ensemble_plan(const fs::path& scenario, const std::vector<std::string>& overrides, int seeds) {
  return grid_plan(scenario, overrides, {}, seeds);
}

bool is_sweep_file(const fs::path& file) {
  if (io::not_a_file(file)) return false;  // a pipe would block here: the reader names it
  try {
    return toml::parse_file(file.string())["scenario"].is_string();
  } catch (const toml::parse_error&) {
    return false;
  }
}

Plan read_sweep(const fs::path& file, const std::vector<std::string>& overrides) {
  if (const auto what = io::not_a_file(file))
    throw ScenarioError(fmt::format("{}: is {}, not a sweep file", file.string(), *what), "");
  toml::table table;
  try {
    table = toml::parse_file(file.string());
  } catch (const toml::parse_error& e) {
    throw ScenarioError(fmt::format("{}: {}", position(file, e.source()), e.description()), "");
  }
  for (const auto& [name, node] : table) {
    const std::string key(name.str());
    if (key != "scenario" && key != "seeds" && key != "set" && key != "grid")
      throw ScenarioError(fmt::format("{}: unknown sweep key '{}' (a sweep has scenario, seeds, "
                                      "[set] and [grid])",
                                      position(file, node.source()), io::quoted(key)),
                          key);
  }
  const auto scenario_name = table["scenario"].value<std::string>();
  if (!scenario_name)
    throw ScenarioError(fmt::format("{}: scenario = \"FILE.toml\" is missing", file.string()),
                        "scenario");
  const fs::path scenario = fs::path(*scenario_name).is_absolute()
                                ? fs::path(*scenario_name)
                                : file.parent_path() / *scenario_name;
  const std::string kind = scenario::scenario_kind_of(scenario, overrides);
  int seeds = 1;
  if (const toml::node* n = table.get("seeds")) {
    if (!n->is_integer())
      throw ScenarioError(
          fmt::format("{}: seeds must be a whole number", position(file, n->source())), "seeds");
    const long long count = n->value<long long>().value();
    check_seeds(count > 100000 ? 100001 : static_cast<int>(count), position(file, n->source()));
    seeds = static_cast<int>(count);
  }
  std::vector<std::string> fixed_overrides;
  if (const toml::table* set = table["set"].as_table()) {
    std::vector<Leaf> fixed;
    leaves(*set, "", false, kind, fixed);
    for (const Leaf& leaf : fixed) {
      const std::string where = position(file, leaf.node->source());
      scenario::ScenarioSpec scratch;
      scenario::set_key(scratch, known_key(leaf.key, where, kind), *leaf.node, where);
      fixed_overrides.push_back(leaf.key + "=" + toml_text(*leaf.node));
    }
  }
  // a --set run.seed is refused by grid_plan, as for an ensemble.
  fixed_overrides.insert(fixed_overrides.end(), overrides.begin(), overrides.end());
  std::vector<Axis> axes;
  if (const toml::table* grid = table["grid"].as_table()) {
    std::vector<Leaf> leaves_in_order;
    leaves(*grid, "", true, kind, leaves_in_order);
    for (const Leaf& leaf : leaves_in_order)
      axes.push_back({leaf.key, grid_values(leaf, file, kind)});
  }
  return grid_plan(scenario, fixed_overrides, axes, seeds);
}

}  // namespace talus::campaign
