#include "flume/packing.h"

#include <fmt/format.h>

#include <cmath>

#include "io/csv_table.h"
#include "scenario/keys.h"

namespace talus::flume {

using scenario::ScenarioError;

namespace {

constexpr const char* key = "sample.packing";

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw ScenarioError(fmt::format("{} = \"{}\": {}", key, path, what), key);
}

}  // namespace

std::vector<PackedGrain> read_packing(const std::string& path) {
  try {
    // the reader of talus' own records: a header, then finite numbers only.
    const io::CsvTable table = io::read_csv(path);
    auto col = [&](const char* name) -> const std::vector<double>& { return table.column(name); };
    const auto &id = col("id"), &d = col("diameter_m"), &m = col("mass_kg");
    const auto &x = col("x_m"), &y = col("y_m"), &z = col("z_m");
    const auto &qw = col("q_w"), &qx = col("q_x"), &qy = col("q_y"), &qz = col("q_z");
    const auto &vx = col("v_x_mps"), &vy = col("v_y_mps"), &vz = col("v_z_mps");
    const auto &wx = col("omega_x_rad_s"), &wy = col("omega_y_rad_s"), &wz = col("omega_z_rad_s");
    std::vector<PackedGrain> grains(table.rows());
    for (size_t i = 0; i < grains.size(); ++i) {
      PackedGrain& g = grains[i];
      g.id = std::llround(id[i]);
      g.diameter = d[i];
      g.mass = m[i];
      if (!(g.diameter > 0) || !(g.mass > 0))
        fail(path, fmt::format("grain {}: a grain needs diameter_m and mass_kg > 0", g.id));
      g.position = {x[i], y[i], z[i]};
      g.orientation = Quat(qw[i], qx[i], qy[i], qz[i]);
      if (std::abs(g.orientation.norm() - 1) > 1e-9)
        fail(path, fmt::format("grain {}: the orientation (q_w, q_x, q_y, q_z) is not a unit "
                               "quaternion (norm {:.6g})",
                               g.id, g.orientation.norm()));
      g.velocity = {vx[i], vy[i], vz[i]};
      g.angular_velocity = {wx[i], wy[i], wz[i]};
    }
    if (grains.empty()) fail(path, "holds no grain");
    return grains;
  } catch (const io::InputError& e) {
    fail(path, e.what());
  }
}

}  // namespace talus::flume
