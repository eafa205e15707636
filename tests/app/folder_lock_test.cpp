// one live writer per folder: a second run, --force, a report or a second sweep into a folder
// that a live talus writes is refused untouched (exit 2, naming the holder), the first ends
// with the bytes of a run alone; a run killed with -9 leaves a folder taken again at once.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/file_bytes.h"
#include "support/process.h"
#include "support/small_flume.h"

namespace {

namespace fs = std::filesystem;

const fs::path work = fs::temp_directory_path() / "talus-folder-lock";

using talus::testing::file_bytes;
using talus::testing::finish;
using talus::testing::wait_for;

pid_t start(const std::vector<std::string>& arguments, const fs::path& log) {
  return talus::testing::start(TALUS_BINARY, arguments, log);
}

// runs to the end; the exit code.
int talus(const std::vector<std::string>& arguments, const fs::path& log) {
  return finish(start(arguments, log));
}

// the holder has written its pid into the lock file: the folder is taken.
bool locked_by(const fs::path& folder, pid_t pid) {
  return file_bytes(folder / ".talus-lock").find("pid " + std::to_string(pid) + ":") == 0;
}

class FolderLock : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(work);
    fs::create_directories(work);
    std::ofstream(scenario()) << talus::testing::small_flume_toml(0.3);
    ASSERT_EQ(
        talus({"run", scenario().string(), "--out", (work / "alone").string(), "--threads", "1"},
              work / "alone.log"),
        0)
        << file_bytes(work / "alone.log");
  }
  static fs::path scenario() { return work / "small.toml"; }
};

TEST_F(FolderLock, ASecondRunForcedIntoALiveRunsFolderIsRefusedAndChangesNothing) {
  const fs::path out = work / "shared";
  const pid_t first = start({"run", scenario().string(), "--out", out.string(), "--threads", "1"},
                            work / "first.log");
  wait_for([&] { return locked_by(out, first); });
  ASSERT_TRUE(locked_by(out, first));
  for (const std::vector<std::string>& second :
       {std::vector<std::string>{"run", scenario().string(), "--out", out.string(), "--force"},
        std::vector<std::string>{"report", out.string()},
        std::vector<std::string>{"resume", out.string()}}) {
    EXPECT_EQ(talus(second, work / "second.log"), 2) << second[0];
    const std::string said = file_bytes(work / "second.log");
    EXPECT_NE(said.find("another talus is writing this folder (pid " + std::to_string(first)),
              std::string::npos)
        << said;
  }
  ASSERT_EQ(finish(first), 0) << file_bytes(work / "first.log");
  for (const char* name : {"wall_forces.csv", "energy.csv", "flow_window.csv", "run.json"})
    EXPECT_TRUE(file_bytes(out / name) == file_bytes(work / "alone" / name)) << name;
  // once it is over, the folder is anyone's again.
  EXPECT_EQ(talus({"report", out.string()}, work / "report.log"), 0)
      << file_bytes(work / "report.log");
}

TEST_F(FolderLock, ARunKilledWithNineLeavesAFolderForceTakesAtOnce) {
  const fs::path out = work / "killed";
  const pid_t pid = start({"run", scenario().string(), "--out", out.string(), "--threads", "1"},
                          work / "killed.log");
  wait_for([&] { return locked_by(out, pid); });
  kill(pid, SIGKILL);
  finish(pid);
  EXPECT_EQ(talus({"run", scenario().string(), "--out", out.string(), "--threads", "1", "--force"},
                  work / "again.log"),
            0)
      << file_bytes(work / "again.log");
  EXPECT_TRUE(file_bytes(out / "wall_forces.csv") ==
              file_bytes(work / "alone" / "wall_forces.csv"));
}

TEST_F(FolderLock, ASecondSweepAndAReportOfALiveCaseAreRefused) {
  const fs::path sweep = work / "sweep.toml", out = work / "sweep";
  std::ofstream(sweep) << "scenario = \"small.toml\"\nseeds = 2\n";
  const pid_t first = start({"sweep", sweep.string(), "--out", out.string(), "--jobs", "1"},
                            work / "sweep-first.log");
  const fs::path live_case = out / "cases" / "seed1";
  wait_for([&] { return locked_by(out, first) && locked_by(live_case, first); });
  ASSERT_TRUE(locked_by(live_case, first));
  EXPECT_EQ(talus({"sweep", sweep.string(), "--out", out.string()}, work / "sweep-second.log"), 2);
  EXPECT_NE(file_bytes(work / "sweep-second.log").find("another talus is writing this folder"),
            std::string::npos)
      << file_bytes(work / "sweep-second.log");
  EXPECT_EQ(talus({"report", live_case.string()}, work / "case-report.log"), 2)
      << file_bytes(work / "case-report.log");
  ASSERT_EQ(finish(first), 0) << file_bytes(work / "sweep-first.log");
  EXPECT_TRUE(file_bytes(live_case / "wall_forces.csv") ==
              file_bytes(work / "alone" / "wall_forces.csv"));
}

// --reuse: a finished run of this very scenario is kept and nothing runs; a run of another
// scenario (one key differs) is made again in its place, the key named.
TEST_F(FolderLock, ReuseKeepsAFinishedRunOfTheScenarioAndRemakesAnother) {
  const fs::path out = work / "reused";
  fs::copy(work / "alone", out, fs::copy_options::recursive);
  const auto written = fs::last_write_time(out / "wall_forces.csv");
  ASSERT_EQ(
      talus({"run", scenario().string(), "--out", out.string(), "--reuse"}, work / "reuse.log"), 0);
  EXPECT_NE(file_bytes(work / "reuse.log").find("holds a finished run of this scenario: reused"),
            std::string::npos)
      << file_bytes(work / "reuse.log");
  EXPECT_EQ(fs::last_write_time(out / "wall_forces.csv"), written);
  ASSERT_EQ(talus({"run", scenario().string(), "--out", out.string(), "--reuse", "--threads", "1",
                   "--set", "contact.restitution=0.5"},
                  work / "remade.log"),
            0)
      << file_bytes(work / "remade.log");
  EXPECT_NE(file_bytes(work / "remade.log")
                .find("contact.restitution = 0.3 where this run has 0.5): made again"),
            std::string::npos)
      << file_bytes(work / "remade.log");
  EXPECT_FALSE(file_bytes(out / "wall_forces.csv") ==
               file_bytes(work / "alone" / "wall_forces.csv"));
}

}  // namespace
