#include "scenario/scenario_file.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "flume/geometry.h"
#include "flume/test_name.h"

namespace talus::flume {
namespace {

using scenario::defaults_toml;
using scenario::load_scenario;
using scenario::parse_scenario;
using scenario::resolved_json;
using scenario::ScenarioError;
using scenario::ScenarioSpec;

std::string error_key(std::string_view text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(text, "case.toml", overrides);
  } catch (const ScenarioError& e) {
    return e.key;
  }
  return "(no error)";
}

std::string error_message(std::string_view text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scenario(text, "case.toml", overrides);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioFile, PaperTestsResolveToTheirNames) {
  const std::string dir = TALUS_SCENARIO_DIR;
  EXPECT_EQ(test_name(load_scenario(dir + "/L34-H15-a45.toml")), "L34-H15-a45");
  EXPECT_EQ(test_name(load_scenario(dir + "/L44-H15-a40.toml")), "L44-H15-a40");
  EXPECT_EQ(test_name(load_scenario(dir + "/L44-H20-a40.toml")), "L44-H20-a40");
  const ScenarioSpec s = load_scenario(dir + "/L44-H20-a40.toml");
  EXPECT_DOUBLE_EQ(sections(s).sample.height, 0.20);
  EXPECT_DOUBLE_EQ(sections(s).flume.length, 2.19);          // a default
  EXPECT_DOUBLE_EQ(sections(s).walls.end.friction_deg, 21);  // the paper's end wall
}

TEST(ScenarioFile, BarrierScenariosPlaceTheirBarriersAndNameThem) {
  const std::string dir = TALUS_SCENARIO_DIR;
  const ScenarioSpec one = load_scenario(dir + "/L44-H15-a40-barrier.toml");
  EXPECT_EQ(test_name(one), "L44-H15-a40-with-1-barrier");
  const ScenarioSpec two = load_scenario(dir + "/L44-H15-a40-two-barriers.toml");
  EXPECT_EQ(test_name(two), "L44-H15-a40-with-2-barriers");
  const std::vector<Barrier> b = barriers(two);
  ASSERT_EQ(b.size(), 3u);  // the end wall is the last barrier
  EXPECT_EQ(b[0].name, "barrier1");
  EXPECT_EQ(b[2].name, "end");
  EXPECT_EQ(b[2].segments, 6);
  EXPECT_EQ(b[1].segments, 2);
  // the second leans 20 degrees downslope: its top 0.10 / tan(70) m past its foot, 0.10 m up.
  const std::vector<Wall> walls = flow_walls(two);
  const Wall& second = walls[b[1].wall];
  EXPECT_EQ(second.name, "barrier2");
  const Vec3 top = second.origin + second.edge_v;
  EXPECT_NEAR(top.x(), 1.6 + 0.10 / std::tan(70 * std::numbers::pi / 180), 1e-12);
  EXPECT_NEAR(top.z(), 0.10, 1e-12);
  EXPECT_LT(second.normal().x(), 0);  // it faces the flow
  // every barrier has its sensor, on its own wall; the gate comes after them while settling.
  const std::vector<Sensor> sensors = barrier_sensors(two, walls);
  ASSERT_EQ(sensors.size(), 3u);
  EXPECT_EQ(sensors[1].walls.front(), b[1].wall);
  EXPECT_EQ(settling_walls(two, 1.0).back().name, "gate");
}

TEST(ScenarioFile, TheDefaultsAsTalusKeysPrintsThemAreAScenario) {
  // every key at its default, empty lists included, reads back as the default spec.
  const ScenarioSpec s = parse_scenario(defaults_toml(), "keys.toml");
  EXPECT_EQ(resolved_json(s), resolved_json(ScenarioSpec{}));
  EXPECT_TRUE(sections(s).flume.barriers.x.empty());
}

TEST(ScenarioFile, OverridesApplyInOrderAndNameTheTest) {
  const ScenarioSpec s = parse_scenario(
      "[sample]\nlength = 0.44\n", "case.toml",
      {"sample.length=0.14", "flume.slope_deg=45", "contact.damping_mass=member", "run.seed=7"});
  EXPECT_EQ(test_name(s), "L14-H15-a45");
  EXPECT_EQ(s.contact.damping_mass, "member");
  EXPECT_EQ(s.run.seed, 7);
}

TEST(ScenarioFile, UnknownKeysAreErrorsWithTheNearestKey) {
  EXPECT_EQ(error_key("[flume]\nslope = 40\n"), "flume.slope");
  EXPECT_NE(error_message("[flume]\nslope = 40\n").find("flume.slope_deg"), std::string::npos);
  EXPECT_NE(error_message("[flume]\nslope = 40\n").find("case.toml:2:"), std::string::npos);
  EXPECT_EQ(error_key("", {"sample.lenght=0.3"}), "sample.lenght");
  EXPECT_EQ(error_key("[nonsense]\nx = 1\n"), "nonsense");
}

TEST(ScenarioFile, WrongTypesAndRangesNameTheKey) {
  EXPECT_EQ(error_key("[flume]\nslope_deg = \"steep\"\n"), "flume.slope_deg");
  EXPECT_EQ(error_key("[flume]\nslope_deg = 90\n"), "flume.slope_deg");
  EXPECT_EQ(error_key("[contact]\nrestitution = 0\n"), "contact.restitution");
  EXPECT_EQ(error_key("[contact]\nrestitution = 1.5\n"), "contact.restitution");
  EXPECT_EQ(error_key("[contact]\ndamping_mass = \"wall\"\n"), "contact.damping_mass");
  EXPECT_EQ(error_key("[sample]\nlength = -0.1\n"), "sample.length");
  EXPECT_EQ(error_key("[grain]\nd_min = 0.03\n"), "grain.d_min");
  EXPECT_EQ(error_key("[sample]\ngate_position = 3.0\n"), "sample.gate_position");
  EXPECT_EQ(error_key("", {"run.seed=1.5"}), "run.seed");
  EXPECT_NE(error_message("[flume]\nslope_deg = 90\n").find("[0, 90)"), std::string::npos);
}

TEST(ScenarioFile, SyntaxErrorsAndDuplicatesGiveLineAndColumn) {
  EXPECT_NE(error_message("[flume]\nslope_deg = = 4\n").find("case.toml:2:"), std::string::npos);
  EXPECT_NE(error_message("[flume]\nslope_deg = 40\nslope_deg = 41\n").find("case.toml:3:"),
            std::string::npos);
}

TEST(ScenarioFile, GradingTableMustBeAValidCurve) {
  EXPECT_EQ(error_key("[grain.psd]\ndiameters = [0.01, 0.02]\npassing_percent = [0, 50, 100]\n"),
            "grain.psd.diameters");
  EXPECT_EQ(error_key("[grain.psd]\ndiameters = [0.01, 0.02]\npassing_percent = [10, 100]\n"),
            "grain.psd.passing_percent");
  const ScenarioSpec s = parse_scenario(
      "[grain.psd]\nbasis = \"mass\"\ndiameters = [0.01, 0.02]\npassing_percent = [0, 100]\n", "x");
  EXPECT_EQ(s.grain.psd.basis, "mass");
}

}  // namespace
}  // namespace talus::flume
