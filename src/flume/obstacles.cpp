#include "flume/obstacles.h"

#include <algorithm>
#include <array>
#include <map>
#include <numbers>

namespace talus::flume {
namespace {

Vec3 vec3_or(const std::vector<double>& v, const Vec3& otherwise) {
  return v.size() == 3 ? Vec3(v[0], v[1], v[2]) : otherwise;
}

}  // namespace

Mat3 obstacle_rotation(const std::vector<double>& rotation_deg) {
  if (rotation_deg.size() != 3) return Mat3::Identity();
  const double to_rad = std::numbers::pi / 180;
  return (Eigen::AngleAxisd(rotation_deg[2] * to_rad, Vec3::UnitZ()) *
          Eigen::AngleAxisd(rotation_deg[1] * to_rad, Vec3::UnitY()) *
          Eigen::AngleAxisd(rotation_deg[0] * to_rad, Vec3::UnitX()))
      .toRotationMatrix();
}

scenario::TriangleMesh placed_mesh(const ObstacleSpec& o) {
  // the file as written (scale 1): its vertices, compared exactly for closure, stay as read.
  scenario::TriangleMesh mesh = scenario::read_stl(o.file);
  const Mat3 r = obstacle_rotation(o.rotation_deg);
  const Vec3 offset = vec3_or(o.offset, Vec3::Zero());
  for (auto& t : mesh.triangles)
    for (Vec3& v : t) v = r * (o.scale * v) + offset;
  return mesh;
}

size_t open_edges(const scenario::TriangleMesh& mesh) {
  // an edge by its two vertices, the lesser first; counted over every facet.
  using Point = std::array<double, 3>;
  std::map<std::pair<Point, Point>, int> count;
  auto point = [](const Vec3& v) { return Point{v.x(), v.y(), v.z()}; };
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) {
      Point a = point(t[e]), b = point(t[(e + 1) % 3]);
      if (b < a) std::swap(a, b);
      ++count[{a, b}];
    }
  size_t open = 0;
  for (const auto& [edge, n] : count) open += n != 2;
  return open;
}

PlacedObstacle place_obstacle(const ObstacleSpec& o, const WallMaterial& material,
                              std::uint32_t mesh_id) {
  PlacedObstacle p;
  p.name = o.name;
  const Mat3 r = obstacle_rotation(o.rotation_deg);
  if (o.type == "box") {
    const Vec3 centre = vec3_or(o.centre, Vec3::Zero());
    const Vec3 half = 0.5 * vec3_or(o.size, Vec3::Zero());
    p.walls.push_back(box_wall(o.name, centre, {r.col(0), r.col(1), r.col(2)}, half, material));
    Vec3 reach = Vec3::Zero();  // of the bounding box: sum of |axis| * half edge
    for (int i = 0; i < 3; ++i) reach += r.col(i).cwiseAbs() * half[i];
    p.lower = centre - reach;
    p.upper = centre + reach;
    p.centre = centre;
    return p;
  }
  const scenario::TriangleMesh mesh = placed_mesh(o);
  p.walls = scenario::mesh_walls(mesh, material, mesh_id, o.name);
  p.lower = Vec3::Constant(1e300);
  p.upper = Vec3::Constant(-1e300);
  for (const auto& t : mesh.triangles)
    for (const Vec3& v : t) p.lower = p.lower.cwiseMin(v), p.upper = p.upper.cwiseMax(v);
  p.centre = 0.5 * (p.lower + p.upper);
  return p;
}

std::vector<PlacedObstacle> place_obstacles(const scenario::ScenarioSpec& s) {
  std::vector<PlacedObstacle> out;
  const WallsSpec& walls = sections(s).walls;
  const double walls_e = walls.young_modulus.value_or(10 * s.grain.young_modulus);
  const FrictionRule rule =
      s.contact.friction_rule == "min" ? FrictionRule::min : FrictionRule::own;
  std::uint32_t mesh_id = 1;  // 0: no mesh
  for (const ObstacleSpec& o : sections(s).flume.obstacles) {
    // the barrier surface's material, each value unless the obstacle sets its own.
    const double friction = o.friction_deg.value_or(walls.barrier.friction_deg);
    const WallMaterial m{o.young_modulus.value_or(walls.barrier.young_modulus.value_or(walls_e)),
                         contact_friction_deg(rule, s.grain.friction_deg, friction)};
    out.push_back(place_obstacle(o, m, mesh_id++));
  }
  return out;
}

std::vector<Wall> obstacle_walls(const std::vector<PlacedObstacle>& obstacles) {
  std::vector<Wall> out;
  for (const PlacedObstacle& o : obstacles) out.insert(out.end(), o.walls.begin(), o.walls.end());
  return out;
}

std::vector<Sensor> obstacle_sensors(const std::vector<PlacedObstacle>& obstacles,
                                     Index first_wall) {
  std::vector<Sensor> out;
  Index w = first_wall;
  for (const PlacedObstacle& o : obstacles) {
    Sensor s;
    s.walls.resize(o.walls.size());
    for (Index& i : s.walls) i = w++;
    s.moment_point = o.centre;
    const char* suffix[3] = {"", " my", " mz"};
    for (int axis = 0; axis < 3; ++axis) {
      s.name = o.name + suffix[axis];
      s.moment_axis = Vec3::Unit(axis);
      out.push_back(s);
    }
  }
  return out;
}

}  // namespace talus::flume
