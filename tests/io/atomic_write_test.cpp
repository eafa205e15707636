#include "io/atomic_write.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "support/file_bytes.h"

namespace talus::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh_folder(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("talus-atomic-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST(AtomicWrite, WritesTheWholeTextAndLeavesNoPart) {
  const fs::path dir = fresh_folder("whole");
  const fs::path file = dir / "summary.json";
  write_atomically(file, "first\n");
  write_atomically(file, "second, longer\n");  // replaces, does not append
  EXPECT_EQ(talus::testing::file_bytes(file), "second, longer\n");
  EXPECT_FALSE(fs::exists(dir / "summary.json.part"));
  fs::remove_all(dir);
}

TEST(AtomicWrite, AMissingFolderNamesThePartFile) {
  const fs::path file = fresh_folder("missing") / "no-such-folder" / "report.html";
  try {
    write_atomically(file, "text");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ".part: cannot be written: No such file or directory");
  }
  EXPECT_FALSE(fs::exists(file));
  fs::remove_all(file.parent_path().parent_path());
}

}  // namespace
}  // namespace talus::io
