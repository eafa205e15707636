// paraview output read back by vtk's own reader (python3-vtk9): counts, fields and values
// against the run's other outputs.
#include "runner/vtk_output.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/small_flume.h"

namespace {

namespace fs = std::filesystem;

std::string output_of(const std::string& command) {
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  std::string out;
  std::array<char, 4096> buffer;
  while (size_t n = fread(buffer.data(), 1, buffer.size(), pipe)) out.append(buffer.data(), n);
  EXPECT_EQ(pclose(pipe), 0) << command << "\n" << out;
  return out;
}

nlohmann::json read_vtu(const fs::path& file) {
  const char* python = std::getenv("TALUS_PYTHON");
  const std::string interpreter = python ? python : "/usr/bin/python3";
  return nlohmann::json::parse(
      output_of(interpreter + " " + TALUS_TEST_DIR "/read_vtu.py " + file.string()));
}

TEST(VtkOutput, FramesReadBackWithVtkMatchTheRun) {
  const fs::path work = fs::temp_directory_path() / "talus-vtk";
  fs::remove_all(work);
  fs::create_directories(work);
  std::ofstream(work / "small.toml") << talus::testing::small_flume_toml();
  output_of(std::string(TALUS_BINARY) + " run " + (work / "small.toml").string() + " --out " +
            (work / "out").string() + " --threads 1 --vtk-every 0.05");
  const fs::path out = work / "out";
  std::ifstream run_file(out / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  // t = 0, 0.05, 0.1: three frames in each series.
  for (const char* series : {"particles.pvd", "walls.pvd"}) {
    std::ifstream pvd(out / series);
    std::stringstream text;
    text << pvd.rdbuf();
    EXPECT_NE(text.str().find("timestep=\"0.1\""), std::string::npos) << series;
  }
  const nlohmann::json particles = read_vtu(out / "vtk" / "particles_000002.vtu");
  EXPECT_EQ(particles["points"], run["spheres"]);
  EXPECT_EQ(particles["cells"], run["spheres"]);
  const auto& body = particles["point"]["body_id"]["values"];
  EXPECT_EQ(body.front(), 0);
  EXPECT_EQ(body.back().get<int>(), run["grains"].get<int>() - 1);
  const double member_per_diameter = std::cbrt(2.0 / 27.0);  // a dyad's R / D
  for (double r : particles["point"]["radius"]["values"]) {
    ASSERT_GE(r, member_per_diameter * 0.010 * (1 - 1e-12));
    ASSERT_LE(r, member_per_diameter * 0.020);
  }
  EXPECT_EQ(particles["point"]["velocity"]["components"], 3);
  EXPECT_EQ(particles["point"]["angular_velocity"]["components"], 3);
  EXPECT_EQ(particles["point"]["orientation"]["components"], 4);
  // the grains lie in the flume.
  const auto& bounds = particles["bounds"];
  EXPECT_GE(bounds[0].get<double>(), 0.0);
  EXPECT_LE(bounds[1].get<double>(), 0.12);
  EXPECT_GE(bounds[4].get<double>(), 0.0);
  // the end wall's segments carry the forces of wall_forces.csv's row at t = 0.1 s.
  const nlohmann::json walls = read_vtu(out / "vtk" / "walls_000002.vtu");
  std::ifstream forces(out / "wall_forces.csv");
  std::string line, last;
  while (std::getline(forces, line)) last = line;
  std::vector<double> row;
  std::stringstream cells(last);
  for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
  ASSERT_DOUBLE_EQ(row[0], 0.1);
  const auto& segment = walls["cell"]["segment"]["values"];
  const auto& load = walls["cell"]["force_per_width"]["values"];
  int matched = 0;
  for (size_t c = 0; c < segment.size(); ++c) {
    const int id = segment[c];
    if (id >= 1) {
      EXPECT_NEAR(load[c].get<double>(), row[id], 1e-6 * std::max(1.0, std::abs(row[id])));
      ++matched;
    }
  }
  EXPECT_EQ(matched, 6);
  EXPECT_GT(row[7], 1.0);                // a loaded wall: the comparison is not of zeros
  EXPECT_EQ(walls["cells"], 4 + 6 + 1);  // base, two sides, back; the end as 6 segments + the rest
  fs::remove_all(work);
}

}  // namespace

// a box as six quads and a mesh facet as a triangle, read back by vtk: counts and bounds.
TEST(VtkOutput, BoxesAndTrianglesAreDrawn) {
  const fs::path work = fs::temp_directory_path() / "talus-vtk-shapes";
  fs::create_directories(work);
  talus::State state;
  const talus::WallMaterial m{1e9, 21};
  state.walls = {talus::box_wall("box", talus::Vec3(0, 0, 0), talus::Vec3(0.5, 0.25, 0.125), m),
                 talus::triangle_wall("t", talus::Vec3(1, 0, 0), talus::Vec3(2, 0, 0),
                                      talus::Vec3(1, 1, 0.5), 1, m)};
  talus::runner::write_walls_vtu(work / "walls.vtu", state, {{}, {}, {3.0, 4.0}});
  const nlohmann::json walls = read_vtu(work / "walls.vtu");
  EXPECT_EQ(walls["cells"], 6 + 1);
  EXPECT_EQ(walls["points"], 6 * 4 + 3);
  const std::vector<double> bounds = walls["bounds"];
  EXPECT_EQ(bounds, (std::vector<double>{0, 2, 0, 1, 0, 0.5}));
  const std::vector<double> load = walls["cell"]["force_per_width"]["values"];
  EXPECT_EQ(load, (std::vector<double>{3, 3, 3, 3, 3, 3, 4}));
}

// a net's wires as lines: two between bodies, one to an anchor, one broken; read back by vtk,
// their ends where the bodies and the anchor are and their tension as the link stage left it.
TEST(VtkOutput, WiresAreDrawnAsLinesWithTheirTension) {
  const fs::path work = fs::temp_directory_path() / "talus-vtk-wires";
  fs::create_directories(work);
  talus::State state;
  state.bodies.position = {talus::Vec3(0, 0, 0), talus::Vec3(0.1, 0, 0), talus::Vec3(0.1, 0.2, 0)};
  talus::LinkArrays& l = state.links;
  l.a = {0, 1, 2, 0};
  l.b = {1, 2, 0, 2};
  l.to_anchor = {0, 0, 1, 0};
  l.wire = {0, 1, 2, 0};
  l.tension = {10.0, 20.0, 30.0, 0.0};
  l.broken = {0, 0, 0, 1};
  l.anchor_position = {talus::Vec3(0.3, 0.2, 0.5)};
  talus::runner::write_wires_vtu(work / "wires.vtu", state);
  const nlohmann::json wires = read_vtu(work / "wires.vtu");
  EXPECT_EQ(wires["cells"], 4);
  EXPECT_EQ(wires["points"], 8);
  EXPECT_EQ(wires["bounds"], (std::vector<double>{0, 0.3, 0, 0.2, 0, 0.5}));
  EXPECT_EQ(wires["cell"]["tension"]["values"], (std::vector<double>{10, 20, 30, 0}));
  EXPECT_EQ(wires["cell"]["broken"]["values"], (std::vector<int>{0, 0, 0, 1}));
  EXPECT_EQ(wires["cell"]["wire"]["values"], (std::vector<int>{0, 1, 2, 0}));
}
