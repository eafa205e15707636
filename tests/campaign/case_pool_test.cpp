// a case folder's state against the case: a run of the same scenario counts even when it was
// made before a key was added (that key then holds its default); one of another scenario is
// refused naming the key.
#include "campaign/case_pool.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "runner/output_files.h"
#include "scenario/keys.h"

namespace {

namespace fs = std::filesystem;
using talus::campaign::Case;
using talus::campaign::CaseState;

fs::path case_folder(const char* name, const nlohmann::json& scenario) {
  const fs::path dir = fs::temp_directory_path() / "talus-case-pool" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "run.json") << nlohmann::json{{"scenario", scenario}}.dump();
  std::ofstream(dir / "summary.json") << "{}";
  return dir;
}

TEST(CaseState, ARunMadeBeforeAKeyExistedCountsWhenTheKeyHoldsItsDefault) {
  Case c;
  nlohmann::json older = talus::scenario::resolved_json(c.spec);
  older["run"].erase("sort_interval");  // as a talus without that key wrote it
  EXPECT_EQ(talus::campaign::case_state(case_folder("older", older), c), CaseState::finished);
  c.spec.run.sort_interval = 7;  // the case asks for a value other than the default
  try {
    talus::campaign::case_state(case_folder("older", older), c);
    ADD_FAILURE() << "accepted";
  } catch (const talus::runner::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.sort_interval = 1000 where the sweep's case has 7"),
              std::string::npos)
        << e.what();
  }
}

TEST(CaseState, ARunOfAnotherScenarioIsRefusedNamingTheKey) {
  Case c;
  nlohmann::json other = talus::scenario::resolved_json(c.spec);
  other["flume"]["slope_deg"] = 35.0;
  try {
    talus::campaign::case_state(case_folder("other", other), c);
    ADD_FAILURE() << "accepted";
  } catch (const talus::runner::OutputError& e) {
    EXPECT_NE(std::string(e.what()).find("flume.slope_deg = 35.0 where the sweep's case has 40.0"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
