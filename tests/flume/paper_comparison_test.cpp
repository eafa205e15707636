#include "flume/paper_comparison.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/csv_table.h"

namespace talus::flume {
namespace {

const nlohmann::json& paper() {
  static const nlohmann::json values =
      load_paper_values(std::filesystem::path(TALUS_SOURCE_DIR) / "data" / "paper-values.json");
  return values;
}

const ComparisonRow& row(const PaperComparison& c, const std::string& key) {
  for (const auto& r : c.rows)
    if (r.key == key) return r;
  throw std::out_of_range("no row " + key);
}

bool has_row(const PaperComparison& c, const std::string& key) {
  for (const auto& r : c.rows)
    if (r.key == key) return true;
  return false;
}

// made-up talus numbers: six segments, the total and the moment; segment i peaks at
// base_time + 0.05 (i - 1) s with 400 - 50 (i - 1) N/m.
TalusHeadline made_up_run(double base_time_s) {
  TalusHeadline h;
  for (int i = 1; i <= 6; ++i) {
    // appended, not "F" + to_string: gcc 12 warns falsely (restrict) on that operator +.
    std::string name = "F";
    name += std::to_string(i);
    h.curves.push_back(
        {name, 400.0 - 50 * (i - 1), base_time_s + 0.05 * (i - 1), 200.0 - 30 * (i - 1)});
  }
  h.curves.push_back({"F_total", 800, base_time_s + 0.1, 600});
  h.curves.push_back({"M", 90, base_time_s + 0.1, 50});
  h.flow_thickness_m = 0.042;
  h.flow_velocity_mps = 3.0;
  return h;
}

TEST(PaperComparison, EachPaperTestIsFound) {
  for (const std::string test : {"L34-H15-a45", "L44-H15-a40", "L44-H20-a40"}) {
    const PaperComparison c = compare_with_paper(paper(), test, {made_up_run(1.0)});
    EXPECT_TRUE(c.in_paper) << test;
    EXPECT_EQ(c.test, test);
    EXPECT_TRUE(row(c, "peak.F1").model.has_value()) << test;
  }
}

TEST(PaperComparison, LagReferenceIsF1WhereThePaperTimesIt) {
  EXPECT_EQ(compare_with_paper(paper(), "L34-H15-a45", {}).lag_reference, "F1");
  EXPECT_EQ(compare_with_paper(paper(), "L44-H20-a40", {}).lag_reference, "F1");
  // L44-H15-a40 times F3..F6 and the total, not F1.
  EXPECT_EQ(compare_with_paper(paper(), "L44-H15-a40", {}).lag_reference, "F_total");
}

TEST(PaperComparison, RelativeDifferencesAgainstModelAndExperiment) {
  const PaperComparison c = compare_with_paper(paper(), "L44-H20-a40", {made_up_run(1.0)});
  const ComparisonRow& f1 = row(c, "peak.F1");
  EXPECT_EQ(f1.unit, "N/m");
  EXPECT_EQ(*f1.model, 387);
  EXPECT_EQ(*f1.experiment, 450);
  ASSERT_EQ(f1.runs.size(), 1u);
  EXPECT_EQ(*f1.runs[0].talus, 400);
  EXPECT_DOUBLE_EQ(f1.runs[0].vs_model->absolute, 13);
  EXPECT_DOUBLE_EQ(*f1.runs[0].vs_model->relative, 13.0 / 387);
  EXPECT_DOUBLE_EQ(*f1.runs[0].vs_experiment->relative, -50.0 / 450);
  // residual of F4: talus 110, model 134; the experiment gives only a remark.
  const ComparisonRow& r4 = row(c, "residual.F4");
  EXPECT_DOUBLE_EQ(*r4.runs[0].vs_model->relative, (110.0 - 134) / 134);
  EXPECT_FALSE(r4.experiment.has_value());
  EXPECT_FALSE(r4.runs[0].vs_experiment.has_value());
  // the total's peak is not in this test's model block: talus alone.
  EXPECT_FALSE(row(c, "peak.F_total").model.has_value());
  EXPECT_EQ(*row(c, "peak.F_total").runs[0].talus, 800);
}

TEST(PaperComparison, LagsFromF1) {
  const PaperComparison c = compare_with_paper(paper(), "L44-H20-a40", {made_up_run(2.0)});
  EXPECT_FALSE(has_row(c, "lag.F1"));  // the reference itself
  const ComparisonRow& f2 = row(c, "lag.F2");
  EXPECT_EQ(f2.kind, QuantityKind::lag);
  EXPECT_EQ(f2.unit, "ms");
  EXPECT_DOUBLE_EQ(*f2.model, 2737 - 2523);  // 214 ms
  EXPECT_NEAR(*f2.runs[0].talus, 50, 1e-9);  // 2.05 s - 2.00 s
  EXPECT_NEAR(f2.runs[0].vs_model->absolute, 50 - 214, 1e-9);
  EXPECT_NEAR(*f2.runs[0].vs_model->relative, (50.0 - 214) / 214, 1e-12);
  const ComparisonRow& f4 = row(c, "lag.F4");
  EXPECT_DOUBLE_EQ(*f4.model, 3070 - 2523);
  EXPECT_NEAR(*f4.runs[0].talus, 150, 1e-9);
  // the total's peak time is not given for this test: talus' lag alone.
  EXPECT_FALSE(row(c, "lag.F_total").model.has_value());
  EXPECT_NEAR(*row(c, "lag.F_total").runs[0].talus, 100, 1e-9);
}

TEST(PaperComparison, LagsFromTheTotalWhereF1IsNotTimed) {
  const PaperComparison c = compare_with_paper(paper(), "L44-H15-a40", {made_up_run(3.0)});
  EXPECT_FALSE(has_row(c, "lag.F_total"));
  const ComparisonRow& f3 = row(c, "lag.F3");
  EXPECT_DOUBLE_EQ(*f3.model, 3619 - 3733);  // -114 ms
  EXPECT_NEAR(*f3.runs[0].talus, 0, 1e-9);   // F3 at 3.10 s, the total at 3.10 s
  EXPECT_NEAR(f3.runs[0].vs_model->absolute, 114, 1e-9);
  EXPECT_NEAR(*f3.runs[0].vs_model->relative, 1.0, 1e-12);  // over |-114|
  const ComparisonRow& f1 = row(c, "lag.F1");
  EXPECT_FALSE(f1.model.has_value());
  EXPECT_NEAR(*f1.runs[0].talus, -100, 1e-9);
  // the paper's moment peaks with the total: lag 0, so no relative difference.
  const ComparisonRow& m = row(c, "lag.M");
  EXPECT_DOUBLE_EQ(*m.model, 0);
  EXPECT_NEAR(m.runs[0].vs_model->absolute, 0, 1e-9);
  EXPECT_FALSE(m.runs[0].vs_model->relative.has_value());
  // total and moment values, and the unit of the moment.
  EXPECT_DOUBLE_EQ(*row(c, "peak.F_total").runs[0].vs_model->relative, (800.0 - 735) / 735);
  EXPECT_DOUBLE_EQ(*row(c, "residual.F_total").runs[0].vs_model->relative, (600.0 - 576) / 576);
  EXPECT_EQ(row(c, "peak.M").unit, "N*m/m");
  EXPECT_DOUBLE_EQ(*row(c, "peak.M").runs[0].vs_model->relative, (90.0 - 80) / 80);
  // segment 6 of the experiment comes from the spheres-vs-clumps block.
  EXPECT_DOUBLE_EQ(*row(c, "peak.F6").experiment, 14);
  EXPECT_DOUBLE_EQ(*row(c, "residual.F6").experiment, 10);
  EXPECT_DOUBLE_EQ(*row(c, "peak.F6").runs[0].vs_experiment->relative, (150.0 - 14) / 14);
}

TEST(PaperComparison, FlowCalibration) {
  const PaperComparison c = compare_with_paper(paper(), "L44-H15-a40", {made_up_run(1.0)});
  const ComparisonRow& h = row(c, "flow.thickness");
  EXPECT_DOUBLE_EQ(*h.model, 0.039);
  EXPECT_DOUBLE_EQ(*h.experiment, 0.039);
  EXPECT_NEAR(*h.runs[0].vs_model->relative, 0.003 / 0.039, 1e-12);
  const ComparisonRow& v = row(c, "flow.velocity");
  EXPECT_NEAR(*v.runs[0].vs_model->relative, (3.0 - 3.33) / 3.33, 1e-12);
  EXPECT_NEAR(*v.runs[0].vs_experiment->relative, (3.0 - 4.13) / 4.13, 1e-12);
  // no flow record in a run: its cells stay empty.
  TalusHeadline no_flow = made_up_run(1.0);
  no_flow.flow_thickness_m.reset();
  const PaperComparison d = compare_with_paper(paper(), "L44-H15-a40", {no_flow});
  EXPECT_FALSE(row(d, "flow.thickness").runs[0].talus.has_value());
  EXPECT_FALSE(row(d, "flow.thickness").runs[0].vs_model.has_value());
}

TEST(PaperComparison, UnknownTestIsTalusAlone) {
  const PaperComparison c = compare_with_paper(paper(), "L14-H5-a30", {made_up_run(1.0)});
  EXPECT_FALSE(c.in_paper);
  ASSERT_FALSE(c.notes.empty());
  EXPECT_NE(c.notes[0].find("not reported in the paper"), std::string::npos);
  EXPECT_EQ(c.lag_reference, "F_total");
  for (const auto& r : c.rows) {
    EXPECT_FALSE(r.model.has_value()) << r.key;
    EXPECT_FALSE(r.experiment.has_value()) << r.key;
    EXPECT_FALSE(r.runs[0].vs_model.has_value()) << r.key;
  }
  EXPECT_EQ(*row(c, "peak.F3").runs[0].talus, 300);
  // 8 peaks, 8 residuals, 7 lags, 2 flow rows.
  EXPECT_EQ(c.rows.size(), 25u);
}

TEST(PaperComparison, TwoRunsAndCurvesOnlyThePaperHas) {
  TalusHeadline four_segments = made_up_run(1.0);
  four_segments.curves.erase(four_segments.curves.begin() + 4, four_segments.curves.begin() + 6);
  const PaperComparison c =
      compare_with_paper(paper(), "L44-H15-a40", {four_segments, made_up_run(1.5)});
  const ComparisonRow& f5 = row(c, "peak.F5");
  ASSERT_EQ(f5.runs.size(), 2u);
  EXPECT_FALSE(f5.runs[0].talus.has_value());  // the first run has no 5th segment
  EXPECT_EQ(*f5.runs[1].talus, 200);
  EXPECT_DOUBLE_EQ(*f5.runs[1].vs_model->relative, (200.0 - 66) / 66);
  EXPECT_DOUBLE_EQ(*f5.model, 66);
}

TEST(PaperComparison, MissingFileIsAnInputError) {
  EXPECT_THROW(load_paper_values("/nonexistent/paper-values.json"), io::InputError);
  const auto bad = std::filesystem::temp_directory_path() / "talus_paper_values_bad.json";
  std::ofstream(bad) << "{\"source\": 1}";
  EXPECT_THROW(load_paper_values(bad), io::InputError);
}

}  // namespace
}  // namespace talus::flume
