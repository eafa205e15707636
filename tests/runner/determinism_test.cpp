// same scenario and seed: the same bytes in every output but timing.json, run to run and for
// one or two threads.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "kinds/kinds.h"
#include "runner/run_driver.h"
#include "scenario/scenario_file.h"
#include "support/file_bytes.h"
#include "support/small_flume.h"

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

using talus::testing::file_bytes;

fs::path run_with(int threads, const std::string& name) {
  const auto spec =
      scenario::parse_scenario(talus::testing::small_flume_toml(), "determinism.toml");
  RunOptions options;
  options.out = fs::temp_directory_path() / ("talus-determinism-" + name);
  options.force = true;
  options.threads = threads;
  kinds::run_scenario(spec, options);
  return options.out;
}

TEST(Determinism, SameBytesRunToRunAndForOneOrTwoThreads) {
  const fs::path one = run_with(1, "one");
  const fs::path two = run_with(2, "two");
  const fs::path again = run_with(2, "again");
  std::ifstream timing(two / "timing.json");
  EXPECT_EQ(nlohmann::json::parse(timing)["threads"], 2);  // two threads really ran
  for (const char* name : {"wall_forces.csv", "energy.csv", "flow_window.csv", "run.json"}) {
    const std::string reference = file_bytes(one / name);
    EXPECT_FALSE(reference.empty()) << name;
    EXPECT_TRUE(reference == file_bytes(two / name)) << name << ": 1 vs 2 threads differ";
    EXPECT_TRUE(reference == file_bytes(again / name)) << name << ": run to run differs";
  }
  // the wall was loaded: the comparison covers contact forces, not only free flight.
  std::ifstream forces(one / "wall_forces.csv");
  std::string line;
  std::getline(forces, line);
  double largest_total = 0;
  while (std::getline(forces, line)) {
    const size_t last = line.rfind(','), before = line.rfind(',', last - 1);
    largest_total = std::max(largest_total, std::stod(line.substr(before + 1, last - before - 1)));
  }
  EXPECT_GT(largest_total, 10.0);  // N/m
  for (const fs::path& p : {one, two, again}) fs::remove_all(p);
}

}  // namespace
}  // namespace talus::runner
