// the cases of ensembles and sweep files: the grid's product in the file's order, ranges, seeds,
// folders, and errors that name the file, the line and the key before anything runs.
#include "campaign/case_plan.h"

#include <gtest/gtest.h>

#include <any>
#include <filesystem>
#include <fstream>

#include "flume/spec.h"
#include "scenario/keys.h"
#include "support/drop_kind.h"
#include "support/small_flume.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;

class CasePlan : public ::testing::Test {
 protected:
  void SetUp() override {
    // a folder of each test's own: ctest -j runs the tests of this suite at once.
    dir = fs::temp_directory_path() /
          (std::string("talus-case-plan-") +
           ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "small.toml") << talus::testing::small_flume_toml() << "seed = 7\n";
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path sweep(const std::string& text) {
    std::ofstream(dir / "sweep.toml") << "scenario = \"small.toml\"\n" << text;
    return dir / "sweep.toml";
  }
  std::string error_of(const std::string& text) {
    try {
      read_sweep(sweep(text), {});
    } catch (const scenario::ScenarioError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir;
};

TEST(RangeValues, IncludeTheEndAndPrintShort) {
  const std::vector<double> v = range_values(0.14, 0.44, 0.05);
  ASSERT_EQ(v.size(), 7u);
  EXPECT_EQ(v[2], 0.24);  // not 0.24000000000000002
  EXPECT_EQ(v.back(), 0.44);
  EXPECT_EQ(range_values(30, 45, 5), (std::vector<double>{30, 35, 40, 45}));
  EXPECT_EQ(range_values(1, 1, 0.5), (std::vector<double>{1}));
}

TEST_F(CasePlan, AnEnsembleTakesTheScenarioSeedAndTheNext) {
  const Plan plan = ensemble_plan(dir / "small.toml", {"contact.restitution=0.5"}, 3);
  ASSERT_EQ(plan.cases.size(), 3u);
  EXPECT_EQ(plan.first_seed, 7);
  EXPECT_EQ(plan.cases[2].seed, 9);
  EXPECT_EQ(plan.cases[2].spec.run.seed, 9);
  EXPECT_EQ(plan.cases[0].spec.contact.restitution, 0.5);
  EXPECT_EQ(plan.cases[1].name(), "cases/seed8");
  EXPECT_THROW(ensemble_plan(dir / "small.toml", {"run.seed=3"}, 2), scenario::ScenarioError);
  EXPECT_THROW(ensemble_plan(dir / "small.toml", {}, 0), scenario::ScenarioError);
}

TEST_F(CasePlan, TheGridIsTheProductOfItsKeysInTheFilesOrder) {
  const Plan plan =
      read_sweep(sweep("seeds = 2\n[set]\nrun.flow_time = 0.05\n"
                       "[grid]\nsample.length = { from = 0.06, to = 0.10, step = 0.02 }\n"
                       "flume.slope_deg = [35, 45]\n"),
                 {"contact.restitution=0.6"});
  ASSERT_EQ(plan.points.size(), 6u);
  ASSERT_EQ(plan.cases.size(), 12u);
  EXPECT_EQ(plan.points[0].label, "sample.length=0.06,flume.slope_deg=35");
  EXPECT_EQ(plan.points[5].label, "sample.length=0.1,flume.slope_deg=45");
  const Case& c = plan.cases[3];  // point 1 (0.06, 45), second seed
  EXPECT_EQ(c.name(), "cases/sample.length=0.06,flume.slope_deg=45/seed8");
  EXPECT_EQ(flume::sections(c.spec).sample.length, 0.06);
  EXPECT_EQ(flume::sections(c.spec).flume.slope_deg, 45);
  EXPECT_EQ(c.spec.run.flow_time, 0.05);       // [set]
  EXPECT_EQ(c.spec.contact.restitution, 0.6);  // --set
  EXPECT_EQ(c.spec.run.seed, 8);
}

TEST_F(CasePlan, BadSweepsAreRefusedNamingTheKeyAndLine) {
  EXPECT_NE(error_of("[grid]\nflume.slop_deg = [30]\n")
                .find("sweep.toml:3:18: unknown key "
                      "'flume.slop_deg' (did you mean "
                      "'flume.slope_deg'?"),
            std::string::npos)
      << error_of("[grid]\nflume.slop_deg = [30]\n");
  EXPECT_NE(error_of("[grid]\nflume.slope_deg = [30, 95]\n").find("sweep.toml:3:24"),
            std::string::npos)
      << error_of("[grid]\nflume.slope_deg = [30, 95]\n");
  EXPECT_NE(error_of("[grid]\nflume.slope_deg = { from = 30, to = 45, step = 0 }\n")
                .find("needs step > 0"),
            std::string::npos);
  EXPECT_NE(error_of("[grid]\nrun.seed = [1, 2]\n").find("run.seed is set per case"),
            std::string::npos);
  EXPECT_NE(error_of("seed = 3\n").find("unknown sweep key 'seed'"), std::string::npos);
  EXPECT_NE(error_of("seeds = 0\n").find("seeds = 0"), std::string::npos);
  // a point whose keys contradict each other: the case is named.
  EXPECT_NE(error_of("[grid]\nsample.length = [0.2]\n").find("case cases/sample.length=0.2/seed7"),
            std::string::npos)
      << error_of("[grid]\nsample.length = [0.2]\n");
}

TEST_F(CasePlan, PlansAreCheckedWholeBeforeAnythingIsEnumerated) {
  // one value twice, in one spelling or two: two cases would share a folder.
  EXPECT_NE(error_of("[grid]\nflume.slope_deg = [30, 35, 30]\n")
                .find("grid flume.slope_deg: the value 30 is given twice"),
            std::string::npos)
      << error_of("[grid]\nflume.slope_deg = [30, 35, 30]\n");
  EXPECT_NE(error_of("[grid]\ncontact.restitution = [0.3, 0.30]\n").find("given twice"),
            std::string::npos);
  EXPECT_NE(error_of("[grid]\ncontact.damping_mass = [\"body\", \"body\"]\n").find("given twice"),
            std::string::npos);
  // a step a few zeros too small: refused with its count, at once.
  const std::string tiny = "[grid]\nflume.slope_deg = { from = 30, to = 45, step = 1e-7 }\n";
  EXPECT_NE(error_of(tiny).find("1.5e+08 values, more than a plan may hold (1000000 cases)"),
            std::string::npos)
      << error_of(tiny);
  // a product over the bound, each axis within it.
  const std::string wide =
      "seeds = 1000\n[grid]\nflume.slope_deg = { from = 30, to = 45, step = 0.01 }\n";
  EXPECT_NE(error_of(wide).find("the grid makes 1.5e+06 cases (1501 values of flume.slope_deg x "
                                "1000 seeds)"),
            std::string::npos)
      << error_of(wide);
}

// a sweep over another kind than the flume: its keys are looked up in that kind's table alone,
// so its own are known and the flume's are not.
TEST(SecondKindPlan, ASweepOfAnotherKindTakesItsKeysAndRefusesTheFlumes) {
  scenario::add_kind_table(talus::testing::drop_table());
  const fs::path dir = fs::temp_directory_path() / "talus-case-plan-second-kind";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "drop.toml") << "[scenario]\nkind = \"drop\"\n";
  std::ofstream(dir / "sweep.toml") << "scenario = \"drop.toml\"\n[set]\nrun.flow_time = 0.5\n"
                                       "[grid]\ndrop.height = [0.2, 0.3]\n";
  const Plan plan = read_sweep(dir / "sweep.toml", {});
  ASSERT_EQ(plan.cases.size(), 2u);
  EXPECT_DOUBLE_EQ(std::any_cast<talus::testing::DropSections>(plan.cases[1].spec.sections).height,
                   0.3);
  EXPECT_DOUBLE_EQ(plan.cases[0].spec.run.flow_time, 0.5);
  std::ofstream(dir / "flume-key.toml") << "scenario = \"drop.toml\"\n"
                                           "[grid]\nflume.slope_deg = [30, 40]\n";
  try {
    read_sweep(dir / "flume-key.toml", {});
    FAIL() << "a flume key was swept in a drop scenario";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_EQ(e.key, "flume.slope_deg");
    EXPECT_NE(std::string(e.what()).find("unknown key 'flume.slope_deg'"), std::string::npos)
        << e.what();
  }
  const Plan by_param = grid_plan(dir / "drop.toml", {}, {{"drop.height", {"0.2", "0.4"}}}, 1);
  EXPECT_EQ(by_param.cases.size(), 2u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace talus::campaign
