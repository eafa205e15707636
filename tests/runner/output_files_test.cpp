#include "runner/output_files.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

TEST(OutputFolder, RefusesForeignFoldersAndOldRunsWithoutForce) {
  const fs::path dir = fs::temp_directory_path() / "talus-folder-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "mine";
  EXPECT_THROW(prepare_output_folder(dir, true), OutputError);
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));  // nothing of the user's is touched
  fs::remove_all(dir);
  prepare_output_folder(dir, false);
  std::ofstream(dir / "wall_forces.csv") << "old";
  EXPECT_THROW(prepare_output_folder(dir, false), OutputError);
  prepare_output_folder(dir, true);
  EXPECT_FALSE(fs::exists(dir / "wall_forces.csv"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace talus::runner
