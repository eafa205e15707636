// what a run checkpoints of its world and how it is restored: the sensors' sums of the interval
// under way come back only into a world whose sensors they were, and a failed write says
// what to do next from what the folder holds.
#include "runner/run_checkpoint.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "engine/scene.h"
#include "scenario/spec.h"

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

TEST(RunCheckpoint, SensorSumsComeBackOnlyIntoTheSensorsTheyWereSummedFor) {
  World world(testing::test_model(0.1));
  world.sensors().steps = 7;
  const Checkpoint saved = checkpoint_of(scenario::ScenarioSpec{}, "{}", {12, 34}, world);
  EXPECT_EQ(saved.sensor_steps, 7);
  EXPECT_EQ(saved.part_lengths, (std::vector<std::uint64_t>{12, 34}));
  EXPECT_EQ(saved.progress_json, "{}");

  World fresh(testing::test_model(0.1));
  restore_sensor_sums(fresh, saved, "dir/checkpoint.bin", "flow");
  EXPECT_EQ(fresh.sensors().steps, 7);

  Checkpoint foreign = saved;
  foreign.sensor_reading.resize(1);  // a sensor this world does not have
  try {
    restore_sensor_sums(fresh, foreign, "dir/checkpoint.bin", "flow");
    FAIL() << "a checkpoint of other sensors was restored";
  } catch (const CheckpointError& e) {
    EXPECT_STREQ(e.what(), "dir/checkpoint.bin: its sensors are not those of this scenario's flow");
  }
}

TEST(RunCheckpoint, AFailedWriteSaysWhetherToResumeOrRunAgain) {
  const fs::path out = fs::temp_directory_path() / "talus_run_checkpoint_test";
  fs::remove_all(out);
  EXPECT_EQ(write_failure_message("disk full", out),
            "disk full; its checkpoint went with it: run again");
  fs::create_directories(out);
  EXPECT_NE(write_failure_message("disk full", out).find("no checkpoint was written"),
            std::string::npos);
  std::ofstream(out / "checkpoint.bin") << "x";
  EXPECT_NE(
      write_failure_message("disk full", out).find("then `talus resume " + out.string() + "`"),
      std::string::npos);
  fs::remove_all(out);
}

}  // namespace
}  // namespace talus::runner
