#include "wire_net_tensile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace talus::verification {
namespace {

const NetRecord& record() {
  static const NetRecord r = read_net_record(TALUS_DATA_DIR "/yade-wire-net");
  return r;
}

// every link's talus curve is yade's: the record keeps 9 digits, so 1e-7 is what the files allow
// (measured 4.2e-9, as the record's own check of the law); and each link breaks just past its
// last point.
TEST(WireNetTensile, EveryLinkCarriesYadesCurve) {
  const CurveCheck c = check_link_curves(record());
  EXPECT_EQ(c.links, 239);
  EXPECT_EQ(c.points, 239 * 7 * 2);
  EXPECT_LT(c.worst_relative, 1e-7) << "link " << c.worst_link;
  EXPECT_EQ(c.unbroken_past_the_end, 0);
}

// the pull to the first break (357 000 steps, seconds on one core) against yade's record.
// measured: within 3.9 % over the first millimetre, where the start rings (the pulled border
// wires' elastic segment; run undamped the two codes part by as much, 3.4 %, so it is not the
// damping's form but the ringing, which rounding sets apart), within 0.15 % from 1 to 10 mm and
// 0.007 % from 10 mm to 90 % of the peak's displacement; the peak 33 761 N against 33 762 N at
// the same record (40.78 mm); the first break in the same record, the same link (the centre
// twist of the middle row). the bounds leave a margin of about 1.5 (the ringing) and 3 (the
// rise) over what was measured; the peak's 0.5 % is what a first break 0.8 mm away would give.
TEST(WireNetTensile, TalusPullsTheNetAsYadeDoesUpToTheFirstBreak) {
  PullOptions options;
  options.max_displacement = 0.05;
  options.stop_at_first_break = true;
  const PullRun run = run_pull(record(), options);
  EXPECT_EQ(run.links, 239);
  EXPECT_EQ(run.left_out, 0);
  EXPECT_EQ(run.bodies, 150);
  EXPECT_EQ(run.anchors, 28);
  const PullComparison c = compare_pulls(record(), run, 0.9);
  ASSERT_GT(c.compared, 600);
  double ringing = 0, rise = 0;
  for (const PullRow& y : record().yade) {
    if (!(y.displacement > 0) || y.displacement > 0.9 * c.peak_displacement_yade) continue;
    const double rel = std::abs(force_at(run.rows, y.displacement) / y.force_pulled - 1);
    double& worst = y.displacement <= 1e-3 ? ringing : rise;
    worst = std::max(worst, rel);
  }
  EXPECT_LT(ringing, 0.06);
  EXPECT_LT(rise, 0.005);
  EXPECT_NEAR(c.peak_talus, c.peak_yade, 0.005 * c.peak_yade);
  EXPECT_NEAR(c.peak_yade, 33761.6, 0.1);  // the record's own, as its README states
  EXPECT_NEAR(c.break_displacement_talus, c.break_displacement_yade, 0.5e-3);
  EXPECT_EQ(c.first_link_talus, c.first_link_yade);
  EXPECT_EQ(c.first_link_yade, 133);
}

}  // namespace
}  // namespace talus::verification
