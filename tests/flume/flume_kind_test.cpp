// a reduced flume run end to end: the files it writes, and the wall impulse recorded in
// wall_forces.csv against the grains' x-momentum balance, which catches sampling, binning and
// time-stamp errors.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "flume/spec.h"
#include "kinds/kinds.h"
#include "runner/output_files.h"
#include "runner/run_driver.h"
#include "scenario/key_rules.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace talus::flume {
namespace {

using kinds::run_scenario;
using runner::MomentumAccount;
using runner::RunOptions;
using runner::RunResult;

namespace fs = std::filesystem;

// 10 x 4 cm of gravel (346 dyads), 0.4 m of flume, 0.5 s of flow.
scenario::ScenarioSpec reduced_flume() {
  return scenario::parse_scenario(R"(
[flume]
length = 0.4
slope_deg = 40
[sample]
length = 0.10
height = 0.04
[settling]
max_time = 0.3
[run]
flow_time = 0.5
)",
                                  "reduced.toml");
}

std::vector<std::vector<double>> read_csv(const fs::path& file, std::string& header) {
  std::ifstream in(file);
  std::getline(in, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

// one run shared by a suite's tests, in a temporary folder of its own.
template <class Scene>
class SharedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    out_ = fs::temp_directory_path() / Scene::folder;
    fs::remove_all(out_);
    RunOptions options;
    options.out = out_;
    result_ = new RunResult(run_scenario(Scene::spec(), options));
  }
  static void TearDownTestSuite() {
    delete result_;
    fs::remove_all(out_);
  }
  static inline fs::path out_;
  static inline RunResult* result_ = nullptr;
};

struct Plain {
  static constexpr const char* folder = "talus-reduced-flume";
  static scenario::ScenarioSpec spec() { return reduced_flume(); }
};
using ReducedFlume = SharedRun<Plain>;

TEST_F(ReducedFlume, WritesTheResultFiles) {
  for (const char* name : {"wall_forces.csv", "energy.csv", "run.json", "timing.json"}) {
    EXPECT_TRUE(fs::exists(out_ / name)) << name;
    EXPECT_FALSE(fs::exists(out_ / (std::string(name) + ".part"))) << name;
  }
  std::string header;
  const auto rows = read_csv(out_ / "wall_forces.csv", header);
  EXPECT_EQ(header, "t,F1,F2,F3,F4,F5,F6,F_total,M");
  ASSERT_EQ(rows.size(), 500u);
  EXPECT_DOUBLE_EQ(rows.front()[0], 0.001);  // the end of the first interval
  EXPECT_DOUBLE_EQ(rows.back()[0], 0.5);
  std::ifstream run_file(out_ / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  EXPECT_EQ(run["test"], "L10-H4-a40");
  EXPECT_EQ(run["grains"], 346);
  EXPECT_EQ(run["spheres"], 692);
  EXPECT_GT(run["settled_surface"]["max_m"].get<double>(), 0.02);
}

// the grains as the gate opened, in plain text: their masses add up to the sample's, their
// members sit at their offsets, all of them behind the gate.
TEST_F(ReducedFlume, WritesTheSettledSample) {
  std::string header;
  const auto grains = read_csv(out_ / "settled_grains.csv", header);
  EXPECT_EQ(header.substr(0, 32), "id,diameter_m,mass_kg,inertia_1_");
  ASSERT_EQ(grains.size(), 346u);
  std::ifstream run_file(out_ / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  double mass = 0;
  for (size_t i = 0; i < grains.size(); ++i) {
    EXPECT_EQ(grains[i][0], static_cast<double>(i));  // id order
    EXPECT_GE(grains[i][1], 0.01);
    EXPECT_LE(grains[i][1], 0.02);
    EXPECT_LT(grains[i][6], 0.10);  // x behind the gate
    EXPECT_NEAR(std::hypot(std::hypot(grains[i][9], grains[i][10]),
                           std::hypot(grains[i][11], grains[i][12])),
                1, 1e-12);
    mass += grains[i][2];
  }
  EXPECT_NEAR(mass, run["sample_mass_kg"].get<double>(), 1e-12 * mass);
  const auto spheres = read_csv(out_ / "settled_spheres.csv", header);
  EXPECT_EQ(header, "id,grain,radius_m,x_m,y_m,z_m");
  ASSERT_EQ(spheres.size(), 692u);
  for (const auto& sphere : spheres) {  // each member within its grain's diameter of its centre
    const auto& g = grains.at(static_cast<size_t>(sphere[1]));
    const double d = std::hypot(sphere[3] - g[6], sphere[4] - g[7], sphere[5] - g[8]);
    EXPECT_LT(d + sphere[2], g[1]);
  }
}

// sample.packing: a flow started from the settled sample a run wrote holds the same grains, as
// they lay and moved (its own settled file is the packing: the same numbers, but for the
// orientations, normalised again as the bodies are added: a few ulps), and sets off as the
// first run's flow did (its tangential springs start at zero, so not to the byte).
TEST_F(ReducedFlume, AFlowStartsFromThePackingItWrote) {
  scenario::ScenarioSpec spec = reduced_flume();
  sections(spec).sample.packing = (out_ / "settled_grains.csv").string();
  spec.run.flow_time = 0.05;
  const fs::path out = fs::temp_directory_path() / "talus-reduced-flume-packing";
  fs::remove_all(out);
  RunOptions options;
  options.out = out;
  run_scenario(spec, options);
  std::string header;
  for (const char* file : {"settled_grains.csv", "settled_spheres.csv"}) {
    const auto given = read_csv(out_ / file, header);
    const auto written = read_csv(out / file, header);
    ASSERT_EQ(written.size(), given.size()) << file;
    const bool grains = std::string(file) == "settled_grains.csv";
    for (size_t i = 0; i < given.size(); ++i) {
      for (size_t c = 0; c < given[i].size(); ++c) {
        const bool rotated = grains ? (c >= 9 && c <= 12) : c >= 3;  // q; member positions, m
        if (rotated)
          EXPECT_NEAR(written[i][c], given[i][c], 1e-14) << file << " row " << i << " col " << c;
        else
          EXPECT_EQ(written[i][c], given[i][c]) << file << " row " << i << " col " << c;
      }
    }
  }
  std::ifstream first_file(out_ / "run.json"), again_file(out / "run.json");
  const nlohmann::json first = nlohmann::json::parse(first_file),
                       again = nlohmann::json::parse(again_file);
  EXPECT_EQ(again["grains"], first["grains"]);
  EXPECT_EQ(again["sample_mass_kg"], first["sample_mass_kg"]);
  EXPECT_EQ(again["dt_s"], first["dt_s"]);
  EXPECT_EQ(again["settling"]["time_s"], 0.0);
  const auto e_first = read_csv(out_ / "energy.csv", header);
  const auto e_again = read_csv(out / "energy.csv", header);
  ASSERT_EQ(e_again.size(), 50u);
  for (size_t row : {9u, 49u})  // 10 and 50 ms into the flow: the same slump within 2 %
    EXPECT_NEAR(e_again[row][1], e_first[row][1], 0.02 * e_first[row][1]) << row;
  fs::remove_all(out);
}

TEST_F(ReducedFlume, APackingReadUnderAnotherGrainModelIsRefused) {
  scenario::ScenarioSpec spec = reduced_flume();
  sections(spec).sample.packing = (out_ / "settled_grains.csv").string();
  spec.grain.unit_weight = 25000;  // N/m^3, not the 26,500 it was made with
  RunOptions options;
  options.out = fs::temp_directory_path() / "talus-reduced-flume-packing-refused";
  try {
    run_scenario(spec, options);
    FAIL() << "a packing of other grains was read";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.key, "sample.packing");
    EXPECT_NE(std::string(e.what()).find("grain.unit_weight = 25000"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(options.out));  // refused before anything was written
  spec = reduced_flume();
  sections(spec).sample.packing = (out_ / "no-such-file.csv").string();
  EXPECT_THROW(run_scenario(spec, options), scenario::ScenarioError);
  EXPECT_FALSE(fs::exists(options.out));
}

TEST_F(ReducedFlume, RecordedSegmentImpulseMatchesTheMomentumBalance) {
  std::string header;
  const auto rows = read_csv(out_ / "wall_forces.csv", header);
  const double width = 0.30, interval = 0.001;
  double segment_impulse = 0;  // N s: W * integral of sum F_i dt
  for (const auto& r : rows) {
    double sum = 0;
    for (int i = 1; i <= 6; ++i) sum += r[i];
    EXPECT_NEAR(sum, r[7], 1e-6 * std::max(1.0, std::abs(r[7])));  // F_total = sum F_i
    segment_impulse += width * sum * interval;
  }
  // the end wall's push on the grains is minus what the segments record; everything else:
  // d(sum m v_x) = gravity + base + sides + back + end.
  const MomentumAccount& m = result_->momentum;
  double others = m.gravity_impulse;
  for (size_t w = 0; w < m.wall_impulse.size(); ++w)
    if (m.wall_names[w] != "end") others += m.wall_impulse[w];
  const double balance = others - (m.momentum_end - m.momentum_start);
  EXPECT_GT(segment_impulse, 0.5);  // the flow did reach the wall: a real load
  std::printf("segment impulse %.6f N s, momentum balance %.6f N s (%+.3f %%)\n", segment_impulse,
              balance, 100 * (balance / segment_impulse - 1));
  EXPECT_NEAR(segment_impulse, balance, 0.01 * segment_impulse);
}

TEST_F(ReducedFlume, BottomSegmentIsLoadedFirst) {
  std::string header;
  const auto rows = read_csv(out_ / "wall_forces.csv", header);
  auto first_load = [&](int segment) {
    for (const auto& r : rows)
      if (r[segment] > 1.0) return r[0];
    return 1e9;
  };
  EXPECT_LT(first_load(1), 1e9);
  EXPECT_LT(first_load(1), first_load(2));
}

// the reduced flume with a 2 cm wall at x = 0.25 m, 12 cm below the gate.
struct WithBarrier {
  static constexpr const char* folder = "talus-reduced-flume-barrier";
  static scenario::ScenarioSpec spec() {
    scenario::ScenarioSpec spec = reduced_flume();
    sections(spec).flume.barriers.x = {0.25};
    sections(spec).flume.barriers.height = {0.02};
    scenario::validate(spec, "barrier test");
    return spec;
  }
};
using ReducedFlumeWithBarrier = SharedRun<WithBarrier>;

double impulse_of(const std::vector<std::vector<double>>& rows, size_t total_column) {
  double sum = 0;  // N s: W * integral of F_total dt
  for (const auto& r : rows) sum += 0.30 * r[total_column] * 0.001;
  return sum;
}

TEST_F(ReducedFlumeWithBarrier, RecordsTheBarrierAndTheMassPastIt) {
  std::string header;
  const auto barrier = read_csv(out_ / "wall_forces_barrier1.csv", header);
  EXPECT_EQ(header, "t,F1,F_total,M");  // a 2 cm face: one segment, shorter than 5 cm
  ASSERT_EQ(barrier.size(), 500u);
  const auto overflow = read_csv(out_ / "overflow.csv", header);
  EXPECT_EQ(header, "t,barrier1,end");
  ASSERT_EQ(overflow.size(), 500u);
  std::ifstream run_file(out_ / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  const double sample = run["sample_mass_kg"];
  EXPECT_EQ(run["barriers"].size(), 2u);
  EXPECT_EQ(run["barriers"][0]["name"], "barrier1");
  EXPECT_EQ(run["barriers"][1]["file"], "wall_forces.csv");
  EXPECT_DOUBLE_EQ(overflow.front()[1], 0.0);  // the sample starts behind it
  // a 2 cm wall holds back part of a 4 cm deep flow: some of the sample passes, not all.
  EXPECT_GT(overflow.back()[1], 0.02 * sample);
  EXPECT_LT(overflow.back()[1], 0.98 * sample);
  EXPECT_DOUBLE_EQ(overflow.back()[2], 0.0);  // nothing leaves over the end wall
  // M = F1 h1 with h1 the centroid of the one 2 cm segment.
  for (const auto& r : barrier) EXPECT_NEAR(r[3], r[1] * 0.01, 1e-9 * std::max(1.0, r[1]));
}

TEST_F(ReducedFlumeWithBarrier, BarrierAndEndWallRecordsMatchTheMomentumBalance) {
  std::string header;
  const double barrier = impulse_of(read_csv(out_ / "wall_forces_barrier1.csv", header), 2);
  const double end = impulse_of(read_csv(out_ / "wall_forces.csv", header), 7);
  // both measured walls push along -x on the grains: d(sum m v_x) = gravity + the others - both.
  const MomentumAccount& m = result_->momentum;
  double others = m.gravity_impulse;
  for (size_t w = 0; w < m.wall_impulse.size(); ++w)
    if (m.wall_names[w] != "end" && m.wall_names[w] != "barrier1") others += m.wall_impulse[w];
  const double balance = others - (m.momentum_end - m.momentum_start);
  EXPECT_GT(barrier, 0.2);  // a real load on the barrier
  std::printf("barrier impulse %.6f N s, end wall %.6f N s, balance %.6f N s\n", barrier, end,
              balance);
  EXPECT_NEAR(barrier + end, balance, 0.01 * (barrier + end));
}

// a box on the base in the flow's path, 5 cm short of the end wall.
struct WithObstacle {
  static constexpr const char* folder = "talus-reduced-flume-obstacle";
  static scenario::ScenarioSpec spec() {
    scenario::ScenarioSpec spec = reduced_flume();
    ObstacleSpec o;
    o.name = "block";
    o.centre = {0.30, 0.15, 0.01};
    o.size = {0.04, 0.10, 0.02};
    sections(spec).flume.obstacles = {o};
    scenario::validate(spec, "obstacle test");
    return spec;
  }
};
using ReducedFlumeWithObstacle = SharedRun<WithObstacle>;

TEST_F(ReducedFlumeWithObstacle, RecordsTheObstaclesForceAndItMatchesTheMomentumBalance) {
  std::string header;
  const auto rows = read_csv(out_ / "obstacles.csv", header);
  EXPECT_EQ(header, "t,block_Fx,block_Fy,block_Fz,block_Mx,block_My,block_Mz");
  ASSERT_EQ(rows.size(), 500u);
  double impulse = 0, peak = 0;  // N s along x, N
  for (const auto& r : rows) {
    impulse += r[1] * 0.001;
    peak = std::max(peak, std::hypot(r[1], r[2], r[3]));
  }
  EXPECT_GT(peak, 0.5);  // the flow loads it: newtons, not rounding
  std::ifstream run_file(out_ / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  ASSERT_EQ(run["obstacles"].size(), 1u);
  EXPECT_EQ(run["obstacles"][0]["file"], "obstacles.csv");
  EXPECT_EQ(run["obstacles"][0]["moment_point_m"], (std::vector<double>{0.30, 0.15, 0.01}));
  // the obstacle's impulse and the end wall's make up the grains' loss of momentum.
  const double end = impulse_of(read_csv(out_ / "wall_forces.csv", header), 7);
  const MomentumAccount& m = result_->momentum;
  double others = m.gravity_impulse;
  for (size_t w = 0; w < m.wall_impulse.size(); ++w)
    if (m.wall_names[w] != "end" && m.wall_names[w] != "block") others += m.wall_impulse[w];
  const double balance = others - (m.momentum_end - m.momentum_start);
  std::printf("obstacle impulse %.6f N s, end wall %.6f N s, balance %.6f N s\n", impulse, end,
              balance);
  EXPECT_GT(impulse, 0.05);
  EXPECT_NEAR(impulse + end, balance, 0.01 * (impulse + end));
}

}  // namespace
}  // namespace talus::flume
