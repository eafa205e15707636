#include "io/python.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace talus::io {
namespace {

namespace fs = std::filesystem;

fs::path temp_root() {
  const fs::path root = fs::temp_directory_path() / "talus_python_test";
  fs::create_directories(root);
  return root;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(PythonSearch, ListsEveryInterpreterTried) {
  const fs::path bin = temp_root() / "fake_bin";
  fs::create_directories(bin);
  write(bin / "python3", "#!/bin/sh\nexit 1\n");  // a python3 without matplotlib
  fs::permissions(bin / "python3", fs::perms::owner_all);
  PythonSearch search;
  search.path_variable = "/nonexistent/bin:" + bin.string();
  search.fallback = "/nonexistent/usr/bin/python3";
  try {
    find_python(search);
    FAIL() << "no error";
  } catch (const PythonError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((bin / "python3").string() + " (cannot import matplotlib)"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("/nonexistent/usr/bin/python3 (not found)"), std::string::npos) << what;
    EXPECT_NE(what.find("TALUS_PYTHON"), std::string::npos) << what;
  }
  // with a working fallback, the broken one on PATH is passed over.
  search.fallback = "/usr/bin/python3";
  EXPECT_EQ(find_python(search), "/usr/bin/python3");
  // an explicit TALUS_PYTHON is used alone: broken, it is an error, not a fallback.
  search.talus_python = (bin / "python3").string();
  EXPECT_THROW(find_python(search), PythonError);
  search.talus_python = "/usr/bin/python3";
  EXPECT_EQ(find_python(search), "/usr/bin/python3");
}

TEST(ShellQuoted, ClosesEscapesAndReopensAroundAQuote) {
  EXPECT_EQ(shell_quoted("a b'c"), "'a b'\\''c'");
}

}  // namespace
}  // namespace talus::io
