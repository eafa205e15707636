#include "flume/obstacle_rules.h"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <set>

#include "flume/obstacles.h"
#include "flume/spec.h"

namespace talus::flume {
namespace {

using scenario::Contradiction;
using scenario::KeyRule;
using scenario::ScenarioSpec;
using Found = std::optional<Contradiction>;

// every contradiction blames the list, the key of the entry leading its words.
constexpr const char* list_key = "flume.obstacles";

std::string entry(size_t i, const char* leaf) {
  return fmt::format("flume.obstacles[{}].{}", i, leaf);
}

// a list that must hold three numbers (or none, where none is allowed).
Found three(size_t i, const char* leaf, const std::vector<double>& v, bool may_be_empty) {
  if (v.size() == 3 || (may_be_empty && v.empty())) return {};
  return Contradiction{list_key, fmt::format("{} = [{}]: expected three numbers", entry(i, leaf),
                                             fmt::join(v, ", "))};
}

Found entries_whole(const ScenarioSpec& s) {
  std::set<std::string> names;
  const auto& list = sections(s).flume.obstacles;
  for (size_t i = 0; i < list.size(); ++i) {
    const ObstacleSpec& o = list[i];
    if (o.name.empty())
      return Contradiction{
          list_key, fmt::format("{} is unset: each obstacle needs a name", entry(i, "name"))};
    if (o.name.find_first_not_of(
            "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
        std::string::npos)
      return Contradiction{list_key,
                           fmt::format("{} = \"{}\": a name of letters, digits, '_' and '-' (it "
                                       "heads columns of obstacles.csv)",
                                       entry(i, "name"), o.name)};
    if (!names.insert(o.name).second)
      return Contradiction{
          list_key, fmt::format("{} = \"{}\": another obstacle has it", entry(i, "name"), o.name)};
    if (o.type == "box") {
      if (auto f = three(i, "centre", o.centre, false)) return f;
      if (auto f = three(i, "size", o.size, false)) return f;
    } else {
      if (o.file.empty())
        return Contradiction{list_key,
                             fmt::format("{} is unset: an obstacle of type \"stl\" needs its file",
                                         entry(i, "file"))};
      if (auto f = three(i, "offset", o.offset, true)) return f;
    }
    if (auto f = three(i, "rotation_deg", o.rotation_deg, true)) return f;
  }
  return {};
}

// a solid needs a closed surface: the contact law takes its inside from its facets.
Found meshes_closed(const ScenarioSpec& s) {
  const auto& list = sections(s).flume.obstacles;
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i].type != "stl") continue;
    scenario::TriangleMesh mesh;
    try {
      mesh = placed_mesh(list[i]);
    } catch (const scenario::StlError& e) {
      return Contradiction{
          list_key, fmt::format("{} = \"{}\": {}", entry(i, "file"), list[i].file, e.what())};
    }
    // closure on the file's own vertices: the placement maps equal vertices to equal ones.
    ObstacleSpec as_read = list[i];
    as_read.scale = 1, as_read.rotation_deg.clear(), as_read.offset.clear();
    const size_t open = open_edges(placed_mesh(as_read));
    if (open > 0)
      return Contradiction{
          list_key,
          fmt::format("{} = \"{}\": the mesh is not closed ({} edges not shared by exactly two of "
                      "its {} facets): a solid obstacle needs a closed surface",
                      entry(i, "file"), list[i].file, open, mesh.triangles.size())};
  }
  return {};
}

std::string box_text(const PlacedObstacle& p) {
  return fmt::format("[{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] x [{:.4g}, {:.4g}] m", p.lower.x(),
                     p.upper.x(), p.lower.y(), p.upper.y(), p.lower.z(), p.upper.z());
}

// the key an obstacle is placed by.
std::string placing_key(size_t i, const ObstacleSpec& o) {
  return o.type == "box" ? entry(i, "centre") : entry(i, "offset");
}

Found inside_flume(const ScenarioSpec& s) {
  const std::vector<PlacedObstacle> placed = place_obstacles(s);
  const double L = sections(s).flume.length, W = sections(s).flume.width, tol = 1e-9;
  for (size_t i = 0; i < placed.size(); ++i) {
    const PlacedObstacle& p = placed[i];
    if (p.lower.x() >= -tol && p.upper.x() <= L + tol && p.lower.y() >= -tol &&
        p.upper.y() <= W + tol && p.lower.z() >= -tol)
      continue;
    return Contradiction{
        list_key,
        fmt::format(
            "{}: obstacle \"{}\" spans {}, outside the flume: its box must lie on or above the "
            "base, 0 <= x <= flume.length = {:g} m, 0 <= y <= flume.width = {:g} m",
            placing_key(i, sections(s).flume.obstacles[i]), p.name, box_text(p), L, W)};
  }
  return {};
}

Found clear_of_sample(const ScenarioSpec& s) {
  const std::vector<PlacedObstacle> placed = place_obstacles(s);
  const auto& sample = sections(s).sample;
  const double gate = sample.gate_position.value_or(sample.length);
  const double top = sample.length * sample.height / gate;  // the box's column behind the gate
  for (size_t i = 0; i < placed.size(); ++i) {
    const PlacedObstacle& p = placed[i];
    // the bounding boxes: a rotated box is refused when its box overlaps, even if it does not.
    if (p.lower.x() >= gate || p.lower.z() >= top || p.upper.y() <= 0 ||
        p.lower.y() >= sections(s).flume.width)
      continue;
    return Contradiction{
        list_key,
        fmt::format("{}: obstacle \"{}\" spans {}: it overlaps the sample box behind the gate, [0, "
                    "{:g}] x [0, {:g}] x [0, {:.4g}] m (sample.length, flume.width, the column "
                    "sample.length x sample.height over the gate)",
                    placing_key(i, sections(s).flume.obstacles[i]), p.name, box_text(p), gate,
                    sections(s).flume.width, top)};
  }
  return {};
}

}  // namespace

std::vector<KeyRule> obstacle_rules() {
  return {
      {{"flume.obstacles"},
       "each obstacle named once, a box with three numbers of centre and size, an stl with its "
       "file, rotation_deg and offset three numbers or unset",
       entries_whole},
      {{"flume.obstacles"},
       "each stl obstacle's file readable and closed (each edge shared by exactly two facets)",
       meshes_closed},
      {{"flume.obstacles", "flume.length", "flume.width"},
       "each obstacle's bounding box on or above the base and between the sides and ends",
       inside_flume},
      {{"flume.obstacles", "sample.length", "sample.height", "sample.gate_position"},
       "each obstacle's bounding box clear of the sample box behind the gate",
       clear_of_sample},
  };
}

}  // namespace talus::flume
