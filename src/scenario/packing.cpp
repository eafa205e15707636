#include "scenario/packing.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "scenario/keys.h"

namespace talus::scenario {
namespace {

constexpr const char* key = "sample.packing";

std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ',')) out.push_back(cell);
  return out;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw ScenarioError(fmt::format("{} = \"{}\": {}", key, path, what), key);
}

}  // namespace

std::vector<PackedGrain> read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "cannot be read (a settled_grains.csv that a run wrote)");
  std::string line;
  if (!std::getline(in, line)) fail(path, "is empty");
  const std::vector<std::string> header = cells(line);
  std::map<std::string, size_t> column;
  for (size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  const std::vector<std::string> needed = {
      "id",      "diameter_m",    "mass_kg",       "x_m",          "y_m",     "z_m",
      "q_w",     "q_x",           "q_y",           "q_z",          "v_x_mps", "v_y_mps",
      "v_z_mps", "omega_x_rad_s", "omega_y_rad_s", "omega_z_rad_s"};
  for (const std::string& name : needed)
    if (!column.count(name)) fail(path, fmt::format("has no column {}", name));
  std::vector<PackedGrain> grains;
  long long row = 1;
  while (std::getline(in, line)) {
    ++row;
    if (line.empty()) continue;
    const std::vector<std::string> values = cells(line);
    auto number = [&](const std::string& name) {
      const size_t i = column.at(name);
      double v = 0;
      const std::string& text = i < values.size() ? values[i] : std::string();
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(v))
        fail(path, fmt::format("row {}: {} = \"{}\" is not a number", row, name, text));
      return v;
    };
    PackedGrain g;
    g.id = std::llround(number("id"));
    g.diameter = number("diameter_m");
    g.mass = number("mass_kg");
    if (!(g.diameter > 0) || !(g.mass > 0))
      fail(path, fmt::format("row {}: a grain needs diameter_m and mass_kg > 0", row));
    g.position = {number("x_m"), number("y_m"), number("z_m")};
    g.orientation = Quat(number("q_w"), number("q_x"), number("q_y"), number("q_z"));
    if (std::abs(g.orientation.norm() - 1) > 1e-9)
      fail(path, fmt::format("row {}: the orientation (q_w, q_x, q_y, q_z) is not a unit "
                             "quaternion (norm {:.6g})",
                             row, g.orientation.norm()));
    g.velocity = {number("v_x_mps"), number("v_y_mps"), number("v_z_mps")};
    g.angular_velocity = {number("omega_x_rad_s"), number("omega_y_rad_s"),
                          number("omega_z_rad_s")};
    grains.push_back(g);
  }
  if (grains.empty()) fail(path, "holds no grain");
  return grains;
}

}  // namespace talus::scenario
