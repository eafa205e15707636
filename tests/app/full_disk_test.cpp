// a run whose disk fills up, or whose folder is removed under it: a clear error and exit code
// 4, never a crash; the last checkpoint stays whole, and once there is room (or the folder is
// writable again) `talus resume` gives the uninterrupted run's bytes. the full disk is a small
// tmpfs (mounting needs root, as the tests run in ci).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/mount.h>
#include <sys/resource.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "support/file_bytes.h"
#include "support/process.h"
#include "support/small_flume.h"

namespace {

namespace fs = std::filesystem;
using talus::testing::file_bytes;
using talus::testing::finish;
using talus::testing::wait_for;

const fs::path work = fs::temp_directory_path() / "talus-full-disk";
const fs::path disk = work / "disk";

pid_t start(const std::vector<std::string>& arguments, const fs::path& log) {
  return talus::testing::start(TALUS_BINARY, arguments, log);
}

// a tmpfs of `size` ("400k") at `disk`, or the reason it cannot be had.
std::string mount_disk(const std::string& size) {
  fs::create_directories(disk);
  const std::string options = "size=" + size;
  if (mount("tmpfs", disk.c_str(), "tmpfs", 0, options.c_str()) != 0)
    return std::string("cannot mount a tmpfs (run the tests as root, as ci does): ") +
           std::strerror(errno);
  return "";
}

// another program fills the disk: a file written until no block is left.
void fill_disk() {
  std::ofstream filler(disk / "filler", std::ios::binary);
  const std::string block(4096, 'x');
  while (filler.write(block.data(), block.size())) {
  }
}

void resize_disk(const std::string& size) {
  const std::string options = "size=" + size;
  ASSERT_EQ(mount("tmpfs", disk.c_str(), "tmpfs", MS_REMOUNT, options.c_str()), 0)
      << std::strerror(errno);
}

class FullDisk : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    umount(disk.c_str());
    fs::remove_all(work);
    fs::create_directories(work);
    std::ofstream(scenario()) << talus::testing::small_flume_toml(0.15);
    ASSERT_EQ(finish(start({"run", scenario().string(), "--out", (work / "whole").string(),
                            "--threads", "1"},
                           work / "whole.log")),
              0)
        << file_bytes(work / "whole.log");
  }
  void TearDown() override { umount(disk.c_str()); }
  static fs::path scenario() { return work / "small.toml"; }

  // `talus resume` of the stopped run, then its files against the uninterrupted run's.
  static void resume_to_whole_run(const fs::path& out, const char* log_name) {
    const fs::path log = work / log_name;
    ASSERT_EQ(finish(start({"resume", out.string(), "--threads", "1"}, log)), 0) << file_bytes(log);
    expect_whole_run(out);
  }
  static void expect_whole_run(const fs::path& out) {
    for (const char* name : {"wall_forces.csv", "energy.csv", "flow_window.csv", "run.json"})
      EXPECT_TRUE(file_bytes(out / name) == file_bytes(work / "whole" / name)) << name;
  }
};

TEST_F(FullDisk, ACheckpointThatDoesNotFitKeepsThePreviousOne) {
  // one checkpoint (~0.2 MB at 0.05 s) fits; the next needs as much again beside it.
  const std::string cannot = mount_disk("400k");
  ASSERT_EQ(cannot, "");
  const fs::path out = disk / "run";
  const fs::path log = work / "checkpoint.log";
  const int code = finish(start({"run", scenario().string(), "--out", out.string(), "--threads",
                                 "1", "--checkpoint-every", "0.05"},
                                log));
  const std::string message = file_bytes(log);
  EXPECT_EQ(code, 4) << message;
  EXPECT_NE(message.find("checkpoint.bin.part: cannot be written: No space left on device"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("talus resume " + out.string()), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin.part"));  // no half file eating the room
  EXPECT_FALSE(fs::exists(out / "wall_forces.csv"));
  resize_disk("16m");
  resume_to_whole_run(out, "resume1.log");
}

TEST_F(FullDisk, ADiskFilledByAnotherProgramStopsTheRunAndResumeFinishesIt) {
  ASSERT_EQ(mount_disk("4m"), "");
  const fs::path out = disk / "run";
  const fs::path log = work / "filled.log";
  const pid_t pid = start({"run", scenario().string(), "--out", out.string(), "--threads", "1",
                           "--checkpoint-every", "0.02", "--vtk-every", "0.01"},
                          log);
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  fill_disk();
  const int code = finish(pid);
  const std::string message = file_bytes(log);
  EXPECT_EQ(code, 4) << message;
  EXPECT_NE(message.find("No space left on device"), std::string::npos) << message;
  fs::remove(disk / "filler");
  resume_to_whole_run(out, "resume2.log");
}

TEST_F(FullDisk, ARecordThatCannotBeWrittenStopsTheRunNamingTheFile) {
  ASSERT_EQ(mount_disk("1m"), "");
  const fs::path out = disk / "run";
  const fs::path log = work / "record.log";
  const pid_t pid =
      start({"run", scenario().string(), "--out", out.string(), "--threads", "1"}, log);
  wait_for([&] { return fs::exists(out / "settled_grains.csv"); });  // the flow under way
  fill_disk();
  const int code = finish(pid);
  const std::string message = file_bytes(log);
  EXPECT_EQ(code, 4) << message;
  EXPECT_NE(message.find(".csv.part: write failed: No space left on device"), std::string::npos)
      << message;
  EXPECT_NE(message.find("no checkpoint was written"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(out / "wall_forces.csv"));
}

// read-only under the run: a bind mount of its folder remounted read-only (root ignores file
// modes). the open .part files still take writes; the next checkpoint cannot be created.
TEST_F(FullDisk, AFolderMadeReadOnlyStopsTheRunAndResumeFinishesItOnceWritable) {
  const fs::path out = work / "read-only";
  fs::remove_all(out);
  const fs::path log = work / "read-only.log";
  const pid_t pid = start({"run", scenario().string(), "--out", out.string(), "--threads", "1",
                           "--checkpoint-every", "0.02"},
                          log);
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  ASSERT_EQ(mount(out.c_str(), out.c_str(), nullptr, MS_BIND, nullptr), 0) << std::strerror(errno);
  ASSERT_EQ(mount(nullptr, out.c_str(), nullptr, MS_REMOUNT | MS_BIND | MS_RDONLY, nullptr), 0)
      << std::strerror(errno);
  const int code = finish(pid);
  umount(out.c_str());
  const std::string message = file_bytes(log);
  EXPECT_EQ(code, 4) << message;
  EXPECT_NE(message.find("Read-only file system"), std::string::npos) << message;
  resume_to_whole_run(out, "resume3.log");
}

// a file-size limit (ulimit -f, no privileges needed): the first checkpoint (~0.2 MB) is over
// it; talus ignores SIGXFSZ itself, so the write fails and the run says so.
TEST(FileSizeLimit, AWriteOverTheLimitStopsTheRunWithExitCode4) {
  fs::create_directories(work);
  const fs::path out = work / "limited";
  fs::remove_all(out);
  std::ofstream(work / "limited.toml") << talus::testing::small_flume_toml(0.15);
  const pid_t pid =
      talus::testing::start(TALUS_BINARY,
                            {"run", (work / "limited.toml").string(), "--out", out.string(),
                             "--threads", "1", "--checkpoint-every", "0.05"},
                            work / "limited.log", [] {
                              const rlimit limit{100 * 1024, 100 * 1024};
                              setrlimit(RLIMIT_FSIZE, &limit);
                            });
  const int code = finish(pid);
  const std::string message = file_bytes(work / "limited.log");
  EXPECT_EQ(code, 4) << message;
  EXPECT_NE(message.find("checkpoint.bin.part: cannot be written: File too large"),
            std::string::npos)
      << message;
  EXPECT_FALSE(fs::exists(out / "checkpoint.bin.part"));
}

TEST(RemovedFolder, ARunWhoseFolderIsRemovedStopsWithAClearError) {
  const fs::path out = work / "removed";
  std::ofstream(work / "removed.toml") << talus::testing::small_flume_toml(0.15);
  const pid_t pid = start({"run", (work / "removed.toml").string(), "--out", out.string(),
                           "--threads", "1", "--checkpoint-every", "0.02"},
                          work / "removed.log");
  wait_for([&] { return fs::exists(out / "checkpoint.bin"); });
  fs::remove_all(out);
  const int code = finish(pid);
  const std::string message = file_bytes(work / "removed.log");
  EXPECT_EQ(code, 4) << message;
  EXPECT_NE(message.find(out.string() + ": the results folder (or its .talus-run) was removed"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("its checkpoint went with it: run again"), std::string::npos) << message;
}

}  // namespace
