// the run driver with a kind of the test's own: a sphere dropped onto a floor, in two phases
// (falling until it touches, then at rest). the driver ends a phase when its kind says so, moves
// to the next, and writes the kind's records, run.json and timing.json.
#include "runner/run_driver.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/scene.h"
#include "runner/output_files.h"
#include "runner/scenario_kind.h"

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

constexpr double diameter = 0.02, drop_height = 0.3;  // m, of the sphere's centre
constexpr double dt = 5e-6, interval = 0.001;         // s

// the intervals of the fall: from drop_height the sphere's bottom reaches the floor at
// sqrt(2 (h - r) / g).
long long falling_intervals() {
  const double touch = std::sqrt(2 * (drop_height - diameter / 2) / 9.81);
  return static_cast<long long>(std::ceil(touch / interval));
}

// the rows of a csv file below its header.
long long data_rows(const fs::path& file) {
  std::ifstream rows(file);
  std::string line;
  long long count = -1;
  while (std::getline(rows, line)) ++count;
  return count;
}

class DropKind : public ScenarioKind {
 public:
  Model model() const override {
    Model m = testing::test_model(0.1);
    m.gravity = Vec3(0, 0, -9.81);
    return m;
  }
  std::string test_name() const override { return "drop"; }
  std::vector<Phase> phases() const override {
    return {{"fall", 1000, false}, {"rest", 500, true}};
  }
  nlohmann::json build(World& world, std::ostream*) override {
    BodyPose pose;
    pose.position = Vec3(0, 0, drop_height);
    world.add_body(testing::sphere_shape, diameter, pose);
    return {{"grains", 1}, {"spheres", 1}, {"dt_s", dt}, {"steps_per_interval", 200}};
  }
  std::vector<std::pair<std::string, std::string>> part_files() const override {
    return {{"height.csv", "t,z"}};
  }
  void configure(World& world, const Phase& phase) override {
    const Wall floor = testing::floor_wall();
    world.set_walls({floor}, {rectangle_sensor("floor", 0, floor, 0, 0)});
    world.set_numerical_damping(phase.name == "rest" ? 0.3 : 0.0);
  }
  bool record(World& world, const Phase& phase, long long k,
              std::vector<std::unique_ptr<PartFile>>& parts) override {
    const double z = world.state().bodies.position[0].z();
    parts[0]->stream() << phase.name << k * interval << "," << z << "\n";
    // the floor's sensor saw a load in this interval: the first touch (a bounce lasts less
    // than an interval, so the height at its end need not show it).
    const bool touched = world.sensors().reading[0].force.z() != 0;
    world.sensors().reset();
    if (phase.name == "fall" && touched) {
      touched_at_ = k;
      return true;
    }
    return false;
  }
  Files end_phase(World&, const Phase& phase) override {
    ended_.push_back(phase.name);
    return {};
  }
  WallPatchLoads frame_loads(const World&) const override { return {}; }
  nlohmann::json progress_json() const override { return {{"touched_at", touched_at_}}; }
  void restore_progress(const nlohmann::json& p) override { touched_at_ = p.at("touched_at"); }
  void finish(const World& world, nlohmann::json& run, RunResult&) override {
    // resting on the floor, the overlap is m g / k_n, springs in series (E_wall d, E d).
    const double k_sphere = world.model().grain.young_modulus * diameter;
    const double k_floor = testing::floor_wall().material.young_modulus * diameter;
    const double k_n = k_sphere * k_floor / (k_sphere + k_floor);
    run["drop"] = {{"touched_at", touched_at_},
                   {"phases_ended", ended_},
                   {"final_z_m", world.state().bodies.position[0].z()},
                   {"static_overlap_m", world.state().bodies.mass[0] * 9.81 / k_n}};
  }

 private:
  long long touched_at_ = 0;
  std::vector<std::string> ended_;
};

TEST(RunDriver, EndsAPhaseWhenItsKindSaysAndRunsTheNext) {
  const fs::path out = fs::temp_directory_path() / "talus-run-driver-test";
  fs::remove_all(out);
  RunOptions options;
  options.out = out;
  options.threads = 1;
  run_kind(std::make_unique<DropKind>(), scenario::ScenarioSpec{}, options);
  std::ifstream run_file(out / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  const long long expected = falling_intervals();
  EXPECT_EQ(run["drop"]["touched_at"].get<long long>(), expected);
  EXPECT_EQ(run["drop"]["phases_ended"], nlohmann::json({"fall", "rest"}));
  // at rest after 0.5 s on the floor, at the static overlap.
  const double overlap = diameter / 2 - run["drop"]["final_z_m"].get<double>();
  const double static_overlap = run["drop"]["static_overlap_m"];
  EXPECT_NEAR(overlap, static_overlap, 0.01 * static_overlap);
  // one row an interval: the fall's, then the rest's 500.
  EXPECT_EQ(data_rows(out / "height.csv"), expected + 500);
  EXPECT_FALSE(fs::exists(out / "height.csv.part"));
  std::ifstream timing_file(out / "timing.json");
  const nlohmann::json timing = nlohmann::json::parse(timing_file);
  EXPECT_TRUE(timing["wall_seconds"].contains("fall"));
  EXPECT_TRUE(timing["wall_seconds"].contains("rest"));
  EXPECT_EQ(timing["steps"].get<long long>(), (expected + 500) * 200);
  fs::remove_all(out);
}

// the on_interval hook: after every interval's records, with the state and the phase; false
// stops the run with a checkpoint (Interrupted, signal 0), from which it resumes to its end.
TEST(RunDriver, CallsTheIntervalHookAndStopsWhenItSaysFalse) {
  const fs::path out = fs::temp_directory_path() / "talus-run-driver-hook-test";
  fs::remove_all(out);
  RunOptions options;
  options.out = out;
  options.threads = 1;
  std::vector<std::pair<std::string, long long>> calls;
  double z_at_call = 0;
  options.on_interval = [&](const IntervalView& v) {
    calls.emplace_back(v.phase.name, v.interval);
    z_at_call = v.world.state().bodies.position[0].z();
    return !(v.phase.name == "rest" && v.interval == 100);
  };
  const long long falling = falling_intervals();
  try {
    run_kind(std::make_unique<DropKind>(), scenario::ScenarioSpec{}, options);
    FAIL() << "the hook's false did not stop the run";
  } catch (const Interrupted& e) {
    EXPECT_EQ(e.signal, 0);
    EXPECT_TRUE(e.checkpointed);
  }
  ASSERT_EQ(calls.size(), static_cast<size_t>(falling + 100));
  EXPECT_EQ(calls[falling - 1], std::make_pair(std::string("fall"), falling));
  EXPECT_EQ(calls.back(), std::make_pair(std::string("rest"), 100LL));
  EXPECT_GT(z_at_call, 0);
  EXPECT_LT(z_at_call, diameter / 2);  // resting on the floor, pressed into it
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out / "run.json"));
  // resumed without a hook: the other 400 intervals, one row each.
  options.on_interval = nullptr;
  const RunResult resumed = resume_run(
      options, [](const scenario::ScenarioSpec&) { return std::make_unique<DropKind>(); });
  EXPECT_NEAR(resumed.resumed_at, (falling + 100) * interval, 1e-9);
  EXPECT_EQ(data_rows(out / "height.csv"), falling + 500);
  fs::remove_all(out);
}

// a stop asked on a phase's last interval comes at the end of the next one: the phase is over
// and the next one begun, so that a resume starts the next phase, not the ended one again.
TEST(RunDriver, AStopOnAPhasesLastIntervalComesAfterTheNextOne) {
  const fs::path out = fs::temp_directory_path() / "talus-run-driver-hook-end-test";
  fs::remove_all(out);
  RunOptions options;
  options.out = out;
  options.threads = 1;
  const long long falling = falling_intervals();
  std::vector<std::pair<std::string, long long>> calls;
  options.on_interval = [&](const IntervalView& v) {
    calls.emplace_back(v.phase.name, v.interval);
    return !(v.phase.name == "fall" && v.interval == falling);  // the fall's last interval
  };
  EXPECT_THROW(run_kind(std::make_unique<DropKind>(), scenario::ScenarioSpec{}, options),
               Interrupted);
  ASSERT_EQ(calls.size(), static_cast<size_t>(falling + 1));
  EXPECT_EQ(calls.back(), std::make_pair(std::string("rest"), 1LL));
  options.on_interval = nullptr;
  resume_run(options, [](const scenario::ScenarioSpec&) { return std::make_unique<DropKind>(); });
  std::ifstream run_file(out / "run.json");
  const nlohmann::json run = nlohmann::json::parse(run_file);
  EXPECT_EQ(run["drop"]["phases_ended"], nlohmann::json({"rest"}));  // the resumed process's
  EXPECT_EQ(run["drop"]["touched_at"].get<long long>(), falling);
  fs::remove_all(out);
}

}  // namespace
}  // namespace talus::runner
