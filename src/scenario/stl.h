#pragma once
// stl files (ascii and binary) -> triangles in metres -> triangle walls of one mesh. the engine
// reads no files: a scenario, a test or a library user reads the mesh here and hands the walls
// to World::set_walls with the rest.
//   auto mesh = read_stl("obstacle.stl", {.scale = 1e-3, .offset = {1.2, 0.1, 0}});  // mm file
//   std::vector<Wall> walls = flow_walls(spec);
//   auto facets = mesh_walls(mesh, {1e9, 21}, 1, "obstacle");
//   walls.insert(walls.end(), facets.begin(), facets.end());
#include <array>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "engine/vec.h"
#include "engine/wall.h"

namespace talus::scenario {

// a malformed file: the message names the file and the line (ascii) or facet (binary).
struct StlError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// vertex in m = scale * vertex in the file + offset (stl has no unit; cad often writes mm).
struct StlPlacement {
  double scale = 1;
  Vec3 offset = Vec3::Zero();  // unit: m
};

struct TriangleMesh {
  std::vector<std::array<Vec3, 3>> triangles;  // unit: m, corners in the file's order
};

// a file is binary when its size is 84 + 50 n bytes with n the facet count of its header
// (a binary header may itself begin with "solid"), else ascii when it begins with "solid".
// the facets' stored normals are ignored: the engine takes a facet's normal from its corners.
TriangleMesh read_stl(const std::filesystem::path& file, const StlPlacement& placement = {});

// the same from the bytes of a file; `source` names it in errors.
TriangleMesh parse_stl(std::string_view bytes, const std::string& source,
                       const StlPlacement& placement = {});

// one triangle wall per facet, named "<name> <facet number>", all with `material` and mesh id
// `mesh_id` (facets of one mesh are compared on seams; give each mesh its own id). degenerate
// facets (zero area: no face to touch, their edges are their neighbours') are left out.
std::vector<Wall> mesh_walls(const TriangleMesh& mesh, const WallMaterial& material,
                             std::uint32_t mesh_id, const std::string& name);

}  // namespace talus::scenario
