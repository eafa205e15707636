#pragma once
// the flume's obstacles ([[flume.obstacles]]) as engine walls and sensors: a box is one box
// wall, an stl mesh one triangle wall per facet. each obstacle carries three sensors over all
// its walls (its total force, and its moment about the x, y and z lines through its centre):
// three, because an engine sensor reads the moment about one line.
#include <string>
#include <vector>

#include "engine/sensors.h"
#include "engine/wall.h"
#include "flume/spec.h"
#include "scenario/stl.h"

namespace talus::flume {

struct PlacedObstacle {
  std::string name;
  std::vector<Wall> walls;              // the box, or the mesh's facets (degenerate ones left out)
  Vec3 lower{0, 0, 0}, upper{0, 0, 0};  // unit: m, the box around it, in the flume's frame
  Vec3 centre{0, 0, 0};  // unit: m, the moment point: the box's centre, the mesh's box's centre
};

// R = Rz(c) Ry(b) Rx(a) of rotation_deg = [a, b, c] (empty: the identity).
Mat3 obstacle_rotation(const std::vector<double>& rotation_deg);

// the stl's facets as the obstacle places them: v -> R (scale v) + offset.
scenario::TriangleMesh placed_mesh(const ObstacleSpec& o);

// the edges of a mesh not shared by exactly two facets (0: closed); vertices compared exactly.
size_t open_edges(const scenario::TriangleMesh& mesh);

// one obstacle in the flume; an stl is read here (scenario::StlError when it does not read).
// `mesh_id` tells its facets from another mesh's.
PlacedObstacle place_obstacle(const ObstacleSpec& o, const WallMaterial& material,
                              std::uint32_t mesh_id);

// every obstacle of the spec, in the order of [[flume.obstacles]], with its material.
std::vector<PlacedObstacle> place_obstacles(const scenario::ScenarioSpec& spec);

// the walls of all, in order.
std::vector<Wall> obstacle_walls(const std::vector<PlacedObstacle>& obstacles);

// three sensors an obstacle ("<name>", "<name> my", "<name> mz"), over its walls from
// first_wall on (their order in obstacle_walls): moments about x, y, z through its centre.
std::vector<Sensor> obstacle_sensors(const std::vector<PlacedObstacle>& obstacles,
                                     Index first_wall);

}  // namespace talus::flume
