#include "engine/wire_law.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "steel_wire.h"

namespace talus {
namespace {

using talus::testing::steel_wire;

double area_of(double d) {
  return std::numbers::pi * d * d / 4;
}

constexpr double rest = 0.05;  // unit: m

TEST(WireLaw, ForceAtEveryPointIsTheAreaTimesTheStress) {
  const WireSpec w = steel_wire();
  const WireTable t = wire_table({w});
  const double area = wire_force_area(w, rest);
  EXPECT_DOUBLE_EQ(area, area_of(0.003));
  WireState state;
  for (const StrainStress& p : w.curve) {
    const double tension = wire_step(t, 0, area, p.strain, state);
    EXPECT_NEAR(tension, area_of(0.003) * p.stress, 1e-12 * tension) << p.strain;
    EXPECT_FALSE(state.broken);
  }
}

TEST(WireLaw, LinearBetweenPoints) {
  const WireSpec w = steel_wire();
  const WireTable t = wire_table({w});
  const double area = area_of(w.diameter);
  WireState state;
  double before_strain = 0, before_stress = 0;
  for (const StrainStress& p : w.curve) {
    for (double f : {0.25, 0.5, 0.75}) {
      const double e = before_strain + f * (p.strain - before_strain);
      const double expected = area * (before_stress + f * (p.stress - before_stress));
      EXPECT_NEAR(wire_step(t, 0, area, e, state), expected, 1e-12 * expected) << e;
    }
    before_strain = p.strain, before_stress = p.stress;
  }
}

TEST(WireLaw, UnloadsAtTheInitialSlopeAndReloadsToTheCurve) {
  const WireSpec w = steel_wire();
  const WireTable t = wire_table({w});
  const double area = area_of(w.diameter);
  const double modulus = 2.6e8 / 0.002;  // unit: Pa, E_0
  WireState state;
  for (int i = 0; i < 50; ++i) wire_step(t, 0, area, 0.001 * i, state);
  const double top = wire_step(t, 0, area, 0.05, state);
  EXPECT_NEAR(top, area * 3.8e8, 1e-9 * top);
  // the plastic offset: where the line of slope E_0 through the top meets zero.
  EXPECT_NEAR(state.plastic_strain, 0.05 - 3.8e8 / modulus, 1e-12);
  EXPECT_DOUBLE_EQ(state.largest_strain, 0.05);
  for (double back : {0.0005, 0.001, 0.002}) {
    const double tension = wire_step(t, 0, area, 0.05 - back, state);
    EXPECT_NEAR(tension, area * (3.8e8 - modulus * back), 1e-6 * top) << back;
  }
  // below the offset: slack, no force; the state keeps the top.
  EXPECT_EQ(wire_step(t, 0, area, state.plastic_strain - 1e-4, state), 0.0);
  EXPECT_DOUBLE_EQ(state.largest_strain, 0.05);
  // reloading: the same line up to the top, then the curve on.
  const double again = wire_step(t, 0, area, 0.05 - 0.001, state);
  EXPECT_NEAR(again, area * (3.8e8 - modulus * 0.001), 1e-6 * top);
  EXPECT_NEAR(wire_step(t, 0, area, 0.05, state), top, 1e-6 * top);
  const double on = wire_step(t, 0, area, 0.1, state);
  EXPECT_NEAR(on, area * (3.8e8 + 0.5 * (5.1e8 - 3.8e8)), 1e-12 * on);
}

TEST(WireLaw, NoForceInCompressionOrSlack) {
  const WireSpec w = steel_wire();
  const WireTable t = wire_table({w});
  WireState state;
  EXPECT_EQ(wire_step(t, 0, 1e-5, -0.01, state), 0.0);
  EXPECT_EQ(wire_step(t, 0, 1e-5, 0.0, state), 0.0);
  EXPECT_EQ(state.plastic_strain, 0.0);
  EXPECT_GT(wire_step(t, 0, 1e-5, 0.001, state), 0.0);
  // on the first segment there is no plastic offset: back to zero strain, no force left.
  EXPECT_EQ(state.plastic_strain, 0.0);
  EXPECT_EQ(wire_step(t, 0, 1e-5, -0.001, state), 0.0);
}

TEST(WireLaw, BreaksPastTheLastPoint) {
  const WireSpec w = steel_wire();
  const WireTable t = wire_table({w});
  const double area = area_of(w.diameter);
  WireState state;
  for (int i = 0; i < 35; ++i) wire_step(t, 0, area, 0.01 * i, state);
  const double last = wire_step(t, 0, area, 0.35, state);
  EXPECT_NEAR(last, area * 5.6e8, 1e-12 * last);
  EXPECT_FALSE(state.broken);
  const WireState before = state;
  EXPECT_EQ(wire_step(t, 0, area, 0.35 * (1 + 1e-12), state), 0.0);
  EXPECT_TRUE(state.broken);
  // the state it broke from is kept (its plastic work), and no force comes back.
  EXPECT_EQ(state.largest_strain, before.largest_strain);
  EXPECT_EQ(state.plastic_strain, before.plastic_strain);
  EXPECT_EQ(wire_step(t, 0, area, 0.34, state), 0.0);
  EXPECT_EQ(wire_step(t, 0, area, 0.1, state), 0.0);
}

TEST(WireLaw, DoubleTwistScalesLaterStrainsAndTheForces) {
  WireSpec w = steel_wire();
  w.double_twist = true;
  w.twist = {0.5, 0.0, 0.3};
  // lambda_k = 0: k_D = 2 k_S, the forces of two straight wires.
  const double a0 = wire_force_area(w, rest);
  EXPECT_NEAR(a0, 2 * area_of(w.diameter), 1e-15);
  const WireTable t = wire_table({w});
  WireState state;
  // the first point keeps its strain, the later ones are halved.
  EXPECT_NEAR(wire_step(t, 0, a0, 0.002, state), a0 * 2.6e8, 1e-9);
  for (size_t i = 1; i < w.curve.size(); ++i) {
    const double e = 0.5 * w.curve[i].strain;
    const double tension = wire_step(t, 0, a0, e, state);
    EXPECT_NEAR(tension, a0 * w.curve[i].stress, 1e-12 * tension) << e;
  }
  EXPECT_DOUBLE_EQ(t.last_strain[0], 0.5 * 0.35);
  EXPECT_EQ(wire_step(t, 0, a0, 0.176, state), 0.0);
  EXPECT_TRUE(state.broken);
  // lambda_k = 1: k_D = 2 k_h with the helix's stiffness of Bertrand et al. 2008.
  w.twist.lambda_k = 1;
  const double d = w.diameter, modulus = 2.6e8 / 0.002;
  const double a = std::atan(rest / (3 * std::numbers::pi * d));
  const double helix =
      modulus * d /
      (48 * std::cos(a) * (41.0 / 9.0 * 1.3 + 17.0 / 4.0 * std::tan(a) * std::tan(a)));
  const double single = area_of(d) * modulus / rest;
  EXPECT_NEAR(wire_force_area(w, rest), area_of(d) * 2 * helix / single, 1e-12 * area_of(d));
  // between the two, the stiffness is the weighted mean.
  w.twist.lambda_k = 0.25;
  EXPECT_NEAR(wire_force_area(w, rest), area_of(d) * 2 * (0.25 * helix + 0.75 * single) / single,
              1e-12 * area_of(d));
  // the helix is softer than the straight wire at this length: less than two wires' force.
  w.twist.lambda_k = 1;
  EXPECT_LT(wire_force_area(w, rest), 0.8 * 2 * area_of(d));
}

TEST(WireLaw, EnergiesOfALinkLoadedPastItsFirstPoint) {
  const WireSpec w = steel_wire();
  const WireTable t = wire_table({w});
  const double area = area_of(w.diameter), modulus = 2.6e8 / 0.002;
  WireState state;
  wire_step(t, 0, area, 0.02, state);
  const double tension = wire_step(t, 0, area, 0.02, state);
  // the elastic energy: t^2 / (2 k_0), k_0 = A E_0 / L_0.
  const double k0 = area * modulus / rest;
  EXPECT_NEAR(wire_elastic_energy(t, 0, area, rest, tension), tension * tension / (2 * k0),
              1e-12 * tension * tension / k0);
  // the plastic work: the trapezoids under the curve less the unloading triangle, per volume.
  const double under = 0.5 * 2.6e8 * 0.002 + 0.5 * (2.6e8 + 3.2e8) * 0.018;
  const double triangle = 0.5 * 3.2e8 * 3.2e8 / modulus;
  EXPECT_NEAR(wire_plastic_work(t, 0, area, rest, state.largest_strain),
              (under - triangle) * area * rest, 1e-9 * under * area * rest);
  // on the first segment nothing is dissipated.
  EXPECT_NEAR(wire_plastic_work(t, 0, area, rest, 0.001), 0.0, 1e-9);
}

TEST(WireLaw, CurvesOfDifferentLengthsShareOneTable) {
  WireSpec shorter;
  shorter.diameter = 0.002;
  shorter.curve = {{0.01, 1e8}};
  const WireTable t = wire_table({steel_wire(), shorter});
  EXPECT_EQ(t.points, 7);
  EXPECT_EQ(t.curves, 2);
  WireState state;
  EXPECT_NEAR(wire_step(t, 1, 1.0, 0.005, state), 0.5e8, 1e-6);
  EXPECT_NEAR(wire_step(t, 1, 1.0, 0.01, state), 1e8, 1e-6);
  EXPECT_EQ(wire_step(t, 1, 1.0, 0.0101, state), 0.0);
  EXPECT_TRUE(state.broken);
  EXPECT_NEAR(wire_envelope_stress(t, 0, 0.1), 3.8e8 + 0.5 * 1.3e8, 1);
}

void expect_error(const WireSpec& w, const std::string& part) {
  const std::string e = wire_spec_error(w, "net.wire");
  EXPECT_NE(e.find(part), std::string::npos) << e;
  EXPECT_NE(e.find("net.wire"), std::string::npos) << e;
}

TEST(WireLaw, ValidationNamesTheFieldAndTheValue) {
  EXPECT_EQ(wire_spec_error(steel_wire(), "net.wire"), "");
  WireSpec w = steel_wire();
  w.diameter = 0;
  expect_error(w, "net.wire.diameter = 0 m");
  w = steel_wire();
  w.diameter = -0.001;
  expect_error(w, "diameter = -0.001");
  w = steel_wire();
  w.curve.clear();
  expect_error(w, "net.wire.curve is empty");
  w = steel_wire();
  w.curve[0] = {0, 0};
  expect_error(w, "net.wire.curve[0] = (strain 0, stress 0 Pa)");
  w = steel_wire();
  w.curve[2].strain = 0.02;
  expect_error(w, "net.wire.curve[2] = (strain 0.02, stress 3.8e+08 Pa): strains must increase");
  w = steel_wire();
  w.curve[3].stress = 3e8;
  expect_error(w, "net.wire.curve[3] = (strain 0.15, stress 3e+08 Pa): stresses must not");
  w = steel_wire();
  w.curve[1].stress = NAN;
  expect_error(w, "net.wire.curve[1]");
  w = steel_wire();
  w.double_twist = true;
  EXPECT_EQ(wire_spec_error(w, "net.wire"), "");
  w.twist.lambda_eps = 0;
  expect_error(w, "net.wire.lambda_eps = 0");
  w.twist.lambda_eps = 0.05;  // 0.05 x 0.02 = 0.001 falls below the first point's 0.002
  expect_error(w, "net.wire.lambda_eps = 0.05 maps net.wire.curve[1]");
  w.twist.lambda_eps = 0.5;
  w.twist.lambda_k = 1.5;
  expect_error(w, "net.wire.lambda_k = 1.5");
  w.twist.lambda_k = 0.5;
  w.twist.poisson = 0.5;
  expect_error(w, "net.wire.poisson = 0.5");
}

}  // namespace
}  // namespace talus
