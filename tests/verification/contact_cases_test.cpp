// talus' runs of the verification cases (verification/contact_cases.cpp) against their analytic
// answers, at the fine time step where the leapfrog's error is small: the numbers
// docs/verification.md sets beside yade's.
#include "contact_cases.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace talus::verification {
namespace {

using nlohmann::json;

const json& last_bodies(const json& run) {
  return run.at("samples").back().at("bodies");
}

// rebound over approach speed: along x for a pair, along z for a fall.
double rebound(const CaseSpec& c, const json& run) {
  const json& after = last_bodies(run);
  if (c.bodies.size() == 2)
    return -(after[1]["v"][0].get<double>() - after[0]["v"][0].get<double>()) /
           (c.bodies[1].velocity.x() - c.bodies[0].velocity.x());
  return -after[0]["v"][2].get<double>() / c.bodies[0].velocity.z();
}

TEST(ContactCases, HeadOnReboundsAsTheClampedCollisionOfEachModesDampingAtAFineStep) {
  // at C_dt = 0.01 every head-on case rebounds within 0.003 of its analytic epsilon (measured:
  // at most 0.0028 below, a dyad side-first at eps 0.1); at C_dt = 0.1 the leapfrog's error
  // reaches 0.015, so this would fail at the coarse step.
  int checked = 0;
  for (const CaseSpec& c : all_cases()) {
    if (c.group != "head-on" || c.dt_factor != 0.01) continue;
    const json record = case_record(c);
    for (const char* mode : {"talus-member", "talus-body"}) {
      const double expected = record.at("expected_restitution").at(mode).get<double>();
      EXPECT_NEAR(rebound(c, record.at("results").at(mode)), expected, 0.003)
          << c.name << " " << mode;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 16);  // 4 epsilons x (pair, sphere, dyad axis-first, dyad side-first)
}

TEST(ContactCases, MemberDampingMakesADyadAxisFirstReboundAboveEpsilon) {
  // yade's convention damps for a member ball, 16/27 of the dyad: at eps = 0.3 the analytic
  // rebound is 0.377, the body mode's 0.300.
  for (const CaseSpec& c : all_cases()) {
    if (c.name != "dyad-wall axis-first eps 0.3, C_dt 0.01") continue;
    const json record = case_record(c);
    EXPECT_NEAR(record["expected_restitution"]["talus-member"].get<double>(), 0.377, 0.001);
    EXPECT_NEAR(rebound(c, record["results"]["talus-member"]), 0.377, 0.003);
    EXPECT_NEAR(rebound(c, record["results"]["talus-body"]), 0.300, 0.003);
    return;
  }
  FAIL() << "no axis-first case at eps 0.3";
}

TEST(ContactCases, ADyadSlidesAtTheCoulombAccelerationAndStopsBelowTheFrictionAngle) {
  int checked = 0;
  for (const CaseSpec& c : all_cases()) {
    if (c.group != "sliding") continue;
    const json run = run_case(c, DampingMass::body, case_dt(c));
    const json &first = run["samples"][0], &second = run["samples"][1];
    const double a =
        (second["bodies"][0]["v"][0].get<double>() - first["bodies"][0]["v"][0].get<double>()) /
        (second["t"].get<double>() - first["t"].get<double>());
    const double slope = std::atan2(c.gravity.x(), -c.gravity.z());
    const double mu = std::tan(c.walls[0].friction_deg * M_PI / 180);
    const double expected =
        std::max(0.0, c.gravity.norm() * (std::sin(slope) - mu * std::cos(slope)));
    EXPECT_NEAR(a, expected, 1e-3 * c.gravity.norm()) << c.name;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(ContactCases, ARowOnAFrictionlessBaseLoadsTheEndWallWithItsWholeDownslopeWeight) {
  for (const CaseSpec& c : all_cases()) {
    if (c.group != "static" || c.walls[0].friction_deg != 0) continue;
    json bodies;
    const json run = run_case(c, DampingMass::member, case_dt(c), &bodies);
    double mass = 0;
    for (const json& b : bodies) mass += b["mass_kg"].get<double>();
    const double downslope = mass * c.gravity.x();
    EXPECT_NEAR(run["wall_force_n"][1][0].get<double>() / downslope, 1.0, 1e-3);
    return;
  }
  FAIL() << "no frictionless static case";
}

// the head-on case c at another step, its bodies moved back along their approach by `shift`
// of a step's closing, so that the touch falls at another phase of a step.
CaseSpec at_step(CaseSpec c, double dt_factor, double eps, double shift) {
  c.dt_factor = dt_factor;
  c.restitution = eps;
  c.dashpot = DashpotStep::stepped;
  const double dt = case_dt(c);
  for (BodySpec& b : c.bodies) b.position -= shift * dt * b.velocity;
  return c;
}

TEST(ContactCases, HeadOnImpactsReboundAtEpsilonAtEveryStepUpToTheDefault) {
  // the stepped dashpot (restitution.h): sphere-sphere, sphere-wall and a dyad axis-first,
  // body mode, at C_dt 0.05-0.3, each the mean over four touch phases within 1 % of eps
  // (measured: 0.69 % at worst), each phase within 1.5 %, but at eps 0.1 and C_dt 0.3 within
  // 7 % (measured 6.1 %: the phase spread grows as h^2). "continuous" at C_dt 0.1 falls 4.7 %
  // short at eps 0.3 and 15 % at eps 0.1 (the plain half-step dashpot).
  int checked = 0;
  for (const CaseSpec& c : all_cases()) {
    if (c.group != "head-on" || c.dt_factor != 0.1 || c.restitution != 0.3 ||
        c.name.find("side-first") != std::string::npos)
      continue;
    for (double eps : {0.1, 0.3, 0.5, 0.9}) {
      for (double factor : {0.05, 0.1, 0.2, 0.3}) {
        double sum = 0;
        for (double shift : {0.0, 0.25, 0.5, 0.75}) {
          const CaseSpec moved = at_step(c, factor, eps, shift);
          const double e = rebound(moved, run_case(moved, DampingMass::body, case_dt(moved)));
          const double phase_tolerance = eps < 0.2 && factor > 0.25 ? 0.07 : 0.015;
          EXPECT_NEAR(e, eps, phase_tolerance * eps)
              << c.name << " eps " << eps << " C_dt " << factor << " shift " << shift;
          sum += e;
        }
        EXPECT_NEAR(sum / 4, eps, 0.01 * eps) << c.name << " eps " << eps << " C_dt " << factor;
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 48);  // 3 impacts x 4 epsilons x 4 steps
}

TEST(ContactCases, TheContinuousDashpotFallsShortAtTheOldDefaultStep) {
  for (const CaseSpec& c : all_cases()) {
    if (c.name != "sphere-wall head-on eps 0.1, C_dt 0.1") continue;
    CaseSpec stepped_case = c, plain = c;
    stepped_case.dashpot = DashpotStep::stepped;
    plain.dashpot = DashpotStep::continuous;
    const double stepped =
        rebound(stepped_case, run_case(stepped_case, DampingMass::body, case_dt(stepped_case)));
    const double continuous = rebound(plain, run_case(plain, DampingMass::body, case_dt(plain)));
    EXPECT_NEAR(stepped, 0.1, 0.001);
    EXPECT_NEAR(continuous, 0.0925, 0.002);  // measured 0.0925 (7.5 % short) before
    return;
  }
  FAIL() << "no sphere-wall case at eps 0.1";
}

}  // namespace
}  // namespace talus::verification
