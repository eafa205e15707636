// interrupted runs resumed from their checkpoint give the uninterrupted run's bytes: a SIGTERM
// at some step (inside a sampling interval too), and kill -9 after a periodic checkpoint. a
// signal is seen within a long interval. bad checkpoints are refused.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "support/file_bytes.h"
#include "support/process.h"
#include "support/small_flume.h"

namespace {

namespace fs = std::filesystem;

const fs::path work = fs::temp_directory_path() / "talus-restart";

using talus::testing::file_bytes;

pid_t start(const std::vector<std::string>& arguments, const fs::path& log) {
  return talus::testing::start(TALUS_BINARY, arguments, log);
}

using talus::testing::finish;
using talus::testing::wait_for;

class Restart : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);
    fs::create_directories(work);
    std::ofstream(scenario()) << talus::testing::small_flume_toml(0.15);
    const pid_t pid =
        start({"run", scenario().string(), "--out", (work / "whole").string(), "--threads", "1"},
              work / "whole.log");
    ASSERT_EQ(finish(pid), 0) << file_bytes(work / "whole.log");
  }
  static fs::path scenario() { return work / "small.toml"; }
  static std::string reference(const char* name) { return file_bytes(work / "whole" / name); }
};

TEST_F(Restart, SigtermWritesACheckpointAndResumeGivesTheSameBytes) {
  const fs::path out = work / "term";
  // a first checkpoint 0.12 s into the run (settling is 0.1 s) tells that the flow has begun.
  const pid_t pid = start({"run", scenario().string(), "--out", out.string(), "--threads", "1",
                           "--checkpoint-every", "0.12"},
                          work / "term.log");
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  kill(pid, SIGTERM);
  EXPECT_EQ(finish(pid), 128 + SIGTERM) << file_bytes(work / "term.log");
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out / "wall_forces.csv"));  // never a half file under a final name
  const pid_t resumed = start({"resume", out.string(), "--threads", "2"}, work / "term-resume.log");
  ASSERT_EQ(finish(resumed), 0) << file_bytes(work / "term-resume.log");
  std::ifstream timing(out / "timing.json");
  EXPECT_GT(nlohmann::json::parse(timing)["resumed_at_s"].get<double>(), 0.12);  // after it
  for (const char* name : {"wall_forces.csv", "energy.csv", "flow_window.csv", "run.json"})
    EXPECT_TRUE(file_bytes(out / name) == reference(name)) << name;
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin"));  // a whole run has nothing to resume
}

// one sampling interval of 10 simulated s (minutes of wall time): the stop must not wait
// for its end.
TEST_F(Restart, ASignalStopsTheRunWithinALongInterval) {
  const fs::path out = work / "long";
  const fs::path scenario = work / "long.toml";
  std::ofstream(scenario) << talus::testing::small_flume_toml(10) << "sampling_interval = 10\n";
  const pid_t pid = start({"run", scenario.string(), "--out", out.string(), "--threads", "1",
                           "--set", "settling.max_time=10", "report.residual_window=10"},
                          work / "long.log");
  wait_for([&] { return fs::exists(out / "wall_forces.csv.part"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // steps under way
  const auto sent = std::chrono::steady_clock::now();
  kill(pid, SIGTERM);
  int code = -1;
  wait_for([&] {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) != pid) return false;
    code = WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
    return true;
  });
  const double waited =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  if (code == -1) kill(pid, SIGKILL), finish(pid);
  EXPECT_EQ(code, 128 + SIGTERM) << file_bytes(work / "long.log");
  EXPECT_LT(waited, 30.0);  // the interval alone lasts minutes on one thread
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
}

// a stop between two steps of an interval: the checkpoint keeps the sensors' sums so far, and
// the resumed run gives the uninterrupted bytes.
TEST_F(Restart, AStopInsideAnIntervalResumesToTheSameBytes) {
  const fs::path scenario = work / "coarse.toml";
  std::ofstream(scenario) << talus::testing::small_flume_toml(0.15)
                          << "sampling_interval = 0.025\n";
  const fs::path whole = work / "coarse-whole", out = work / "coarse";
  ASSERT_EQ(finish(start({"run", scenario.string(), "--out", whole.string(), "--threads", "1"},
                         work / "coarse-whole.log")),
            0)
      << file_bytes(work / "coarse-whole.log");
  // the periodic checkpoint at the end of settling (0.1 s), then a stop a little later.
  const pid_t pid = start({"run", scenario.string(), "--out", out.string(), "--threads", "1",
                           "--checkpoint-every", "0.1"},
                          work / "coarse.log");
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(150));
  kill(pid, SIGINT);
  ASSERT_EQ(finish(pid), 128 + SIGINT) << file_bytes(work / "coarse.log");
  ASSERT_EQ(finish(start({"resume", out.string(), "--threads", "2"}, work / "coarse-resume.log")),
            0)
      << file_bytes(work / "coarse-resume.log");
  std::ifstream timing(out / "timing.json");
  const double resumed_at = nlohmann::json::parse(timing)["resumed_at_s"].get<double>();
  // inside an interval, not on its boundary.
  const double into = std::fmod(resumed_at, 0.025);
  EXPECT_GT(into, 1e-6) << resumed_at;
  EXPECT_LT(into, 0.025 - 1e-6) << resumed_at;
  for (const char* name : {"wall_forces.csv", "energy.csv", "flow_window.csv", "run.json"})
    EXPECT_TRUE(file_bytes(out / name) == file_bytes(whole / name)) << name;
}

// a flume with a wire net: its links and anchors, its start positions and its files resume
// to the bytes of a run that was never stopped, on another thread count.
TEST_F(Restart, ARunWithANetResumesToTheSameBytes) {
  const fs::path scenario = work / "net.toml";
  std::ofstream(scenario) << "[flume]\nlength = 0.3\n[sample]\nlength = 0.10\nheight = 0.04\n"
                             "[settling]\nmax_time = 0.1\n[run]\nflow_time = 0.2\n"
                             "[[flume.nets]]\nname = \"n\"\nx = 0.2\nheight = 0.06\n"
                             "mesh_opening = 0.02\ntwist_length = 0.01\nrise = 0.01\n"
                             "wire_diameter = 0.001\nnode_diameter = 0.008\n"
                             "node_mass_scale = 30\n";
  const fs::path whole = work / "net-whole", out = work / "net";
  ASSERT_EQ(finish(start({"run", scenario.string(), "--out", whole.string(), "--threads", "1"},
                         work / "net-whole.log")),
            0)
      << file_bytes(work / "net-whole.log");
  const pid_t pid = start({"run", scenario.string(), "--out", out.string(), "--threads", "1",
                           "--checkpoint-every", "0.15"},
                          work / "net.log");
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  kill(pid, SIGTERM);
  ASSERT_EQ(finish(pid), 128 + SIGTERM) << file_bytes(work / "net.log");
  ASSERT_EQ(finish(start({"resume", out.string(), "--threads", "2"}, work / "net-resume.log")), 0)
      << file_bytes(work / "net-resume.log");
  for (const char* name : {"anchors.csv", "net.csv", "wall_forces.csv", "energy.csv", "run.json"})
    EXPECT_TRUE(file_bytes(out / name) == file_bytes(whole / name)) << name;
  EXPECT_NE(file_bytes(whole / "net.csv").find("n_deflection_m"), std::string::npos);
}

TEST_F(Restart, KillNineLosesOnlyTheWorkSinceThePeriodicCheckpoint) {
  const fs::path out = work / "nine";
  const pid_t pid = start({"run", scenario().string(), "--out", out.string(), "--threads", "1",
                           "--checkpoint-every", "0.03"},
                          work / "nine.log");
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // work past the checkpoint
  kill(pid, SIGKILL);
  finish(pid);
  ASSERT_TRUE(fs::exists(out / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out / "wall_forces.csv"));
  const pid_t resumed = start({"resume", out.string()}, work / "nine-resume.log");
  ASSERT_EQ(finish(resumed), 0) << file_bytes(work / "nine-resume.log");
  std::ifstream timing(out / "timing.json");
  EXPECT_GT(nlohmann::json::parse(timing)["resumed_at_s"].get<double>(), 0.0);
  for (const char* name : {"wall_forces.csv", "energy.csv", "flow_window.csv", "run.json"})
    EXPECT_TRUE(file_bytes(out / name) == reference(name)) << name;
}

TEST_F(Restart, CorruptedOrTruncatedCheckpointsAreRefused) {
  const fs::path out = work / "bad";
  const pid_t pid = start({"run", scenario().string(), "--out", out.string(), "--threads", "1",
                           "--checkpoint-every", "0.05"},
                          work / "bad.log");
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  kill(pid, SIGINT);
  EXPECT_EQ(finish(pid), 128 + SIGINT);
  const std::string good = file_bytes(out / "checkpoint.bin");
  ASSERT_GT(good.size(), 1000u);
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x10;
  std::ofstream(out / "checkpoint.bin", std::ios::binary) << flipped;
  EXPECT_EQ(finish(start({"resume", out.string()}, work / "bad-resume.log")), 2);
  EXPECT_NE(file_bytes(work / "bad-resume.log").find("checksum"), std::string::npos);
  std::ofstream(out / "checkpoint.bin", std::ios::binary) << good.substr(0, good.size() / 3);
  EXPECT_EQ(finish(start({"resume", out.string()}, work / "bad-resume.log")), 2);
  std::ofstream(out / "checkpoint.bin", std::ios::binary) << "not a checkpoint at all";
  EXPECT_EQ(finish(start({"resume", out.string()}, work / "bad-resume.log")), 2);
  EXPECT_NE(file_bytes(work / "bad-resume.log").find("not a talus checkpoint"), std::string::npos);
}

}  // namespace
