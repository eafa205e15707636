// a second scenario kind, for tests only, beside the flume: its table holds the shared keys and
// rules and its own, and none of the flume's. a flume key in its file is an unknown key.
#include <gtest/gtest.h>

#include <any>
#include <string>

#include "kinds/kinds.h"
#include "scenario/key_makers.h"
#include "scenario/key_rules.h"
#include "scenario/keys.h"
#include "scenario/kind_table.h"
#include "scenario/scenario_file.h"
#include "support/drop_kind.h"

namespace talus::scenario {
namespace {

using testing::drop_table;
using testing::DropSections;

bool flume_section(const std::string& key) {
  for (const char* section : {"flume.", "walls.", "sample.", "settling."})
    if (key.rfind(section, 0) == 0) return true;
  return false;
}

class SecondKind : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    kinds::add_known_kinds();
    add_kind_table(drop_table());
  }
};

TEST_F(SecondKind, SeesNoneOfTheFlumesKeys) {
  int flume_keys = 0;
  for (const Key& k : scenario_keys("flume")) flume_keys += flume_section(k.name);
  EXPECT_GT(flume_keys, 30);  // the flume's are there, in its own table
  for (const Key& k : scenario_keys("drop")) EXPECT_FALSE(flume_section(k.name)) << k.name;
  EXPECT_NE(find_key("drop.height", "drop"), nullptr);
  EXPECT_NE(find_key("grain.d50", "drop"), nullptr);  // the shared ones are
  EXPECT_EQ(find_key("drop.height", "flume"), nullptr);
  EXPECT_EQ(defaults_toml("drop").find("[sample]"), std::string::npos);
}

TEST_F(SecondKind, SeesNoneOfTheFlumesRules) {
  for (const KeyRule& rule : key_rules("drop"))
    for (const std::string& key : rule.keys) EXPECT_FALSE(flume_section(key)) << rule.holds;
  EXPECT_LT(key_rules("drop").size(), key_rules("flume").size());
  EXPECT_EQ(key_rules_text("drop").find("the gate inside the flume"), std::string::npos);
  EXPECT_NE(key_rules_text("flume").find("the gate inside the flume"), std::string::npos);
}

TEST_F(SecondKind, ReadsItsFileAndRefusesAFlumeKey) {
  const ScenarioSpec s =
      parse_scenario("[scenario]\nkind = \"drop\"\n[drop]\nheight = 0.3\n[grain]\nd_min = 0.012\n",
                     "drop.toml", {"run.flow_time=0.5"});
  EXPECT_EQ(s.scenario.kind, "drop");
  EXPECT_DOUBLE_EQ(std::any_cast<DropSections>(s.sections).height, 0.3);
  EXPECT_DOUBLE_EQ(s.grain.d_min, 0.012);
  EXPECT_DOUBLE_EQ(s.run.flow_time, 0.5);
  // a sample the flume would refuse (taller than its walls) is no concern of this kind: its
  // section is not one here.
  try {
    parse_scenario("[scenario]\nkind = \"drop\"\n[sample]\nheight = 9\n", "drop.toml");
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key, "sample");
    EXPECT_NE(std::string(e.what()).find("unknown key 'sample'"), std::string::npos) << e.what();
  }
  try {
    parse_scenario("[scenario]\nkind = \"drop\"\n", "drop.toml", {"flume.slope_deg=30"});
    FAIL() << "no error";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key, "flume.slope_deg");
  }
  // the flume still reads it.
  EXPECT_THROW(parse_scenario("[sample]\nheight = 9\n", "flume.toml"), ScenarioError);
  EXPECT_DOUBLE_EQ(std::any_cast<DropSections>(spec_from_json(resolved_json(s)).sections).height,
                   0.3);
}

}  // namespace
}  // namespace talus::scenario
