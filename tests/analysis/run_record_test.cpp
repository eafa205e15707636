#include "analysis/run_record.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/csv_table.h"

namespace talus::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// run.json as a talus flume run writes it, the keys the report reads.
json good_run() {
  return {
      {"test", "L44-H15-a40-barrier"},
      {"grains", 3210},
      {"sample_mass_kg", 13.4},
      {"d50_m", 0.015},
      {"flow_window", {{"upstream_near_m", 0.3}, {"upstream_far_m", 0.45}}},
      {"barriers",
       {{{"name", "barrier1"}, {"x_m", 1.2}, {"height_m", 0.1}}, {{"name", "end"}, {"x_m", 2.0}}}},
      {"scenario",
       {{"scenario", {{"kind", "flume"}}},
        {"flume", {{"slope_deg", 40.0}, {"width", 0.3}}},
        {"grain", {{"shape", "dyad"}}},
        {"report",
         {{"smoothing_lambda", nullptr}, {"smoothing_df", 40.0}, {"residual_window", 0.3}}}}}};
}

fs::path folder_with(const std::string& name, const json& run) {
  const fs::path dir = fs::temp_directory_path() / "talus_run_record_test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << run.dump(2);
  return dir;
}

// the message of the io::InputError that reading `dir` throws; empty when none.
std::string input_error(const fs::path& dir) {
  try {
    read_run_record(dir);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunRecord, AGoodRunGivesEveryField) {
  const RunRecord r = read_run_record(folder_with("good", good_run()));
  EXPECT_EQ(r.test, "L44-H15-a40-barrier");
  EXPECT_EQ(r.grains, 3210);
  EXPECT_DOUBLE_EQ(r.sample_mass_kg, 13.4);
  EXPECT_EQ(r.grain_shape, "dyad");
  EXPECT_FALSE(r.report.smoothing_lambda.has_value());  // null: unset
  EXPECT_EQ(r.report.smoothing_df, 40.0);
  EXPECT_EQ(r.report.residual_window, 0.3);
  ASSERT_EQ(r.barriers.size(), 2u);
  EXPECT_EQ(r.barriers[0].name, "barrier1");
  EXPECT_DOUBLE_EQ(r.barriers[0].geometry.at("height_m").get<double>(), 0.1);
  EXPECT_EQ(r.barriers[1].name, "end");
  EXPECT_DOUBLE_EQ(r.d50_m.get(), 0.015);
  EXPECT_DOUBLE_EQ(r.reported_d50_m.get(), 0.015);
  EXPECT_DOUBLE_EQ(r.slope_deg.get(), 40.0);
  EXPECT_DOUBLE_EQ(r.width_m.get(), 0.3);
  EXPECT_DOUBLE_EQ(r.flow_window_m.get(), 0.45 - 0.3);
}

TEST(RunRecord, OlderRunsTakeThePapersWindowAndNoBarriers) {
  json run = good_run();
  run.erase("flow_window");
  run["barriers"] = json::array({{{"name", "end"}}});  // the end wall alone
  run["scenario"].erase("scenario");                   // before scenario.kind: a flume run
  run["scenario"].erase("report");
  run["scenario"]["grain"]["shape"] = 3;  // not a string: no shape
  const RunRecord r = read_run_record(folder_with("older", run));
  EXPECT_DOUBLE_EQ(r.flow_window_m.get(), 0.1);
  EXPECT_TRUE(r.barriers.empty());
  EXPECT_FALSE(r.report.smoothing_df.has_value());
  EXPECT_FALSE(r.report.residual_window.has_value());
  EXPECT_EQ(r.grain_shape, "");
}

TEST(RunRecord, AMissingOrMistypedKeyNamesTheFileAndTheKey) {
  for (const char* key : {"test", "grains", "sample_mass_kg"}) {
    json run = good_run();
    run.erase(key);
    const fs::path dir = folder_with(std::string("missing_") + key, run);
    EXPECT_EQ(input_error(dir), (dir / "run.json").string() + ": no /" + key);
  }
  json run = good_run();
  run["grains"] = "many";
  fs::path dir = folder_with("mistyped", run);
  EXPECT_EQ(input_error(dir),
            (dir / "run.json").string() + ": /grains has the wrong type (\"many\")");
  run = good_run();
  run["sample_mass_kg"] = nullptr;  // null reads as missing
  dir = folder_with("null", run);
  EXPECT_EQ(input_error(dir), (dir / "run.json").string() + ": no /sample_mass_kg");
}

TEST(RunRecord, TheFlowKeysFailOnlyWhenAskedFor) {
  json run = good_run();
  run.erase("d50_m");
  run["scenario"]["flume"]["width"] = "wide";
  const fs::path dir = folder_with("flow_keys", run);
  const RunRecord r = read_run_record(dir);  // a run without a flow window reports
  EXPECT_TRUE(std::isnan(r.reported_d50_m.get()));
  try {
    r.d50_m.get();
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "run.json").string() + ": no /d50_m");
  }
  try {
    r.width_m.get();
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), (dir / "run.json").string() +
                                         ": /scenario/flume/width has the wrong type (\"wide\")");
  }
  EXPECT_DOUBLE_EQ(r.slope_deg.get(), 40.0);
}

TEST(RunRecord, NoFolderAnotherKindOrNoObjectIsRefused) {
  const fs::path none = fs::temp_directory_path() / "talus_run_record_test" / "nonexistent";
  EXPECT_NE(input_error(none).find("run.json: cannot be opened"), std::string::npos);
  json run = good_run();
  run["scenario"]["scenario"]["kind"] = "box";
  fs::path dir = folder_with("box", run);
  EXPECT_EQ(input_error(dir),
            (dir / "run.json").string() + ": a \"box\" run; talus report reads flume runs");
  dir = folder_with("array", json::array({1, 2}));
  EXPECT_EQ(input_error(dir), (dir / "run.json").string() + ": not a json object");
}

}  // namespace
}  // namespace talus::analysis
