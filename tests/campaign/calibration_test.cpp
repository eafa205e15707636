// a calibration over two keys on the small flume: each point's fits from its seeds' runs, the
// ranking by misfit, the same tables whether the cases run one after the other or two at once;
// the targets checked before anything runs; the paper's targets for a test.
#include "campaign/calibration.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "campaign/misfit.h"
#include "flume/paper_comparison.h"
#include "scenario/keys.h"
#include "support/file_bytes.h"
#include "support/small_flume.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;

using talus::testing::file_bytes;

double summary_value(const fs::path& run, const std::string& metric) {
  std::ifstream in(run / "summary.json");
  return metric_value(nlohmann::ordered_json::parse(in), metric);
}

TEST(Calibration, RanksTheGridOfTwoKeysByTheSeedsMisfitAndRunsCasesInParallelAlike) {
  const fs::path work = fs::temp_directory_path() / "talus-calibration";
  fs::remove_all(work);
  fs::create_directories(work);
  std::ofstream(work / "small.toml") << talus::testing::small_flume_toml();
  CalibrationOptions o;
  o.plan = calibration_plan(work / "small.toml",
                            {"contact.restitution=0.3,0.9", "grain.friction_deg=20,35"}, {}, {}, 2);
  ASSERT_EQ(o.plan.points.size(), 4u);
  o.targets = {parse_target("curves.F_total.peak=100"), parse_target("curves.F1.peak=80")};
  o.sweep.out = work / "serial";
  const CalibrationResult serial = calibrate(o);
  ASSERT_EQ(serial.exit_code, 0);
  ASSERT_EQ(serial.points.size(), 4u);
  for (std::size_t p = 0; p < 4; ++p) {
    const CalibrationPoint& point = serial.points[p];
    ASSERT_EQ(point.seeds, 2u);
    ASSERT_EQ(point.fits.size(), 2u);
    double sum = 0;
    for (const MetricFit& f : point.fits) {
      // the mean and spread of the two seeds' own summaries.
      const fs::path dir = o.sweep.out / o.plan.cases[2 * p].dir;
      const double a = summary_value(dir, f.metric);
      const double b = summary_value(o.sweep.out / o.plan.cases[2 * p + 1].dir, f.metric);
      EXPECT_GT(a, 10.0);  // the wall was loaded
      EXPECT_NE(a, b);     // the seed changed the run
      const double mean = 0.5 * (a + b), sd = std::abs(a - b) / std::sqrt(2.0);
      EXPECT_NEAR(f.stats.mean, mean, 1e-9 * mean);
      EXPECT_NEAR(f.z, (mean - f.target) / sd, 1e-9 * std::abs(f.z) + 1e-12);
      sum += f.z * f.z;
    }
    EXPECT_NEAR(point.misfit, sum / 2, 1e-12 * sum);
  }
  // pooled: one spread a metric for every point, from all their seeds (each 1 dof here).
  const CalibrationResult pooled =
      fit_points(o.plan, point_tables(o.sweep.out, o.plan, {}), o.targets, SpreadKind::pooled, 400);
  for (std::size_t m = 0; m < 2; ++m) {
    double sum = 0;
    for (const CalibrationPoint& p : serial.points) sum += p.fits[m].stats.sd * p.fits[m].stats.sd;
    for (const CalibrationPoint& p : pooled.points) {
      EXPECT_NEAR(p.fits[m].spread, std::sqrt(sum / 4), 1e-9 * p.fits[m].spread);
      EXPECT_NEAR(p.fits[m].z, (p.fits[m].stats.mean - p.fits[m].target) / p.fits[m].spread,
                  1e-9 * std::abs(p.fits[m].z));
    }
  }
  // ranked by misfit; the best heads the best set, and a point is in the set by its share.
  ASSERT_TRUE(serial.best);
  ASSERT_EQ(serial.ranking.size(), 4u);
  EXPECT_EQ(serial.ranking.front(), *serial.best);
  for (std::size_t r = 1; r < 4; ++r)
    EXPECT_LE(serial.points[serial.ranking[r - 1]].misfit, serial.points[serial.ranking[r]].misfit);
  EXPECT_TRUE(serial.points[*serial.best].in_best_set);
  for (const CalibrationPoint& p : serial.points)
    if (&p != &serial.points[*serial.best]) {
      EXPECT_EQ(p.in_best_set, p.share_not_worse >= best_set_share);
    }
  EXPECT_TRUE(fs::exists(o.sweep.out / "figures" / "calibration-misfit.png"));
  EXPECT_TRUE(fs::exists(o.sweep.out / "figures" / "calibration-metrics.png"));
  EXPECT_TRUE(fs::exists(o.sweep.out / "ensemble.csv"));
  // tables only: the finished cases' tables again, nothing run; a folder with no sweep refused.
  const std::string json = file_bytes(o.sweep.out / "calibration.json");
  o.sweep.tables_only = true;
  EXPECT_EQ(calibrate(o).exit_code, 0);
  EXPECT_EQ(file_bytes(o.sweep.out / "calibration.json"), json);
  o.sweep.out = work / "parallel";
  EXPECT_EQ(calibrate(o).exit_code, 2);
  EXPECT_FALSE(fs::exists(o.sweep.out / "sweep.json"));
  o.sweep.tables_only = false;
  o.sweep.pool.jobs = 2;
  calibrate(o);
  EXPECT_EQ(file_bytes(work / "serial" / "calibration.csv"),
            file_bytes(work / "parallel" / "calibration.csv"));
  EXPECT_EQ(file_bytes(work / "serial" / "calibration.json"),
            file_bytes(work / "parallel" / "calibration.json"));
  fs::remove_all(work);
}

TEST(Calibration, AMetricNoRunWritesIsRefusedBeforeAnythingRuns) {
  const fs::path work = fs::temp_directory_path() / "talus-calibration-targets";
  fs::remove_all(work);
  fs::create_directories(work);
  std::ofstream(work / "small.toml") << talus::testing::small_flume_toml();
  CalibrationOptions o;
  o.plan = calibration_plan(work / "small.toml", {"contact.restitution=0.3,0.5"}, {}, {}, 1);
  o.targets = {parse_target("curves.F7.peak=10")};  // the small flume's wall has six segments
  o.sweep.out = work / "out";
  try {
    calibrate(o);
    FAIL() << "no error";
  } catch (const scenario::ScenarioError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'curves.F1.peak'"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(fs::exists(o.sweep.out));
  o.targets = {parse_target("curves.F1.peak=10"), parse_target("curves.F1.peak=12")};
  EXPECT_THROW(calibrate(o), scenario::ScenarioError);  // one metric twice
  EXPECT_THROW(parse_target("curves.F1.peak=ten"), scenario::ScenarioError);
  EXPECT_THROW(parse_target("curves.F1.peak"), scenario::ScenarioError);
  EXPECT_THROW(calibration_plan(work / "small.toml", {"contact.restitutio=0.3"}, {}, {}, 1),
               scenario::ScenarioError);
  EXPECT_THROW(calibration_plan(work / "small.toml",
                                {"contact.restitution=0.3", "contact.restitution=0.5"}, {}, {}, 1),
               scenario::ScenarioError);
  EXPECT_FALSE(fs::exists(o.sweep.out));
  fs::remove_all(work);
}

TEST(Calibration, ThePapersTargetsForATestAreItsModelsPeaksResidualsAndFlow) {
  const auto paper = flume::load_paper_values(TALUS_DATA_DIR "/paper-values.json");
  const std::vector<Target> t = paper_targets(paper, "L44-H15-a40");
  const auto value = [&](const std::string& metric) -> double {
    for (const Target& x : t)
      if (x.metric == metric) return x.value;
    return NAN;
  };
  EXPECT_EQ(value("curves.F1.peak"), 341);
  EXPECT_EQ(value("curves.F6.residual"), 12);
  EXPECT_EQ(value("curves.F_total.residual"), 576);
  EXPECT_EQ(value("curves.M.peak"), 80);
  EXPECT_EQ(value("flow_state.pooled.thickness_m"), 0.039);
  EXPECT_EQ(value("flow_state.pooled.velocity_mps"), 3.33);
  EXPECT_TRUE(std::isnan(value("curves.F1.residual")));  // the paper gives none
  // every one is a metric a run of that test writes.
  scenario::ScenarioSpec spec;
  EXPECT_NO_THROW(check_targets(t, run_metrics(spec)));
  EXPECT_TRUE(paper_targets(paper, "L14-H5-a30").empty());
}

}  // namespace
}  // namespace talus::campaign
