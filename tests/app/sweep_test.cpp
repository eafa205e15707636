// talus ensemble / talus sweep through the binary: a case's bytes are those of the same run
// alone; a rerun skips what is finished; a sweep stopped by SIGTERM or kill -9 continues to the
// uninterrupted tables; mpi ranks give the serial tables; folders of other plans are refused.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/file_bytes.h"
#include "support/process.h"
#include "support/small_flume.h"

namespace {

namespace fs = std::filesystem;
using talus::testing::file_bytes;
using talus::testing::finish;
using talus::testing::wait_for;

const fs::path work = fs::temp_directory_path() / "talus-sweep";

int talus(const std::vector<std::string>& arguments, const std::string& log) {
  return finish(talus::testing::start(TALUS_BINARY, arguments, work / log));
}

nlohmann::json json_of(const fs::path& file) {
  std::ifstream in(file);
  return nlohmann::json::parse(in);
}

class Sweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);
    fs::create_directories(work);
    std::ofstream(scenario()) << talus::testing::small_flume_toml(0.1);
    ASSERT_EQ(talus(ensemble("reference", {"--jobs", "2"}), "reference.log"), 0)
        << file_bytes(work / "reference.log");
  }
  static fs::path scenario() { return work / "small.toml"; }
  static std::vector<std::string> ensemble(const std::string& out,
                                           std::vector<std::string> more = {}) {
    std::vector<std::string> a{"ensemble", scenario().string(),  "--seeds", "3",
                               "--out",    (work / out).string()};
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }
  static void expect_reference_tables(const std::string& out) {
    for (const char* table :
         {"ensemble.csv", "variability.csv", "ensemble.json", "curves/ensemble.csv"})
      EXPECT_TRUE(file_bytes(work / out / table) == file_bytes(work / "reference" / table))
          << out << "/" << table;
    for (const char* seed : {"seed1", "seed2", "seed3"})
      EXPECT_TRUE(file_bytes(work / out / "cases" / seed / "wall_forces.csv") ==
                  file_bytes(work / "reference" / "cases" / seed / "wall_forces.csv"))
          << out << " " << seed;
  }
};

TEST_F(Sweep, ACaseIsTheSameRunAloneAndTheTablesAreItsNumbers) {
  ASSERT_EQ(talus({"run", scenario().string(), "--set", "run.seed=2", "--out",
                   (work / "alone").string(), "--threads", "2"},
                  "alone.log"),
            0);
  for (const char* file :
       {"wall_forces.csv", "energy.csv", "flow_window.csv", "run.json", "smoothed.csv"})
    EXPECT_TRUE(file_bytes(work / "alone" / file) ==
                file_bytes(work / "reference" / "cases" / "seed2" / file))
        << file;
  // summary.json differs only in the run's label, its folder's name.
  const nlohmann::json alone = json_of(work / "alone" / "summary.json");
  const nlohmann::json case2 = json_of(work / "reference" / "cases" / "seed2" / "summary.json");
  EXPECT_EQ(alone["curves"], case2["curves"]);
  EXPECT_EQ(alone["flow_state"], case2["flow_state"]);
  // the mean and spread in ensemble.json are those of the three summaries.
  std::vector<double> peak;
  for (const char* seed : {"seed1", "seed2", "seed3"})
    peak.push_back(
        json_of(work / "reference" / "cases" / seed / "summary.json")["curves"]["F_total"]["peak"]);
  const double mean = (peak[0] + peak[1] + peak[2]) / 3;
  double squares = 0;
  for (double p : peak) squares += (p - mean) * (p - mean);
  const nlohmann::json m =
      json_of(work / "reference" / "ensemble.json")["points"][0]["metrics"]["curves.F_total.peak"];
  EXPECT_EQ(m["n"], 3);
  EXPECT_NEAR(m["mean"].get<double>(), mean, 1e-9 * mean);
  EXPECT_NEAR(m["sd"].get<double>(), std::sqrt(squares / 2), 1e-9 * mean);
  EXPECT_NEAR(m["ci95"][1].get<double>() - mean, 4.3027 * std::sqrt(squares / 2) / std::sqrt(3.0),
              1e-3 * mean);  // t(0.975, 2 dof) = 4.3027
  EXPECT_GT(mean, 10.0);     // the wall was loaded
}

TEST_F(Sweep, ARerunSkipsFinishedCasesAndWritesTheSameTables) {
  fs::copy(work / "reference", work / "again", fs::copy_options::recursive);
  const auto before = fs::last_write_time(work / "again" / "cases" / "seed1" / "wall_forces.csv");
  ASSERT_EQ(talus(ensemble("again"), "again.log"), 0);
  EXPECT_NE(file_bytes(work / "again.log").find("3 cases, 3 finished before"), std::string::npos)
      << file_bytes(work / "again.log");
  EXPECT_EQ(fs::last_write_time(work / "again" / "cases" / "seed1" / "wall_forces.csv"), before);
  expect_reference_tables("again");
}

TEST_F(Sweep, AStoppedSweepContinuesToTheUninterruptedTables) {
  const fs::path out = work / "stopped";
  // one case at a time: SIGTERM in the second, kill -9 in the third after its checkpoint.
  const std::vector<std::string> args =
      ensemble("stopped", {"--jobs", "1", "--checkpoint-every", "0.05"});
  pid_t pid = talus::testing::start(TALUS_BINARY, args, work / "term.log");
  wait_for([&] { return fs::exists(out / "cases" / "seed2" / "checkpoint.bin"); });
  kill(pid, SIGTERM);
  EXPECT_EQ(finish(pid), 128 + SIGTERM) << file_bytes(work / "term.log");
  EXPECT_NE(file_bytes(work / "term.log").find("run the same command again"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "cases" / "seed2" / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(out / "cases" / "seed3"));
  pid = talus::testing::start(TALUS_BINARY, args, work / "kill.log");
  wait_for([&] { return fs::exists(out / "cases" / "seed3" / "checkpoint.bin"); });
  kill(pid, SIGKILL);
  EXPECT_EQ(finish(pid), 128 + SIGKILL);
  ASSERT_EQ(talus(args, "continue.log"), 0) << file_bytes(work / "continue.log");
  EXPECT_NE(file_bytes(work / "continue.log").find("2 finished before"), std::string::npos)
      << file_bytes(work / "continue.log");
  expect_reference_tables("stopped");
}

TEST_F(Sweep, MpiRanksGiveTheSerialTables) {
  std::vector<std::string> args{"-n", "2", "--oversubscribe"};
  if (getuid() == 0) args.push_back("--allow-run-as-root");
  args.push_back(TALUS_BINARY);
  for (const std::string& a : ensemble("mpi")) args.push_back(a);
  const int code = finish(talus::testing::start("mpirun", args, work / "mpi.log"));
  ASSERT_EQ(code, 0) << file_bytes(work / "mpi.log");
  expect_reference_tables("mpi");
}

// mpirun's arguments for `ranks` ranks of talus.
std::vector<std::string> mpirun_args(int ranks) {
  std::vector<std::string> args{"-n", std::to_string(ranks), "--oversubscribe"};
  if (getuid() == 0) args.push_back("--allow-run-as-root");
  return args;
}

// a rank killed with -9 mid-case: mpirun ends the job, and the same command again finishes the
// sweep to the uninterrupted tables.
TEST_F(Sweep, ARankKilledMidCaseStopsTheSweepAndTheSameCommandFinishesIt) {
  const fs::path out = work / "mpi-kill";
  std::vector<std::string> args = mpirun_args(3);
  args.push_back(TALUS_BINARY);
  for (const std::string& a : ensemble("mpi-kill")) args.push_back(a);
  const pid_t job = talus::testing::start("mpirun", args, work / "mpi-kill.log");
  // rank 0 holds the sweep's folder; a case locked by another pid is a worker's.
  const auto pid_in = [](const fs::path& lock) {
    const std::string text = file_bytes(lock);
    return text.rfind("pid ", 0) == 0 ? std::atoi(text.c_str() + 4) : 0;
  };
  pid_t worker = 0;
  wait_for([&] {
    const int root = pid_in(out / ".talus-lock");
    for (const char* seed : {"seed1", "seed2", "seed3"}) {
      const int pid = pid_in(out / "cases" / seed / ".talus-lock");
      if (root > 0 && pid > 0 && pid != root) worker = pid;
    }
    return worker != 0;
  });
  ASSERT_NE(worker, 0) << file_bytes(work / "mpi-kill.log");
  kill(worker, SIGKILL);
  EXPECT_NE(finish(job), 0) << file_bytes(work / "mpi-kill.log");
  ASSERT_EQ(finish(talus::testing::start("mpirun", args, work / "mpi-kill-again.log")), 0)
      << file_bytes(work / "mpi-kill-again.log");
  expect_reference_tables("mpi-kill");
}

// a rank that does not see the sweep's folder (here: started in another folder, the sweep's
// path relative) is named with its host and given no case; the others run them all.
TEST_F(Sweep, ARankThatCannotSeeTheFolderIsNamedAndTheOthersRunItsCases) {
  const fs::path a = work / "rank-a", b = work / "rank-b";
  fs::create_directories(a);
  fs::create_directories(b);
  std::vector<std::string> args = mpirun_args(1);
  for (const fs::path& dir : {a, b}) {
    if (dir == b) args.insert(args.end(), {":", "-n", "1"});
    args.insert(args.end(), {"--wdir", dir.string(), TALUS_BINARY, "ensemble", scenario().string(),
                             "--seeds", "3", "--out", "sweep"});
  }
  ASSERT_EQ(finish(talus::testing::start("mpirun", args, work / "mpi-unseen.log")), 0)
      << file_bytes(work / "mpi-unseen.log");
  const std::string said = file_bytes(work / "mpi-unseen.log");
  EXPECT_NE(said.find("talus: rank 1 on "), std::string::npos) << said;
  EXPECT_NE(said.find("sweep/sweep.json is not there (is the sweep's folder shared with this "
                      "node?)"),
            std::string::npos)
      << said;
  EXPECT_FALSE(fs::exists(b / "sweep" / "cases"));
  fs::rename(a / "sweep", work / "mpi-unseen");
  expect_reference_tables("mpi-unseen");
}

// a calibration over two keys and two targets: the same calibration.csv and .json under
// mpirun and after a kill -9 and the same command again, as from one uninterrupted run.
TEST_F(Sweep, ACalibrationOfTwoKeysGivesItsTablesUnderMpiAndAfterAKill) {
  const auto calibrate = [&](const std::string& out) {
    return std::vector<std::string>{
        "calibrate", scenario().string(),     "--param",  "contact.restitution=0.3,0.9",
        "--param",   "grain.friction_deg=30", "--target", "curves.F_total.peak=100",
        "--target",  "curves.F1.peak=50",     "--seeds",  "2",
        "--out",     (work / out).string()};
  };
  ASSERT_EQ(talus(calibrate("cal-reference"), "cal-reference.log"), 0)
      << file_bytes(work / "cal-reference.log");
  std::vector<std::string> args = mpirun_args(2);
  args.push_back(TALUS_BINARY);
  for (const std::string& a : calibrate("cal-mpi")) args.push_back(a);
  ASSERT_EQ(finish(talus::testing::start("mpirun", args, work / "cal-mpi.log")), 0)
      << file_bytes(work / "cal-mpi.log");
  std::vector<std::string> one = calibrate("cal-kill");
  one.insert(one.end(), {"--jobs", "1"});
  const pid_t pid = talus::testing::start(TALUS_BINARY, one, work / "cal-kill.log");
  const fs::path first =
      work / "cal-kill" / "cases" / "contact.restitution=0.3,grain.friction_deg=30";
  wait_for([&] { return fs::exists(first / "seed1" / "summary.json"); });
  kill(pid, SIGKILL);
  finish(pid);
  EXPECT_FALSE(fs::exists(work / "cal-kill" / "calibration.json"));
  ASSERT_EQ(talus(one, "cal-kill-again.log"), 0) << file_bytes(work / "cal-kill-again.log");
  for (const char* out : {"cal-mpi", "cal-kill"})
    for (const char* table : {"calibration.csv", "calibration.json"})
      EXPECT_TRUE(file_bytes(work / out / table) == file_bytes(work / "cal-reference" / table))
          << out << "/" << table;
}

// one run is one process: under mpirun with two ranks, run and resume refuse before writing
// and point at the commands that spread cases over ranks.
TEST_F(Sweep, ARunUnderTwoMpiRanksIsRefusedBeforeAnythingIsWritten) {
  for (const std::string command : {"run", "resume"}) {
    std::vector<std::string> args = mpirun_args(2);
    args.push_back(TALUS_BINARY);
    args.push_back(command);
    if (command == "run") {
      args.insert(args.end(), {scenario().string(), "--out", (work / "mpi-run").string()});
    } else {
      args.push_back((work / "reference" / "cases" / "seed1").string());
    }
    const int code = finish(talus::testing::start("mpirun", args, work / "mpi-run.log"));
    const std::string said = file_bytes(work / "mpi-run.log");
    EXPECT_NE(code, 0) << said;
    EXPECT_NE(said.find("one run is one process (2 ranks"), std::string::npos) << said;
    EXPECT_NE(said.find("spread their cases over mpi ranks"), std::string::npos) << said;
  }
  EXPECT_FALSE(fs::exists(work / "mpi-run"));
  EXPECT_TRUE(file_bytes(work / "reference" / "cases" / "seed1" / "wall_forces.csv") != "");
}

// a sweep stopped after its marker and before its sweep.json leaves cases and the marker
// only (as does a sweep folder whose tables were moved away): its finished cases are taken up.
TEST_F(Sweep, CasesAndTheMarkerWithoutTablesAreASweepToContinue) {
  fs::create_directories(work / "untabled");
  fs::copy(work / "reference" / "cases", work / "untabled" / "cases", fs::copy_options::recursive);
  std::ofstream(work / "untabled" / ".talus-sweep") << "talus sweep folder\n";
  const auto before =
      fs::last_write_time(work / "untabled" / "cases" / "seed1" / "wall_forces.csv");
  ASSERT_EQ(talus(ensemble("untabled"), "untabled.log"), 0) << file_bytes(work / "untabled.log");
  EXPECT_EQ(fs::last_write_time(work / "untabled" / "cases" / "seed1" / "wall_forces.csv"), before);
  expect_reference_tables("untabled");
}

TEST_F(Sweep, FoldersOfAnotherPlanOrOtherFilesAreRefused) {
  // another plan into the reference's folder: nothing is run or removed.
  EXPECT_EQ(talus(ensemble("reference", {"--set", "contact.restitution=0.5"}), "other.log"), 2);
  EXPECT_NE(file_bytes(work / "other.log").find("holds a sweep of another plan"), std::string::npos)
      << file_bytes(work / "other.log");
  EXPECT_TRUE(fs::exists(work / "reference" / "cases" / "seed1" / "summary.json"));
  fs::create_directories(work / "foreign");
  std::ofstream(work / "foreign" / "notes.txt") << "mine\n";
  EXPECT_EQ(talus(ensemble("foreign"), "foreign.log"), 2);
  EXPECT_NE(file_bytes(work / "foreign.log").find("not a talus sweep (notes.txt)"),
            std::string::npos);
  // a case folder made by hand with another scenario: the differing key is named.
  fs::create_directories(work / "by-hand" / "cases");
  ASSERT_EQ(talus({"run", scenario().string(), "--set", "contact.restitution=0.5", "--out",
                   (work / "by-hand" / "cases" / "seed1").string()},
                  "by-hand-run.log"),
            0);
  EXPECT_EQ(talus(ensemble("by-hand"), "by-hand.log"), 2);
  EXPECT_NE(file_bytes(work / "by-hand.log")
                .find("contact.restitution = 0.5 where the sweep's case has 0.3"),
            std::string::npos)
      << file_bytes(work / "by-hand.log");
}

}  // namespace
