#include "flume/net.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "engine/spatial_sort.h"
#include "engine/world.h"
#include "flume/geometry.h"
#include "flume/net_records.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace talus::flume {
namespace {

using scenario::ScenarioError;
using scenario::ScenarioSpec;

ScenarioSpec parse(const std::string& text) {
  return scenario::parse_scenario(text, "case.toml");
}

// a 12 cm net 1.2 m down the flume, leaning downslope.
const std::string leaning = R"(
[[flume.nets]]
name = "fence"
x = 1.2
height = 0.12
inclination_deg = 60
mesh_opening = 0.04
twist_length = 0.015
rise = 0.02
node_diameter = 0.01
)";

TEST(NetKeys, AreReadFromAnArrayOfTablesAndRecordAsTheyWere) {
  const ScenarioSpec s = parse(leaning);
  ASSERT_EQ(sections(s).flume.nets.size(), 1u);
  const NetSpec& n = sections(s).flume.nets[0];
  EXPECT_EQ(n.name, "fence");
  EXPECT_EQ(n.x, 1.2);
  EXPECT_EQ(n.inclination_deg, 60);
  EXPECT_TRUE(n.strain.empty());  // steel
  const nlohmann::json recorded = scenario::resolved_json(s);
  EXPECT_EQ(scenario::resolved_json(scenario::spec_from_json(recorded)), recorded);
  // none: the scenario records as before the key.
  EXPECT_FALSE(scenario::resolved_json(ScenarioSpec{})["flume"].contains("nets"));
}

// --set name[i].leaf=value: one key of an entry the file made; an entry it did not make, or a
// leaf entries do not have, is refused naming it.
TEST(NetKeys, AnEntrysKeyIsSetFromTheCommandLine) {
  const ScenarioSpec s =
      scenario::parse_scenario(leaning, "case.toml", {"flume.nets[0].node_mass_scale=10"});
  EXPECT_EQ(sections(s).flume.nets[0].node_mass_scale, 10);
  EXPECT_EQ(sections(s).flume.nets[0].x, 1.2);  // the rest as the file has it
  auto refusal = [](const std::string& set) {
    try {
      scenario::parse_scenario(leaning, "case.toml", {set});
    } catch (const ScenarioError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal("flume.nets[1].x=1.5").find("flume.nets holds 1 entries"), std::string::npos);
  EXPECT_NE(refusal("flume.nets[0].hight=0.1").find("did you mean 'flume.nets[0].height'"),
            std::string::npos);
  EXPECT_NE(refusal("flume.nets[0].node_mass_scale=0.5").find("flume.nets[0].node_mass_scale"),
            std::string::npos);
}

TEST(PlacedNet, SpansTheWidthAndReachesItsHeightOnItsFace) {
  const ScenarioSpec s = parse(leaning);
  const PlacedNet net = place_nets(s).front();
  const double W = sections(s).flume.width, face = 0.12 / std::sin(std::numbers::pi / 3);
  // 0.30 / 0.04 = 7.5: 8 openings of 3.75 cm.
  EXPECT_EQ(net.mesh.columns, 9);
  EXPECT_NEAR(net.mesh.mesh_opening, W / 8, 1e-15);
  // the face holds (face - twist) / pitch + 1 = 4.0 rows, made odd: 3, the rise widened to fit.
  EXPECT_EQ(net.mesh.rows, 3);
  EXPECT_NEAR(2 * (net.mesh.twist_length + net.mesh.rise) + net.mesh.twist_length, face, 1e-12);
  double top = 0;
  for (const Vec3& x : net.anchor) top = std::max(top, x.z());
  EXPECT_NEAR(top, 0.12, 1e-12);
  // every node and anchor on the face's plane, the anchors on its edges.
  for (const Vec3& x : net.position) EXPECT_NEAR((x - net.foot).dot(net.normal), 0, 1e-12);
  for (size_t a = 0; a < net.anchor.size(); ++a) {
    const Vec3& x = net.anchor[a];
    EXPECT_NEAR((x - net.foot).dot(net.normal), 0, 1e-12);
    const bool on_edge = std::abs(x.y()) < 1e-12 || std::abs(x.y() - W) < 1e-12 ||
                         std::abs(x.z()) < 1e-12 || std::abs(x.z() - 0.12) < 1e-12;
    EXPECT_TRUE(on_edge) << net.anchor_edge[a] << " " << x.transpose();
  }
  // the free nodes clear the sides and the base by more than their radius.
  for (const Vec3& x : net.position) {
    EXPECT_GT(std::min(x.y(), W - x.y()), 0.005);
    EXPECT_GT(x.z(), 0.005);
  }
  // every mesh link kept or left out between two anchors: 2 n_twists - ... counted by the mesh.
  const NetMesh mesh = hexagonal_net(net.mesh);
  EXPECT_EQ(net.links.size() + net.left_out, mesh.link.size());
  EXPECT_EQ(net.position.size() + net.anchor.size(), mesh.node.size());
  EXPECT_NEAR(net.up.dot(net.normal), 0, 1e-15);
}

// a square mesh: a grid fitted to the width and the face, the edges anchored, the rest free.
TEST(PlacedNet, ASquareMeshIsAGridFittedToTheWidthAndTheFace) {
  const PlacedNet net = place_nets(parse(leaning + "mesh = \"square\"\n")).front();
  const double face = 0.12 / std::sin(std::numbers::pi / 3);
  EXPECT_EQ(net.kind, "square");
  EXPECT_EQ(net.mesh.columns, 9);  // 0.30 / 0.04 = 7.5: 8 spacings of 3.75 cm
  EXPECT_NEAR(net.mesh.mesh_opening, 0.3 / 8, 1e-15);
  EXPECT_EQ(net.mesh.rows, 4);  // 0.139 / 0.04 = 3.5: 3 spacings up the face
  EXPECT_NEAR(net.mesh.rise, face / 3, 1e-15);
  EXPECT_EQ(net.anchor.size(), 2u * 9 + 2u * 2);               // the edges, corners once
  EXPECT_EQ(net.position.size(), 9u * 4 - net.anchor.size());  // the inner nodes
  for (const Vec3& x : net.position) EXPECT_NEAR((x - net.foot).dot(net.normal), 0, 1e-12);
}

// a cable top: the top edge's nodes free but for its two corners, which the sides hold; the
// border wire along the top now joins free nodes.
TEST(PlacedNet, ACableTopLeavesTheTopEdgeFree) {
  const PlacedNet clamped = place_nets(parse(leaning)).front();
  const PlacedNet cable = place_nets(parse(leaning + "top = \"cable\"\n")).front();
  const long top = std::count(clamped.anchor_edge.begin(), clamped.anchor_edge.end(), "top");
  EXPECT_EQ(top, clamped.mesh.columns - 2);  // its corners are the sides'
  EXPECT_EQ(std::count(cable.anchor_edge.begin(), cable.anchor_edge.end(), "top"), 0);
  EXPECT_EQ(cable.anchor.size() + top, clamped.anchor.size());
  EXPECT_EQ(cable.position.size(), clamped.position.size() + top);
  EXPECT_EQ(cable.left_out + top + 1, clamped.left_out);  // the top border wire's columns - 1
}

// (d) a load on a net: clamped across the flume, sagging under its own weight, its anchors
// carry the weight of its nodes, less what moves them: over an undamped stretch,
// sum F_anchors dt = M g T - (P_end - P_start), the trapezoid of the steps' forces (the
// velocity verlet kick), exact to rounding.
TEST(NetInTheFlume, AnchorsCarryTheNetsWeight) {
  const ScenarioSpec s = parse(leaning);
  const PlacedNet net = place_nets(s).front();
  World world(flume_model(s));
  add_net(world, net, node_shape, 0);
  const std::vector<Vec3> start = node_positions(world.state());
  const double dt = 0.3 * net_time_scale(net, world.model().wires, 1e6);
  world.set_time_step(dt);
  world.set_numerical_damping(0.3);
  for (int i = 0; i < 5000; ++i) world.step();
  world.set_numerical_damping(0);
  auto momentum = [&] {
    Vec3 p = Vec3::Zero();
    for (size_t i = 0; i < world.state().bodies.size(); ++i)
      p += world.state().bodies.mass[i] * world.state().bodies.velocity[i];
    return p;
  };
  auto carried = [&] {
    Vec3 f = Vec3::Zero();
    for (const Vec3& a : world.anchor_forces()) f += a;
    return f;
  };
  const Vec3 p0 = momentum();
  Vec3 impulse = 0.5 * dt * carried(), mean = Vec3::Zero();  // unit: N s, N
  const int steps = 2000;
  for (int i = 1; i <= steps; ++i) {
    world.step();
    impulse += (i == steps ? 0.5 : 1.0) * dt * carried();
    mean += carried() / steps;
  }
  double mass = 0;
  for (double m : net.mass) mass += m;
  const Vec3 weight = mass * world.model().gravity;
  const Vec3 expected = weight * steps * dt - (momentum() - p0);
  EXPECT_LT((impulse - expected).norm(), 1e-9 * weight.norm() * steps * dt)
      << impulse.transpose() << " against " << expected.transpose();
  // the net still sways (its slowest mode, a flat net's sag, is slow): the mean load is the
  // weight's order, not the weight.
  EXPECT_LT((mean - weight).norm(), weight.norm()) << mean.transpose();
  // net.csv's row: the load summed, the net's sag (its normal leans downslope, gravity has a
  // downslope share: it bulges downslope), nothing past it, no wire broken.
  const std::vector<double> row = net_row(world.state(), net, 0, start, world.link_energies());
  EXPECT_NEAR(row[1], carried().x(), 1e-12);
  EXPECT_GT(row[0], 0.0);
  EXPECT_LT(row[0], 0.01);
  EXPECT_EQ(row[12], 0.0);
  EXPECT_GT(row[8], 0.0);  // the wires hold some energy
}

// the step's bound grows as the square root of the nodes' mass (node_mass_scale's use), and
// a steel net on a centimetre scale sets a step far below the grains'.
TEST(NetTimeScale, FollowsTheSquareRootOfTheMassScale) {
  const ScenarioSpec s = parse(leaning);
  PlacedNet net = place_nets(s).front();
  const std::vector<WireSpec> wires = net_wires(sections(s).flume.nets[0]);
  const double t = net_time_scale(net, wires, 1e6);
  for (double& m : net.mass) m *= 4;
  EXPECT_NEAR(net_time_scale(net, wires, 1e6), 2 * t, 1e-12 * t);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 1e-5);  // steel on a 1 cm scale: far below the grains' 4e-5 s
}

std::string refused(const std::string& text) {
  try {
    parse(text);
  } catch (const ScenarioError& e) {
    EXPECT_EQ(e.key.rfind("flume.nets", 0), 0u) << e.key;
    return e.what();
  }
  return "";
}

TEST(NetRules, RefuseWhatCannotBeSpanned) {
  const std::string net = "[[flume.nets]]\nname = \"n\"\n";
  EXPECT_EQ(refused(net + "x = 1.5\n"), "");
  EXPECT_NE(refused(net).find("flume.nets[0].x is unset"), std::string::npos);
  EXPECT_NE(refused(net + "x = 0.3\n").find("flume.nets[0].x = 0.3 m"), std::string::npos);
  EXPECT_NE(refused(net + "x = 2.1\ninclination_deg = 30\n").find("top edge at x = 2.36"),
            std::string::npos);
  EXPECT_NE(refused(net + "x = 1.5\nheight = 0.5\n").find("flume.height = 0.35"),
            std::string::npos);
  EXPECT_NE(
      refused(net + "x = 1.5\nnode_diameter = 0.02\n").find("flume.nets[0].node_diameter = 0.02"),
      std::string::npos);
  EXPECT_NE(refused(net + "x = 1.5\nheight = 0.03\n").find("fewer than 3 rows"), std::string::npos);
  EXPECT_NE(refused(net + "x = 1.5\nstrain = [0.01, 0.1]\nstress = [1e8]\n")
                .find("flume.nets[0].strain holds 2 points and flume.nets[0].stress 1"),
            std::string::npos);
  EXPECT_NE(refused(net + "x = 1.5\nstrain = [0.01, 0.1]\nstress = [2e8, 1e8]\n")
                .find("flume.nets[0].stress[1] = 1e+08 Pa: stresses must not decrease"),
            std::string::npos);
  EXPECT_NE(refused(net + "x = 1.5\nstrain = [0.1, 0.01]\nstress = [1e8, 2e8]\n")
                .find("flume.nets[0].strain[1] = 0.01"),
            std::string::npos);
  EXPECT_NE(refused(net + "x = 1.5\n" + net + "x = 1.8\n").find("holds 2 nets"), std::string::npos);
  EXPECT_NE(
      refused("[[flume.nets]]\nname = \"a b\"\nx = 1.5\n").find("flume.nets[0].name = \"a b\""),
      std::string::npos);
}

}  // namespace
}  // namespace talus::flume
