#include "flume/obstacles.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "engine/scene.h"
#include "engine/world.h"
#include "flume/geometry.h"
#include "scenario/key_rules.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace talus::flume {
namespace {

namespace fs = std::filesystem;
using scenario::ScenarioError;
using scenario::ScenarioSpec;

const fs::path data = TALUS_TEST_DATA;

ScenarioSpec parse(const std::string& text, const std::string& name = "case.toml") {
  return scenario::parse_scenario(text, name);
}

// a box downstream of the gate on the base, a unit cube 2 cm on an edge beside it.
const char* two_obstacles = R"(
[[flume.obstacles]]
name = "block"
type = "box"
centre = [1.0, 0.15, 0.025]
size = [0.1, 0.2, 0.05]
rotation_deg = [0, 0, 90]
friction_deg = 30
[[flume.obstacles]]
name = "cube"
type = "stl"
file = "unit_cube.stl"
scale = 0.02
rotation_deg = [0, 0, 90]
offset = [1.5, 0.1, 0]
)";

TEST(ObstacleKeys, AreReadFromAnArrayOfTables) {
  const ScenarioSpec s = parse(two_obstacles, (data / "case.toml").string());
  const auto& o = sections(s).flume.obstacles;
  ASSERT_EQ(o.size(), 2u);
  EXPECT_EQ(o[0].name, "block");
  EXPECT_EQ(o[0].type, "box");
  EXPECT_EQ(o[0].size, (std::vector<double>{0.1, 0.2, 0.05}));
  EXPECT_EQ(o[0].friction_deg, 30);
  EXPECT_FALSE(o[0].young_modulus);
  EXPECT_EQ(o[1].type, "stl");
  EXPECT_EQ(o[1].scale, 0.02);
  // the file from the scenario file's folder.
  EXPECT_EQ(fs::path(o[1].file), (data / "unit_cube.stl").lexically_normal());
}

TEST(ObstacleKeys, SetFromTheCommandLineAsInlineTables) {
  const ScenarioSpec s = scenario::parse_scenario(
      "", "case.toml",
      {"flume.obstacles=[{name = \"a\", centre = [1, 0.15, 0.02], size = [0.1, 0.1, 0.04]}]"});
  ASSERT_EQ(sections(s).flume.obstacles.size(), 1u);
  EXPECT_EQ(sections(s).flume.obstacles[0].type, "box");  // the default
  EXPECT_EQ(sections(s).flume.obstacles[0].centre, (std::vector<double>{1, 0.15, 0.02}));
}

TEST(ObstacleKeys, RecordAndReadBackAsTheyWere) {
  const ScenarioSpec s = parse(two_obstacles, (data / "case.toml").string());
  const nlohmann::json recorded = scenario::resolved_json(s);
  EXPECT_EQ(recorded["flume"]["obstacles"].size(), 2u);
  EXPECT_TRUE(recorded["flume"]["obstacles"][1]["friction_deg"].is_null());
  const ScenarioSpec back = scenario::spec_from_json(recorded);
  EXPECT_EQ(scenario::resolved_json(back), recorded);
  EXPECT_FALSE(scenario::scenario_difference(recorded, s, "the file"));
}

TEST(ObstacleKeys, NoneRecordsAsBeforeTheKey) {
  const nlohmann::json recorded = scenario::resolved_json(ScenarioSpec{});
  EXPECT_FALSE(recorded["flume"].contains("obstacles"));
  EXPECT_NE(scenario::defaults_toml().find("\nobstacles = []  # solids"), std::string::npos);
  EXPECT_NE(scenario::defaults_toml().find("#   size = []  # m, the box's edges"),
            std::string::npos);
}

TEST(ObstacleKeys, AnUnknownEntryKeyIsNamedWithItsEntry) {
  try {
    parse("[[flume.obstacles]]\nname = \"a\"\nsise = [1, 1, 1]\n");
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("flume.obstacles[0].sise"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("size"), std::string::npos) << e.what();
  }
}

TEST(ObstacleRotation, TurnsAboutXThenYThenZ) {
  // [90, 0, 90]: x turns y into z, then z turns x into y: R e_y = Rz Rx e_y = Rz e_z = e_z.
  const Mat3 r = obstacle_rotation({90, 0, 90});
  EXPECT_NEAR((r * Vec3::UnitY() - Vec3::UnitZ()).norm(), 0, 1e-12);
  EXPECT_NEAR((r * Vec3::UnitX() - Vec3::UnitY()).norm(), 0, 1e-12);
  EXPECT_NEAR((r * Vec3::UnitZ() - Vec3::UnitX()).norm(), 0, 1e-12);
}

TEST(PlacedObstacle, ABoxStandsWhereStated) {
  const ScenarioSpec s = parse(two_obstacles, (data / "case.toml").string());
  const std::vector<PlacedObstacle> placed = place_obstacles(s);
  ASSERT_EQ(placed.size(), 2u);
  const PlacedObstacle& box = placed[0];
  ASSERT_EQ(box.walls.size(), 1u);
  const Wall& w = box.walls[0];
  EXPECT_EQ(w.type, WallType::box);
  // turned 90 degrees about z: its x edge (0.1 m) lies along y, its y edge (0.2 m) along -x.
  EXPECT_NEAR((w.axes[0] - Vec3::UnitY()).norm(), 0, 1e-12);
  EXPECT_NEAR((w.axes[1] + Vec3::UnitX()).norm(), 0, 1e-12);
  EXPECT_NEAR((w.half_extent - Vec3(0.05, 0.1, 0.025)).norm(), 0, 1e-15);
  EXPECT_NEAR((box.lower - Vec3(0.9, 0.1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((box.upper - Vec3(1.1, 0.2, 0.05)).norm(), 0, 1e-12);
  EXPECT_EQ(box.centre, Vec3(1.0, 0.15, 0.025));
  // a corner: centre + R (size / 2) = (1, 0.15, 0.025) + (-0.1, 0.05, 0.025).
  const Vec3 corner = w.centre + w.axes[0] * 0.05 + w.axes[1] * 0.1 + w.axes[2] * 0.025;
  EXPECT_NEAR((corner - Vec3(0.9, 0.2, 0.05)).norm(), 0, 1e-12);
  EXPECT_EQ(w.material.friction_deg, 30);  // its own
}

TEST(PlacedObstacle, AMeshsVerticesAreScaledTurnedAndOffset) {
  const ScenarioSpec s = parse(two_obstacles, (data / "case.toml").string());
  const PlacedObstacle cube = place_obstacles(s)[1];
  ASSERT_EQ(cube.walls.size(), 12u);
  for (const Wall& w : cube.walls) {
    EXPECT_EQ(w.type, WallType::triangle);
    EXPECT_EQ(w.material.friction_deg, sections(s).walls.barrier.friction_deg);  // the barrier's
  }
  // the file's first facet (0,0,0) (0,1,1) (0,1,0): v -> Rz(90) (0.02 v) + (1.5, 0.1, 0), where
  // Rz(90) (x, y, z) = (-y, x, z).
  const Wall& first = cube.walls[0];
  EXPECT_NEAR((first.vertex[0] - Vec3(1.5, 0.1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((first.vertex[1] - Vec3(1.48, 0.1, 0.02)).norm(), 0, 1e-12);
  EXPECT_NEAR((first.vertex[2] - Vec3(1.48, 0.1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((cube.lower - Vec3(1.48, 0.1, 0)).norm(), 0, 1e-12);
  EXPECT_NEAR((cube.upper - Vec3(1.5, 0.12, 0.02)).norm(), 0, 1e-12);
  EXPECT_NEAR((cube.centre - Vec3(1.49, 0.11, 0.01)).norm(), 0, 1e-12);
}

TEST(PlacedObstacle, WallsFollowTheBarriersAndSensorsSpanThem) {
  const ScenarioSpec s = parse(two_obstacles, (data / "case.toml").string());
  const std::vector<Wall> walls = flow_walls(s);
  ASSERT_EQ(walls.size(), 5u + 1 + 12);
  EXPECT_EQ(walls[first_barrier].name, "block");
  EXPECT_EQ(settling_walls(s, 0.2).back().name, "gate");  // the gate still last
  const std::vector<Sensor> sensors = obstacle_sensors(place_obstacles(s), first_barrier);
  ASSERT_EQ(sensors.size(), 6u);
  EXPECT_EQ(sensors[3].walls.front(), first_barrier + 1u);
  EXPECT_EQ(sensors[5].walls.back(), first_barrier + 12u);
  EXPECT_EQ(sensors[4].moment_axis, Vec3::UnitY());
  EXPECT_NEAR((sensors[4].moment_point - Vec3(1.49, 0.11, 0.01)).norm(), 0, 1e-12);
}

TEST(OpenEdges, AClosedMeshHasNoneAndOneLessFacetOpensThree) {
  scenario::TriangleMesh mesh = scenario::read_stl(data / "unit_cube.stl");
  EXPECT_EQ(open_edges(mesh), 0u);
  mesh.triangles.pop_back();
  EXPECT_EQ(open_edges(mesh), 3u);
}

// three grains at rest on the top face of a box turned about z: its sensors read their weight
// as the normal force and the moment of their weights about its centre.
TEST(ObstacleSensor, GrainsRestingOnABoxTopWeighOnIt) {
  ObstacleSpec o;
  o.name = "block";
  o.centre = {0.5, 0.15, 0.01};
  o.size = {0.1, 0.08, 0.02};
  o.rotation_deg = {0, 0, 30};
  const PlacedObstacle p = place_obstacle(o, {1e9, 21}, 1);
  Model model = testing::test_model(0.3);
  model.gravity = Vec3(0, 0, -9.81);
  World world(model);
  world.set_walls(p.walls, obstacle_sensors({p}, 0));
  const double d = 0.01;
  const std::vector<Vec3> at = {{0.49, 0.14, 0}, {0.52, 0.16, 0}, {0.47, 0.17, 0}};
  for (const Vec3& x : at) {
    BodyPose pose;
    pose.position = Vec3(x.x(), x.y(), 0.02 + d / 2 + 1e-6);
    world.add_body(testing::sphere_shape, d, pose);
  }
  world.set_time_step(4e-6);
  world.set_numerical_damping(0.3);
  for (int i = 0; i < 6000; ++i) world.step();  // 24 ms: some 100 contact times
  world.sensors().reset();
  for (int i = 0; i < 1000; ++i) world.step();
  const SensorSums& sums = world.sensors();
  double weight = 0;
  Vec3 moment = Vec3::Zero();  // N m: of the weights, about the box's centre, through the face
  for (Index i = 0; i < 3; ++i) {
    const double w = world.state().bodies.mass[i] * 9.81;
    const Vec3 contact(world.state().bodies.position[i].x(), world.state().bodies.position[i].y(),
                       0.02);
    weight += w;
    moment += (contact - p.centre).cross(Vec3(0, 0, -w));
  }
  const double steps = static_cast<double>(sums.steps);
  const Vec3 force = sums.reading[0].force / steps;
  EXPECT_NEAR(-force.z(), weight, 0.01 * weight);
  EXPECT_NEAR(force.head<2>().norm(), 0, 1e-3 * weight);
  for (int a = 0; a < 3; ++a)
    EXPECT_NEAR(sums.reading[a].moment / steps, moment[a], 0.01 * moment.norm()) << a;
  EXPECT_GT(moment.norm(), 0.01 * weight * 0.01);  // off-centre enough to mean something
}

// the rules refuse, naming the entry's key: the words of the refusal ("" when accepted).
std::string refused_key(const std::string& text) {
  try {
    parse(text, (data / "case.toml").string());
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key.rfind("flume.obstacles", 0), 0u) << e.key;
    return e.what();
  }
  return "";
}

TEST(ObstacleRules, RefuseWhatCannotBePlaced) {
  const std::string box = "[[flume.obstacles]]\nname = \"b\"\ntype = \"box\"\n";
  EXPECT_NE(refused_key(box + "centre = [1, 0.15, 0.02]\nsize = [0.1, 0.1]\n")
                .find("flume.obstacles[0].size"),
            std::string::npos);
  EXPECT_NE(refused_key(box + "centre = [1, 0.15, 0.02]\nsize = [0.1, 0, 0.1]\n")
                .find("flume.obstacles[0].size"),
            std::string::npos);
  EXPECT_NE(refused_key("[[flume.obstacles]]\nname = \"b\"\ntype = \"cone\"\n")
                .find("flume.obstacles[0].type"),
            std::string::npos);
  // beyond the far side (y up to 0.32 > 0.30), below the base, past the end.
  for (const char* centre : {"[1, 0.27, 0.02]", "[1, 0.15, 0.01]", "[2.15, 0.15, 0.02]"})
    EXPECT_NE(refused_key(box + "centre = " + centre + "\nsize = [0.1, 0.1, 0.04]\n")
                  .find("flume.obstacles[0].centre: obstacle"),
              std::string::npos)
        << centre;
  // in the sample box (gate at 0.44 m, 0.15 m high).
  const std::string in_sample =
      refused_key(box + "centre = [0.43, 0.15, 0.02]\nsize = [0.1, 0.1, 0.04]\n");
  EXPECT_NE(in_sample.find("overlaps the sample box"), std::string::npos) << in_sample;
  // clear of it: accepted.
  EXPECT_EQ(refused_key(box + "centre = [0.50, 0.15, 0.02]\nsize = [0.1, 0.1, 0.04]\n"), "");
  const std::string stl = "[[flume.obstacles]]\nname = \"m\"\ntype = \"stl\"\nscale = 0.02\n";
  EXPECT_NE(refused_key(stl + "file = \"missing.stl\"\noffset = [1, 0.1, 0]\n")
                .find("flume.obstacles[0].file"),
            std::string::npos);
  EXPECT_NE(refused_key("[[flume.obstacles]]\nname = \"m\"\ntype = \"stl\"\nscale = 0\n")
                .find("flume.obstacles[0].scale"),
            std::string::npos);
  EXPECT_EQ(refused_key(stl + "file = \"unit_cube.stl\"\noffset = [1, 0.1, 0]\n"), "");
}

TEST(ObstacleRules, RefuseAnOpenMesh) {
  // the cube less its last facet, beside the test's own scenario.
  const fs::path folder = fs::temp_directory_path() / "talus-obstacles-open";
  fs::create_directories(folder);
  std::ifstream in(data / "unit_cube.stl");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t last = text.rfind("  facet normal");
  text = text.substr(0, last) + "endsolid unit_cube\n";
  std::ofstream(folder / "open.stl") << text;
  try {
    parse(
        "[[flume.obstacles]]\nname = \"m\"\ntype = \"stl\"\nfile = \"open.stl\"\nscale = 0.02\n"
        "offset = [1, 0.1, 0]\n",
        (folder / "case.toml").string());
    FAIL();
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key, "flume.obstacles");
    EXPECT_NE(std::string(e.what()).find("flume.obstacles[0].file = "), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("not closed (3 edges"), std::string::npos) << e.what();
  }
  fs::remove_all(folder);
}

}  // namespace
}  // namespace talus::flume
