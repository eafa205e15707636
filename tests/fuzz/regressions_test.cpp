// the fuzz targets' inputs replayed in the ordinary build (fuzz/inputs.h): every file under
// tests/fuzz/regressions/<target>/ (inputs the fuzzer once broke a reader with, kept after the
// fix), the shipped scenarios, and hand-made edge cases. an input breaks a property by
// aborting, which fails the test binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "../../fuzz/inputs.h"
#include "runner/checkpoint.h"
#include "support/file_bytes.h"

namespace {

namespace fs = std::filesystem;
using talus::testing::file_bytes;

size_t replay(const fs::path& folder, void (*input)(std::string_view)) {
  size_t count = 0;
  if (!fs::exists(folder)) return 0;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    SCOPED_TRACE(entry.path().string());
    input(file_bytes(entry.path()));
    ++count;
  }
  return count;
}

TEST(FuzzRegressions, EveryKeptInputIsHandled) {
  const fs::path root = fs::path(TALUS_SOURCE_DIR) / "tests" / "fuzz" / "regressions";
  const size_t kept = replay(root / "scenario", talus::fuzz::scenario_input) +
                      replay(root / "checkpoint", talus::fuzz::checkpoint_input);
  EXPECT_GE(kept, 1u);
}

TEST(FuzzRegressions, TheShippedScenariosReadBackAsThemselves) {
  EXPECT_GE(replay(fs::path(TALUS_SOURCE_DIR) / "scenarios", talus::fuzz::scenario_input), 5u);
}

TEST(FuzzRegressions, CheckpointEdgesAreRefusedNotCrashedOn) {
  // counts that claim more items than there are bytes, behind a valid checksum.
  const std::string huge_count(8, '\xff');
  for (const std::string& payload : {std::string(), huge_count, std::string(8, '\0') + huge_count,
                                     std::string(8, '\0') + std::string(8, '\0') + huge_count}) {
    EXPECT_THROW(talus::runner::parse_checkpoint(talus::runner::frame_checkpoint_payload(payload),
                                                 "edge.bin"),
                 talus::runner::CheckpointError);
    talus::fuzz::checkpoint_input(std::string(1, '\1') + payload);
  }
}

}  // namespace
