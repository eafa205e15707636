// the installed binary, run outside the source tree with TALUS_SHARE_DIR unset, finds the
// plotting scripts and the paper's values in <prefix>/share/talus.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "support/process.h"
#include "support/small_flume.h"

namespace {

namespace fs = std::filesystem;
using talus::testing::finish;
using talus::testing::start;

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(InstalledTalus, FindsItsShareFolderOutsideTheSourceTree) {
  const fs::path prefix = fs::temp_directory_path() / "talus_install_test";
  fs::remove_all(prefix);
  fs::create_directories(prefix);
  ASSERT_EQ(finish(start(TALUS_CMAKE, {"--install", TALUS_BUILD_DIR, "--prefix", prefix.string()},
                         prefix / "install.log")),
            0)
      << read_text(prefix / "install.log");
  const fs::path share = fs::canonical(prefix) / "share" / "talus";
  for (const char* name : {"plot_report.py", "plot_ensemble.py", "plot_calibration.py"})
    EXPECT_EQ(read_text(share / name), read_text(fs::path(TALUS_SOURCE_DIR) / "share" / name));
  EXPECT_EQ(fs::file_size(share / "paper-values.json"),
            fs::file_size(fs::path(TALUS_SOURCE_DIR) / "data" / "paper-values.json"));

  // a python that says which script it was given, and draws nothing.
  const fs::path python = prefix / "python";
  std::ofstream(python) << "#!/bin/sh\nprintf '%s\\n' \"$1\" >> '"
                        << (prefix / "python.log").string() << "'\n";
  fs::permissions(python, fs::perms::owner_all);
  std::ofstream(prefix / "small.toml") << talus::testing::small_flume_toml(0.1);

  const auto outside = [&] {
    if (::chdir(prefix.c_str()) != 0) _exit(126);
    ::unsetenv("TALUS_SHARE_DIR");
    ::setenv("TALUS_PYTHON", python.c_str(), 1);
  };
  const int code = finish(start((prefix / "bin" / "talus").string(),
                                {"run", "small.toml", "--out", "run", "--threads", "1"},
                                prefix / "run.log", outside));
  ASSERT_EQ(code, 0) << read_text(prefix / "run.log");
  // `-c` (the check for matplotlib), then the installed report script.
  EXPECT_EQ(read_text(prefix / "python.log"), "-c\n" + (share / "plot_report.py").string() + "\n");
  EXPECT_TRUE(fs::exists(prefix / "run" / "summary.json"));  // with the installed paper values
}

}  // namespace
