// the rules between keys: each one broken by a scenario a person could type, refused with a
// message that names the keys and their values; every rule in the table has its case here.
#include "scenario/key_rules.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <vector>

#include "scenario/scenario_file.h"

namespace {

using talus::scenario::key_rules;
using talus::scenario::parse_scenario;
using talus::scenario::ScenarioError;

struct Broken {
  const char* toml;
  const char* rule;                // the `holds` text of the rule it breaks
  const char* key;                 // the key blamed
  std::vector<const char*> named;  // what the message must hold besides: keys, values
};

const std::vector<Broken> broken = {
    {"[grain]\nd_min = 0.03\n",
     "grain.d_min <= grain.d_max",
     "grain.d_min",
     {"grain.d_min = 0.03 m", "grain.d_max = 0.02 m"}},
    {"[grain.psd]\ndiameters = [0.01, 0.02]\npassing_percent = [0, 50, 100]\n",
     "a grading table of two or more rows, diameters increasing, passing from 0 % to 100 %",
     "grain.psd.diameters",
     {"2 values of grain.psd.diameters", "3 of grain.psd.passing_percent"}},
    {"[grain.psd]\ndiameters = [0.01, 0.015, 0.02]\npassing_percent = [0, 60, 50]\n",
     "a grading table of two or more rows, diameters increasing, passing from 0 % to 100 %",
     "grain.psd.passing_percent",
     {"grain.psd.passing_percent[2] = 50 %", "after 60 %"}},
    {"[grain]\nd50 = 0.03\n",
     "grain.d50 (or its unset value) inside the grading",
     "grain.d50",
     {"grain.d50 = 0.03 m", "grain.d_min = 0.01 m", "grain.d_max = 0.02 m"}},
    {"[grain]\nd_min = 0.02\nd_max = 0.04\n",
     "grain.d50 (or its unset value) inside the grading",
     "grain.d50",
     {"grain.d50 is unset", "0.015 m", "grain.d_min = 0.02 m"}},
    {"[sample]\nunit_weight = 27000\n",
     "a porosity 1 - sample.unit_weight / grain.unit_weight in (0, 1)",
     "sample.unit_weight",
     {"sample.unit_weight = 27000 N/m^3", "grain.unit_weight = 26500 N/m^3", "-0.0189"}},
    {"[flume]\nlength = 1e301\nheight = 1e300\n[sample]\nlength = 1e300\n",
     "from 1 to 1e8 grains in the sample (eq. 6)",
     "sample.length",
     {"sample.length = 1e+300 m", "flume.width = 0.3 m", "sample.unit_weight = 13500 N/m^3",
      "D50 = 0.015 m", "grain.unit_weight = 26500 N/m^3"}},
    {"[sample]\nlength = 0.021\nheight = 0.021\nunit_weight = 100\n[flume]\nwidth = 0.021\n",
     "from 1 to 1e8 grains in the sample (eq. 6)",
     "sample.length",
     {"holds 0.0"}},
    {"[sample]\ngate_position = 2.5\n",
     "the gate inside the flume",
     "sample.gate_position",
     {"sample.gate_position = 2.5 m", "flume.length = 2.19 m"}},
    {"[sample]\nlength = 2.5\n",
     "the gate inside the flume",
     "sample.length",
     {"sample.length = 2.5 m", "flume.length = 2.19 m"}},
    {"[sample]\nheight = 0.4\n",
     "the sample box, sample.length x sample.height behind the gate, no taller than flume.height",
     "sample.height",
     {"sample.height = 0.4 m", "flume.height = 0.35 m"}},
    {"[sample]\ngate_position = 0.1\n",
     "the sample box, sample.length x sample.height behind the gate, no taller than flume.height",
     "sample.gate_position",
     {"sample.length = 0.44 m", "sample.height = 0.15 m", "sample.gate_position = 0.1 m",
      "0.66 m tall", "flume.height = 0.35 m"}},
    {"[grain]\nd_max = 0.16\n",
     "the largest grain smaller than the gate's distance, flume.width and sample.height",
     "grain.d_max",
     {"grain.d_max = 0.16 m", "sample.height = 0.15 m"}},
    {"[flume]\nwidth = 0.015\n[grain]\nd_max = 0.016\n",
     "the largest grain smaller than the gate's distance, flume.width and sample.height",
     "grain.d_max",
     {"grain.d_max = 0.016 m", "flume.width = 0.015 m"}},
    {"[grain.psd]\ndiameters = [0.01, 0.2]\npassing_percent = [0, 100]\n",
     "the largest grain smaller than the gate's distance, flume.width and sample.height",
     "grain.psd.diameters",
     {"grain.psd.diameters = 0.2 m", "sample.height = 0.15 m"}},
    {"[flume]\nsegment_count = 8\n",
     "the end wall's segments within flume.height",
     "flume.segment_count",
     {"flume.segment_count = 8", "flume.segment_height = 0.05 m", "flume.height = 0.35 m"}},
    {"[flume.barriers]\nx = [1.0, 1.5]\nheight = [0.1]\n",
     "one value of each barrier list per barrier",
     "flume.barriers.height",
     {"1 values of flume.barriers.height for 2 barriers", "flume.barriers.x has 2 values"}},
    {"[flume.barriers]\nx = [0.3]\nheight = [0.1]\n",
     "each barrier's foot and top a grain clear of the gate and the end wall, feet increasing",
     "flume.barriers.x",
     {"flume.barriers.x[0] = 0.3 m", "sample.length = 0.44 m"}},
    {"[flume.barriers]\nx = [2.0]\nheight = [0.3]\ninclination_deg = [30]\n",
     "each barrier's foot and top a grain clear of the gate and the end wall, feet increasing",
     "flume.barriers.x",
     {"flume.barriers.x[0] = 2 m", "its top at x = 2.52 m", "flume.length = 2.19 m"}},
    {"[flume.barriers]\nx = [1.5, 1.2]\nheight = [0.1, 0.1]\n",
     "each barrier's foot and top a grain clear of the gate and the end wall, feet increasing",
     "flume.barriers.x",
     {"flume.barriers.x[1] = 1.2 m after 1.5 m"}},
    {"[flume.barriers]\nx = [1.0]\nheight = [0.4]\n",
     "each barrier's height in (0, flume.height]",
     "flume.barriers.height",
     {"flume.barriers.height[0] = 0.4 m", "flume.height = 0.35 m"}},
    {"[flume.barriers]\nx = [1.0]\nheight = [0.1]\nsegment_count = [3]\n",
     "each barrier's segments whole and within its face",
     "flume.barriers.segment_count",
     {"flume.barriers.segment_count[0] = 3", "flume.segment_height = 0.05 m",
      "flume.barriers.height[0] = 0.1 m"}},
    {"[run]\nflow_time = 0.0015\n",
     "run.flow_time a whole number of run.sampling_interval",
     "run.flow_time",
     {"run.flow_time = 0.0015 s", "run.sampling_interval = 0.001 s"}},
    {"[run]\nsampling_interval = 2\nflow_time = 4\n",
     "run.sampling_interval <= settling.max_time",
     "run.sampling_interval",
     {"run.sampling_interval = 2 s", "settling.max_time = 1 s"}},
    {"[report]\nresidual_window = 0.0005\n",
     "report.residual_window >= run.sampling_interval",
     "report.residual_window",
     {"report.residual_window = 0.0005 s", "run.sampling_interval = 0.001 s"}},
    {"[[flume.obstacles]]\nname = \"a\"\ncentre = [1, 0.15]\nsize = [0.1, 0.1, 0.04]\n",
     "each obstacle named once, a box with three numbers of centre and size, an stl with its "
     "file, rotation_deg and offset three numbers or unset",
     "flume.obstacles",
     {"flume.obstacles[0].centre = [1, 0.15]", "three numbers"}},
    {"[[flume.obstacles]]\nname = \"a\"\ntype = \"stl\"\nfile = \"no-such.stl\"\n",
     "each stl obstacle's file readable and closed (each edge shared by exactly two facets)",
     "flume.obstacles",
     {"flume.obstacles[0].file = \"no-such.stl\"", "cannot read the stl file"}},
    {"[[flume.obstacles]]\nname = \"a\"\ncentre = [1, 0.15, 0.01]\nsize = [0.1, 0.1, 0.04]\n",
     "each obstacle's bounding box on or above the base and between the sides and ends",
     "flume.obstacles",
     {"flume.obstacles[0].centre", "[-0.01, 0.03] m", "outside the flume"}},
    {"[[flume.obstacles]]\nname = \"a\"\ncentre = [0.4, 0.15, 0.02]\nsize = [0.1, 0.1, 0.04]\n",
     "each obstacle's bounding box clear of the sample box behind the gate",
     "flume.obstacles",
     {"flume.obstacles[0].centre", "[0.35, 0.45] x", "overlaps the sample box", "[0, 0.44]"}},
    {"[[flume.nets]]\nname = \"n\"\nx = 1.5\nstrain = [0.01, 0.1]\nstress = [2e8, 1e8]\n",
     "one net, named, its foot x set, as many stresses as strains, its wire curve one the law "
     "runs (strains increasing, stresses never decreasing)",
     "flume.nets",
     {"flume.nets[0].stress[1] = 1e+08 Pa", "stresses must not decrease"}},
    {"[[flume.nets]]\nname = \"n\"\nx = 2.1\ninclination_deg = 45\n",
     "the net's face between the gate and the end wall, no higher than the flume",
     "flume.nets",
     {"flume.nets[0].x = 2.1 m", "top edge at x = 2.25", "flume.length = 2.19 m"}},
    {"[[flume.nets]]\nname = \"n\"\nx = 1.5\nnode_diameter = 0.04\n",
     "the net's mesh fitted to the flume: 3 rows or more of twists on its face, its nodes "
     "smaller than its fitted opening and twist",
     "flume.nets",
     {"flume.nets[0].node_diameter = 0.04 m", "smaller than the mesh"}},
    {"[report]\nsmoothing_lambda = 1e-4\nsmoothing_df = 40\n",
     "at most one of report.smoothing_lambda and report.smoothing_df",
     "report.smoothing_df",
     {"report.smoothing_df = 40", "report.smoothing_lambda = 0.0001"}},
};

// the first rule a scenario breaks, by its words.
std::string broken_rule(const talus::scenario::ScenarioSpec& spec) {
  for (const auto& rule : key_rules())
    if (rule.check(spec)) return rule.holds;
  return "";
}

TEST(KeyRules, EachContradictionIsRefusedNamingTheKeysAndValues) {
  for (const Broken& b : broken) {
    SCOPED_TRACE(b.toml);
    try {
      parse_scenario(b.toml, "case.toml");
      ADD_FAILURE() << "accepted";
    } catch (const ScenarioError& e) {
      EXPECT_EQ(e.key, b.key);
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(std::string("case.toml: ") + b.key + ": ", 0), 0u) << message;
      for (const char* part : b.named) EXPECT_NE(message.find(part), std::string::npos) << message;
    }
  }
}

TEST(KeyRules, EveryRuleHasACaseAndEachCaseBlamesOneOfItsRulesKeys) {
  std::set<std::string> covered;
  for (const Broken& b : broken) {
    SCOPED_TRACE(b.rule);
    const talus::scenario::KeyRule* named = nullptr;
    for (const auto& rule : key_rules())
      if (rule.holds == b.rule) named = &rule;
    ASSERT_NE(named, nullptr);
    EXPECT_NE(std::find(named->keys.begin(), named->keys.end(), b.key), named->keys.end());
    covered.insert(b.rule);
  }
  for (const auto& rule : key_rules()) EXPECT_TRUE(covered.count(rule.holds)) << rule.holds;
}

TEST(KeyRules, TheShippedScenariosAndTheDefaultsBreakNone) {
  const talus::scenario::ScenarioSpec defaults;
  EXPECT_EQ(broken_rule(defaults), "");
  for (const char* name : {"L44-H15-a40", "L34-H15-a45", "L44-H20-a40", "L44-H15-a40-barrier",
                           "L44-H15-a40-two-barriers", "L44-H15-a40-obstacle"}) {
    const auto spec =
        talus::scenario::load_scenario(std::string(TALUS_SCENARIO_DIR) + "/" + name + ".toml");
    EXPECT_EQ(broken_rule(spec), "") << name;
  }
}

TEST(KeyRules, AnOverrideThatContradictsTheFileIsRefusedAsFromTheCommandLine) {
  try {
    parse_scenario("[run]\nflow_time = 1.0\n", "case.toml", {"run.sampling_interval=0.3"});
    ADD_FAILURE() << "accepted";
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key, "run.flow_time");
    EXPECT_NE(std::string(e.what()).find("case.toml with --set"), std::string::npos) << e.what();
  }
}

}  // namespace
