#include "flume/measurements.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/spatial_sort.h"
#include "flume/geometry.h"

namespace talus::flume {

double fastest_speed(const State& s) {
  double fastest2 = 0;
  for (size_t i = 0; i < s.bodies.size(); ++i)
    if (s.bodies.shape[i] == grain_shape)
      fastest2 = std::max(fastest2, s.bodies.velocity[i].squaredNorm());
  return std::sqrt(fastest2);
}

double momentum_x(const State& s) {
  double p = 0;  // in id order
  for (const Index i : index_by_id(s.bodies.id)) p += s.bodies.mass[i] * s.bodies.velocity[i].x();
  return p;
}

nlohmann::json surface_profile(const State& s, double gate) {
  const double bin = 0.01;
  const int bins = static_cast<int>(std::ceil(gate / bin - 1e-9));
  std::vector<double> top(bins, 0.0);
  for (size_t k = 0; k < s.spheres.size(); ++k) {
    if (s.bodies.shape[s.spheres.body[k]] != grain_shape) continue;
    const Vec3& x = s.spheres.position[k];
    const int b = std::clamp(static_cast<int>(std::floor(x.x() / bin)), 0, bins - 1);
    top[b] = std::max(top[b], x.z() + s.spheres.radius[k]);
  }
  std::vector<double> centre;
  for (int b = 0; b < bins; ++b) centre.push_back((b + 0.5) * bin);
  return {{"bin_width_m", bin},
          {"x_m", centre},
          {"top_m", top},
          {"max_m", *std::max_element(top.begin(), top.end())}};
}

std::string window_rows(const State& s, double t, double far, double near) {
  std::string out;
  for (const Index i : index_by_id(s.bodies.id)) {
    const Vec3& x = s.bodies.position[i];
    if (s.bodies.shape[i] == grain_shape && x.x() >= far && x.x() <= near)
      out += fmt::format("{:.9g},{},{:.6g},{:.6g}\n", t, s.bodies.id[i], x.z(),
                         s.bodies.velocity[i].x());
  }
  return out;
}

std::vector<double> barrier_row(const SensorSums& sums, size_t i, const Barrier& b, double width) {
  std::vector<double> values(b.segments + 2);
  double total = 0, moment = 0;
  for (int s = 0; s < b.segments; ++s) {
    values[s] = sums.reading[i].bin_load[s] / (sums.steps * width);
    total += values[s];
    moment += values[s] * b.segment_heights[s];
  }
  values[b.segments] = total;
  values[b.segments + 1] = moment;
  return values;
}

std::vector<double> obstacle_row(const SensorSums& sums, size_t first, size_t count) {
  std::vector<double> values;
  const double steps = static_cast<double>(sums.steps);
  for (size_t o = 0; o < count; ++o) {
    const size_t s = first + 3 * o;
    const Vec3& f = sums.reading[s].force;
    values.insert(values.end(), {f.x() / steps, f.y() / steps, f.z() / steps});
    for (size_t a = 0; a < 3; ++a) values.push_back(sums.reading[s + a].moment / steps);
  }
  return values;
}

std::string obstacles_header(const std::vector<PlacedObstacle>& obstacles) {
  std::string header = "t";
  for (const PlacedObstacle& o : obstacles)
    for (const char* c : {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}) header += "," + o.name + "_" + c;
  return header;
}

nlohmann::json obstacles_json(const std::vector<PlacedObstacle>& obstacles) {
  nlohmann::json out = nlohmann::json::array();
  for (const PlacedObstacle& o : obstacles) {
    auto v = [](const Vec3& x) { return std::vector<double>{x.x(), x.y(), x.z()}; };
    out.push_back({{"name", o.name},
                   {"walls", o.walls.size()},
                   {"lower_m", v(o.lower)},
                   {"upper_m", v(o.upper)},
                   {"moment_point_m", v(o.centre)},
                   {"file", "obstacles.csv"},
                   {"columns",
                    {o.name + "_Fx", o.name + "_Fy", o.name + "_Fz", o.name + "_Mx", o.name + "_My",
                     o.name + "_Mz"}}});
  }
  return out;
}

std::vector<double> overflow(const State& state, const std::vector<Barrier>& barriers) {
  std::vector<Vec3> origin, normal;  // each barrier's plane, once, not once a grain
  for (const Barrier& b : barriers) {
    origin.push_back(state.walls[b.wall].origin);
    normal.push_back(state.walls[b.wall].normal());
  }
  std::vector<double> mass(barriers.size(), 0.0);
  for (const Index i : index_by_id(state.bodies.id)) {
    if (state.bodies.shape[i] != grain_shape) continue;
    const Vec3& x = state.bodies.position[i];
    for (size_t b = 0; b < barriers.size(); ++b)
      if ((x - origin[b]).dot(normal[b]) < 0) mass[b] += state.bodies.mass[i];
  }
  return mass;
}

}  // namespace talus::flume
