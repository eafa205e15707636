#include "io/share_dir.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace talus::io {
namespace {

namespace fs = std::filesystem;

fs::path temp_root() {
  const fs::path root = fs::temp_directory_path() / "talus_share_dir_test";
  fs::create_directories(root);
  return root;
}

// a share folder as installed: the three scripts and the paper's values side by side, less
// the file named `without`.
fs::path make_share(const fs::path& dir, const std::string& without = "") {
  fs::remove_all(dir);
  fs::create_directories(dir);
  for (const char* name :
       {"plot_report.py", "plot_ensemble.py", "plot_calibration.py", "paper-values.json"})
    if (name != without) std::ofstream(dir / name) << "\n";
  return dir;
}

std::string message(const ShareSearch& search) {
  try {
    share_dir(search);
  } catch (const PythonError& e) {
    return e.what();
  }
  return "no error";
}

const fs::path source = TALUS_SOURCE_DIR;

TEST(ShareDir, TheVariableIsUsedAloneAndALackingOneIsAnError) {
  const fs::path given = make_share(temp_root() / "given");
  ShareSearch search{given, std::nullopt, source};
  EXPECT_EQ(share_dir(search).scripts, given);
  EXPECT_EQ(share_dir(search).data, given);
  // lacking a script it is an error naming the file, though the source tree would serve.
  make_share(given, "plot_ensemble.py");
  const std::string what = message(search);
  EXPECT_NE(what.find("TALUS_SHARE_DIR=" + given.string() + " (no " +
                      (given / "plot_ensemble.py").string() + ")"),
            std::string::npos)
      << what;
}

TEST(ShareDir, AnInstalledTreeBesideTheBinaryComesBeforeTheSourceTree) {
  const fs::path prefix = temp_root() / "prefix";
  const fs::path installed = make_share(prefix / "share" / "talus");
  const ShareSearch search{std::nullopt, prefix / "bin" / "talus", source};
  EXPECT_EQ(share_dir(search).scripts, installed);
  EXPECT_EQ(share_dir(search).data, installed);
  // one that lacks the paper's values is passed over for the source tree.
  make_share(installed, "paper-values.json");
  EXPECT_EQ(share_dir(search).scripts, source / "share");
  EXPECT_EQ(share_dir(search).data, source / "data");
}

TEST(ShareDir, NothingFoundListsEveryCandidateAndItsMissingFile) {
  const fs::path prefix = temp_root() / "bare";
  fs::remove_all(prefix);
  const fs::path gone = temp_root() / "no_source";
  const std::string what = message({std::nullopt, prefix / "bin" / "talus", gone});
  EXPECT_NE(what.find((prefix / "share" / "talus").string() + ", beside the binary " +
                      (prefix / "bin" / "talus").string() + " (no " +
                      (prefix / "share" / "talus" / "plot_report.py").string() + ")"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("the source tree " + gone.string() + " (no " +
                      (gone / "share" / "plot_report.py").string() + ")"),
            std::string::npos)
      << what;
  EXPECT_NE(what.find("set TALUS_SHARE_DIR"), std::string::npos) << what;
  EXPECT_NE(message({}).find("(nothing: no executable path, no source tree)"), std::string::npos);
}

TEST(ShareDir, FromTheEnvironmentThisBinaryAndItsSourceTree) {
  const ShareSearch search = share_search_from_environment();
  ASSERT_TRUE(search.executable);
  EXPECT_EQ(search.executable->filename(), "io_tests");
  EXPECT_EQ(search.source_dir, source);
  // the test binary is not installed: without TALUS_SHARE_DIR (whatever this shell sets) the
  // files come from the source tree.
  ShareSearch unset = search;
  unset.talus_share_dir.reset();
  EXPECT_EQ(share_dir(unset).scripts, source / "share");
  EXPECT_TRUE(fs::exists(share_dir(unset).scripts / "plot_report.py"));
}

}  // namespace
}  // namespace talus::io
