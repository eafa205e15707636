#include "io/csv_table.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace talus::io {
namespace {

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "talus_csv_table_test";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path;
}

TEST(CsvTable, BadRowNamesFileAndLine) {
  const auto path = temp_file("bad_row.csv", "t,F1\n0.001,1\n0.002,x\n");
  try {
    read_csv(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad_row.csv:3:"), std::string::npos) << what;
    EXPECT_NE(what.find("'x'"), std::string::npos) << what;
  }
  const auto short_row = temp_file("short_row.csv", "t,F1\r\n0.001,1\r\n\r\n0.003\r\n");
  try {
    read_csv(short_row);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("short_row.csv:4:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_csv(temp_file("empty.csv", "")), InputError);
  EXPECT_THROW(read_csv(temp_file("twice.csv", "t,F1,F1\n")), InputError);
  EXPECT_THROW(read_csv(temp_file("nan.csv", "t\nnan\n")), InputError);
  EXPECT_THROW(read_csv("/nonexistent/wall_forces.csv"), InputError);
}

TEST(CsvTable, ReadsColumnsByName) {
  const CsvTable table = read_csv(temp_file("good.csv", "t, a ,b\n1,2,3\n4,5e-1,-6\n"));
  EXPECT_EQ(table.rows(), 2u);
  EXPECT_TRUE(table.has("a"));
  EXPECT_DOUBLE_EQ(table.column("a")[1], 0.5);
  EXPECT_DOUBLE_EQ(table.column("b")[1], -6);
  EXPECT_THROW(table.column("c"), InputError);
}

}  // namespace
}  // namespace talus::io
