#include "flume/sample.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/clump_template.h"
#include "scenario/scenario_file.h"

namespace talus::flume {
namespace {

using scenario::ScenarioSpec;

ScenarioSpec sized(double length, double height) {
  ScenarioSpec s;
  sections(s).sample.length = length;
  sections(s).sample.height = height;
  return s;
}

TEST(Sample, Eq6GrainCountsOfThePaperTests) {
  // round(L H W gamma_t / (pi D50^3 / 6 gamma_s)) by hand: 4410.69, 5707.96, 7610.61.
  EXPECT_EQ(eq6_grain_count(sized(0.34, 0.15)), 4411);
  EXPECT_EQ(eq6_grain_count(sized(0.44, 0.15)), 5708);  // yade's run of this test has 5,708
  EXPECT_EQ(eq6_grain_count(sized(0.44, 0.20)), 7611);
}

TEST(Sample, UniformByNumberIsElevenPercentHeavierThanEq6) {
  // E[D^3] / D50^3 for D uniform in 10..20 mm: (20^4 - 10^4) / (4 * 10 * 15^3) = 1.111.
  ScenarioSpec s = sized(0.44, 0.15);
  Rng rng(3);
  const auto d = draw_diameters(s, rng, 200000);
  double cubes = 0;
  for (double x : d) {
    ASSERT_GE(x, 0.010);
    ASSERT_LT(x, 0.020);
    cubes += x * x * x;
  }
  EXPECT_NEAR(cubes / d.size() / std::pow(0.015, 3), 1.1111, 0.005);
}

TEST(Sample, MassBasedTableIsMetByMass) {
  ScenarioSpec s;
  s.grain.psd = {"mass", {0.010, 0.015, 0.020}, {0, 30, 100}};
  EXPECT_NEAR(resolved_d50(s), 0.015 + 0.005 * 20.0 / 70.0, 1e-12);  // 50 % passing by mass
  Rng rng(5);
  const auto d = draw_diameters(s, rng, 200000);
  double below = 0, total = 0;
  for (double x : d) {
    total += x * x * x;
    if (x < 0.015) below += x * x * x;
  }
  EXPECT_NEAR(below / total, 0.30, 0.01);
}

TEST(Sample, GrainsArePlacedApartBehindTheGateAndTheSameSeedGivesTheSameSample) {
  ScenarioSpec s = sized(0.14, 0.05);
  const double bounding = dyad_template().bounding_radius;
  const Sample a = build_sample(s, bounding);
  ASSERT_EQ(a.grains.size(), 605u);
  for (size_t i = 0; i < a.grains.size(); ++i) {
    const Grain& g = a.grains[i];
    const double b = bounding * g.diameter;
    ASSERT_GE(g.position.x(), b - 1e-12);
    ASSERT_LE(g.position.x(), 0.14 - b + 1e-12);
    ASSERT_GE(g.position.z(), b - 1e-12);
    for (size_t j = 0; j < i; ++j) {
      const double reach = b + bounding * a.grains[j].diameter;
      ASSERT_GE((a.grains[j].position - g.position).norm(), reach) << i << " " << j;
    }
  }
  const Sample b = build_sample(s, bounding);
  EXPECT_EQ(a.grains.back().position, b.grains.back().position);
  s.run.seed = 2;
  EXPECT_NE(build_sample(s, bounding).grains.back().position, a.grains.back().position);
}

// the paper's reading: num grains weighing num D50 spheres, their sizes in the grading's
// proportions; the default draws them as the grading gives (1.11 x heavier for 10-20 mm).
TEST(Sample, TheEq6MassBasisWeighsTheCountOfD50Spheres) {
  ScenarioSpec s = sized(0.14, 0.05);
  const double bounding = dyad_template().bounding_radius;
  auto cubes = [](const Sample& sample) {
    double sum = 0;
    for (const Grain& g : sample.grains) sum += std::pow(g.diameter, 3);
    return sum;
  };
  const Sample grading = build_sample(s, bounding);
  sections(s).sample.mass_basis = "eq6";
  const Sample eq6 = build_sample(s, bounding);
  ASSERT_EQ(eq6.grains.size(), grading.grains.size());
  const double d50_spheres = static_cast<double>(eq6.grains.size()) * std::pow(0.015, 3);
  EXPECT_NEAR(cubes(eq6) / d50_spheres, 1.0, 1e-12);
  EXPECT_NEAR(cubes(grading) / d50_spheres, 1.11, 0.02);  // E[d^3] / D50^3 = 3750 / 3375
  // one factor for every grain: the sizes keep their proportions.
  std::vector<double> a, b;
  for (const Grain& g : grading.grains) a.push_back(g.diameter);
  for (const Grain& g : eq6.grains) b.push_back(g.diameter);
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  EXPECT_NEAR(b.front() / a.front(), b.back() / a.back(), 1e-12);
  EXPECT_NEAR(b.back() / a.back(), std::cbrt(d50_spheres / cubes(grading)), 1e-12);
}

TEST(Sample, OrientationsAreUniform) {
  Rng rng(11);
  Vec3 mean = Vec3::Zero();
  double mean_cos2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const Vec3 axis = rng.orientation() * Vec3::UnitZ();
    mean += axis / n;
    mean_cos2 += axis.z() * axis.z() / n;
  }
  EXPECT_LT(mean.norm(), 0.01);
  EXPECT_NEAR(mean_cos2, 1.0 / 3.0, 0.005);  // <cos^2> over the sphere
}

}  // namespace
}  // namespace talus::flume
