#include "analysis/run_record.h"

#include <fmt/format.h>

#include <fstream>
#include <limits>

#include "io/csv_table.h"

namespace talus::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json read_json_object(const fs::path& dir, const fs::path& file) {
  std::ifstream in(file);
  if (!in)
    throw io::InputError(fmt::format("{}: cannot be opened (is {} a talus results folder?)",
                                     file.string(), dir.string()));
  json run = json::parse(in, nullptr, false);
  if (run.is_discarded() || !run.is_object())
    throw io::InputError(fmt::format("{}: not a json object", file.string()));
  return run;
}

const json& required(const json& run, const fs::path& file, const std::string& pointer) {
  const json::json_pointer p(pointer);
  if (!run.contains(p) || run.at(p).is_null())
    throw io::InputError(fmt::format("{}: no {}", file.string(), pointer));
  return run.at(p);
}

template <typename T>
T required_as(const json& run, const fs::path& file, const std::string& pointer) {
  const json& value = required(run, file, pointer);
  try {
    return value.get<T>();
  } catch (const json::exception&) {
    throw io::InputError(
        fmt::format("{}: {} has the wrong type ({})", file.string(), pointer, value.dump()));
  }
}

// the value `read` gives, or the exception it throws, kept for when the key is asked for.
template <typename Read>
auto key_value(Read read) -> KeyValue<decltype(read())> {
  using T = decltype(read());
  try {
    return KeyValue<T>::of(read());
  } catch (...) {
    return KeyValue<T>::failed(std::current_exception());
  }
}

ReportKeys report_keys(const json& run) {
  const json::json_pointer where("/scenario/report");
  const json keys = run.contains(where) ? run.at(where) : json::object();
  auto number = [&](const char* key) -> std::optional<double> {
    if (keys.contains(key) && keys.at(key).is_number()) return keys.at(key).get<double>();
    return std::nullopt;
  };
  return {number("smoothing_lambda"), number("smoothing_df"), number("residual_window")};
}

std::string grain_shape(const json& run) {
  const json::json_pointer p("/scenario/grain/shape");
  return run.contains(p) && run.at(p).is_string() ? run.at(p).get<std::string>() : "";
}

// the end wall alone is no barrier to report: its curves are wall_forces.csv's.
std::vector<BarrierEntry> barriers(const json& run) {
  std::vector<BarrierEntry> out;
  if (!run.contains("barriers") || !run.at("barriers").is_array() || run.at("barriers").size() < 2)
    return out;
  for (const json& entry : run.at("barriers"))
    out.push_back({entry.at("name").get<std::string>(), entry});
  return out;
}

std::vector<BarrierEntry> obstacles(const json& run) {
  std::vector<BarrierEntry> out;
  if (!run.contains("obstacles") || !run.at("obstacles").is_array()) return out;
  for (const json& entry : run.at("obstacles"))
    out.push_back({entry.at("name").get<std::string>(), entry});
  return out;
}

}  // namespace

RunRecord read_run_record(const fs::path& dir) {
  const fs::path file = dir / "run.json";
  const json run = read_json_object(dir, file);
  // the report of the flume kind; runs before scenario.kind existed are flume runs.
  const json::json_pointer kind("/scenario/scenario/kind");
  if (run.contains(kind) && run.at(kind) != "flume")
    throw io::InputError(fmt::format("{}: a {} run; talus report reads flume runs", file.string(),
                                     run.at(kind).dump()));
  RunRecord r;
  r.file = file;
  r.test = required_as<std::string>(run, file, "/test");
  r.grains = required_as<long long>(run, file, "/grains");
  r.sample_mass_kg = required_as<double>(run, file, "/sample_mass_kg");
  r.grain_shape = grain_shape(run);
  r.report = report_keys(run);
  r.barriers = barriers(run);
  r.obstacles = obstacles(run);
  if (run.contains("net") && run.at("net").is_object())
    r.net = BarrierEntry{required_as<std::string>(run, file, "/net/name"), run.at("net")};
  r.d50_m = key_value([&] { return required_as<double>(run, file, "/d50_m"); });
  r.slope_deg =
      key_value([&] { return required_as<double>(run, file, "/scenario/flume/slope_deg"); });
  r.width_m = key_value([&] { return required_as<double>(run, file, "/scenario/flume/width"); });
  r.flow_window_m = key_value([&] {
    if (!run.contains("flow_window")) return 0.1;
    const json& w = run.at("flow_window");
    return w.value("upstream_far_m", 0.5) - w.value("upstream_near_m", 0.4);
  });
  r.reported_d50_m =
      key_value([&] { return run.value("d50_m", std::numeric_limits<double>::quiet_NaN()); });
  return r;
}

}  // namespace talus::analysis
