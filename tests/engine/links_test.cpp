#include "engine/links.h"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "engine/spatial_sort.h"
#include "one_thread.h"
#include "scene.h"
#include "steel_wire.h"

namespace talus {
namespace {

using talus::testing::steel_wire;

constexpr Index node_shape = 2;

using testing::OneThread;

Model net_model() {
  Model m = testing::test_model();
  m.shapes.push_back(node_template());
  m.wires = {steel_wire()};
  return m;
}

// unit: Pa; the input curve read by hand: linear between (0, 0) and the points.
double curve_stress(const WireSpec& w, double strain) {
  double e0 = 0, s0 = 0;
  for (const StrainStress& p : w.curve) {
    if (strain <= p.strain) return s0 + (strain - e0) * (p.stress - s0) / (p.strain - e0);
    e0 = p.strain, s0 = p.stress;
  }
  return s0;
}

double wire_area() {
  return std::numbers::pi * 0.003 * 0.003 / 4;
}

// one node (a mass no wire can slow) at `rest` m from an anchor at the origin, joined by wire
// 0, moving at `velocity` (m/s); returns the anchor.
Index add_pulled_wire(World& world, double rest, const Vec3& velocity) {
  BodyPose pose;
  pose.position = Vec3(rest, 0, 0);
  pose.velocity = velocity;
  const Index node = world.add_node(node_shape, 0.01, 1e20, 1e9, pose);
  const Index anchor = world.add_anchor(Vec3::Zero());
  world.add_anchor_link(node, anchor, 0, rest);
  return anchor;
}

// (a) a wire between an anchor and a node driven at a constant speed (a mass no wire can
// slow): the engine's tension against the curve at the engine's own strain, step by step.
TEST(Links, APulledWireFollowsTheCurveUnloadsAtTheInitialSlopeAndBreaksPastTheLastPoint) {
  const OneThread one;
  World world(net_model());
  const double rest = 0.1, speed = 1.0, dt = 1e-5;  // unit: m, m/s, s
  world.set_time_step(dt);
  add_pulled_wire(world, rest, Vec3(speed, 0, 0));
  const WireTable& table = world.wire_table();
  const double area = wire_area();
  const double k0 = area * (2.6e8 / 0.002) / rest;  // unit: N/m
  auto strain = [&] { return (world.state().bodies.position[0].norm() - rest) / rest; };
  auto tension = [&] { return world.state().links.tension[0]; };
  // loading to a strain of 0.1: on the curve at every step.
  double worst = 0;
  int steps = 0;
  while (strain() < 0.1) {
    world.step();
    ++steps;
    const double expected = area * curve_stress(steel_wire(), strain());
    worst = std::max(worst, std::abs(tension() - expected));
    // the anchor is pulled towards the node by the tension.
    EXPECT_NEAR(world.anchor_forces()[0].x(), tension(), 1e-9 * tension());
  }
  EXPECT_GT(steps, 900);
  EXPECT_LT(worst, 1e-9 * area * 5.6e8);
  // unloading: the node turned back; the slope is the initial stiffness.
  world.state().bodies.velocity[0] = Vec3(-speed, 0, 0);
  world.step();
  double last_u = strain() * rest, last_t = tension();
  for (int i = 0; i < 100; ++i) {
    world.step();
    const double u = strain() * rest, t = tension();
    if (t > 0 && last_t > 0) {
      EXPECT_NEAR((last_t - t) / (last_u - u), k0, 1e-6 * k0) << i;
    }
    last_u = u, last_t = t;
  }
  const double offset = world.state().links.plastic_strain[0];
  EXPECT_NEAR(
      offset,
      world.state().links.largest_strain[0] -
          curve_stress(steel_wire(), world.state().links.largest_strain[0]) / (2.6e8 / 0.002),
      1e-12);
  // slack below the offset.
  while (strain() > offset - 0.001) world.step();
  EXPECT_EQ(tension(), 0.0);
  EXPECT_EQ(world.anchor_forces()[0], Vec3::Zero());
  // reloading: back to the curve at the largest strain, then on along it to the break.
  world.state().bodies.velocity[0] = Vec3(speed, 0, 0);
  const double top = world.state().links.largest_strain[0];
  worst = 0;
  double before = 0;
  while (!world.state().links.broken[0]) {
    before = tension();
    world.step();
    const double e = strain();
    const double expected =
        e > top ? area * curve_stress(steel_wire(), e) : std::max(0.0, k0 * rest * (e - offset));
    if (!world.state().links.broken[0]) worst = std::max(worst, std::abs(tension() - expected));
  }
  EXPECT_LT(worst, 1e-6 * area * 5.6e8);
  EXPECT_GT(strain(), 0.35);
  EXPECT_LT(strain(), 0.35 + 2 * speed * dt / rest);
  EXPECT_EQ(tension(), 0.0);
  EXPECT_NEAR(before, area * 5.6e8, 1e-6 * before);  // the last point's force, the step before
  // the energy freed at the break: the elastic energy of the tension it broke from.
  const LinkEnergies e = world.link_energies();
  EXPECT_NEAR(e.broken, before * before / (2 * k0), 1e-9 * e.broken);
  EXPECT_EQ(e.elastic, 0.0);
  EXPECT_NEAR(e.plastic,
              wire_plastic_work(table, 0, area, rest, world.state().links.largest_strain[0]),
              1e-12);
  world.step();
  EXPECT_EQ(tension(), 0.0);
}

// a square net of n x n nodes spaced `spacing`, its border nodes held by anchors one spacing
// out; links in the order rows, columns, anchors.
struct Net {
  std::vector<Index> nodes;
  std::vector<Index> anchors;
};

Net square_net(World& world, int n, double spacing, double node_mass) {
  Net net;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      BodyPose pose;
      pose.position = Vec3(i * spacing, j * spacing, 0);
      net.nodes.push_back(world.add_node(node_shape, 0.01, node_mass, 1e9, pose));
    }
  }
  auto at = [&](int i, int j) { return net.nodes[j * n + i]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i + 1 < n; ++i) world.add_link(at(i, j), at(i + 1, j), 0, spacing);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j + 1 < n; ++j) world.add_link(at(i, j), at(i, j + 1), 0, spacing);
  auto hold = [&](int i, int j, Vec3 out) {
    const Index a = world.add_anchor(world.state().bodies.position[at(i, j)] + spacing * out);
    net.anchors.push_back(a);
    world.add_anchor_link(at(i, j), a, 0, spacing);
  };
  for (int k = 0; k < n; ++k) {
    hold(k, 0, -Vec3::UnitY());
    hold(k, n - 1, Vec3::UnitY());
    hold(0, k, -Vec3::UnitX());
    hold(n - 1, k, Vec3::UnitX());
  }
  return net;
}

// a driven anchor (set_anchor_position): a node no wire can move, the anchor pulled away from
// it step by step. the link pass of each step sees the anchor where it was set before the
// step, the anchor's load follows the curve at that length, and setting it leaves the last
// step's forces as they were.
TEST(Links, ADrivenAnchorIsSeenByTheNextStepsLinkPass) {
  const OneThread one;
  World world(net_model());
  const double rest = 0.1, speed = 1.0, dt = 1e-5;  // unit: m, m/s, s
  world.set_time_step(dt);
  const Index anchor = add_pulled_wire(world, rest, Vec3::Zero());
  const double area = wire_area();
  double worst = 0;
  for (int n = 1; n <= 1000; ++n) {
    const double u = n * speed * dt;  // unit: m, the wire's elongation this step
    const Vec3 before = world.anchor_forces()[anchor];
    world.set_anchor_position(anchor, Vec3(-u, 0, 0));
    ASSERT_EQ(world.anchor_forces()[anchor], before);
    world.step();
    const double expected = area * curve_stress(steel_wire(), u / rest);
    // the node is pulled towards the anchor (-x), the anchor towards the node (+x).
    worst = std::max(worst, std::abs(world.anchor_forces()[anchor].x() - expected));
  }
  EXPECT_GT(world.anchor_forces()[anchor].x(), area * 4.0e8);  // past the third point
  EXPECT_LT(worst, 1e-9 * area * 5.6e8);
  EXPECT_EQ(world.state().bodies.position[0], Vec3(rest, 0, 0));
  EXPECT_THROW(world.set_anchor_position(1, Vec3::Zero()), std::invalid_argument);
  EXPECT_THROW(world.set_anchor_position(anchor, Vec3(std::nan(""), 0, 0)), std::invalid_argument);
}

// (b) a static load: the net sagging under its nodes' weight, settled with damping; the
// anchors carry the whole weight.
TEST(Links, TheAnchorsOfASettledNetCarryItsWeight) {
  const OneThread one;
  Model m = net_model();
  m.gravity = Vec3(0, 0, -9.81);
  World world(m);
  world.set_time_step(1e-5);
  world.set_numerical_damping(0.7);
  const int n = 5;
  const double mass = 0.05;  // unit: kg
  const Net net = square_net(world, n, 0.05, mass);
  // the slowest mode is damped out in some 20000 steps (to 1e-9 of the weight by 30000).
  for (int i = 0; i < 25000; ++i) world.step();
  Vec3 carried = Vec3::Zero();
  for (const Vec3& f : world.anchor_forces()) carried += f;
  const Vec3 weight = n * n * mass * m.gravity;
  EXPECT_LT((carried - weight).norm(), 1e-5 * weight.norm()) << carried.transpose();
  // the net sags, symmetrically, and no wire broke.
  const Vec3 middle = world.state().bodies.position[net.nodes[(n / 2) * n + n / 2]];
  EXPECT_LT(middle.z(), -1e-4);
  for (std::uint8_t b : world.state().links.broken) EXPECT_EQ(b, 0);
}

struct NetRun {
  std::string bytes;
  double grain_speed;  // unit: m/s, downwards, at the end
  long touching;       // sphere pairs in contact at the end
};

NetRun run_on_a_net(int threads, bool sort_midway, int n = 6) {
  const int was = omp_get_max_threads();
  omp_set_num_threads(threads);
  Model m = net_model();
  m.gravity = Vec3(0, 0, -9.81);
  World world(m);
  world.set_time_step(1e-5);
  square_net(world, n, 0.05, 0.05);
  // a grain dropped on it, larger than the mesh: contacts and links on the same bodies.
  BodyPose pose;
  pose.position = Vec3(0.12, 0.13, 0.04);
  pose.velocity = Vec3(0, 0, -2);
  const Index grain = world.add_body(testing::sphere_shape, 0.08, pose);
  for (int i = 0; i < 800; ++i) {
    world.step();
    if (sort_midway && i == 500) {
      State& s = world.state();
      std::vector<Index> order(s.bodies.size());
      for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<Index>(order.size() - 1 - k);
      reorder_bodies(s, order);
    }
  }
  const State& s = world.state();
  const std::vector<Index> index = index_by_id(s.bodies.id);
  std::string out;
  auto put = [&](const void* p, size_t n) { out.append(static_cast<const char*>(p), n); };
  for (Index i : index) {
    put(s.bodies.position[i].data(), 3 * sizeof(double));
    put(s.bodies.velocity[i].data(), 3 * sizeof(double));
    put(s.bodies.force[i].data(), 3 * sizeof(double));
  }
  put(s.links.tension.data(), s.links.tension.size() * sizeof(double));
  put(s.links.anchor_force.data(), s.links.anchor_force.size() * sizeof(Vec3));
  omp_set_num_threads(was);
  const long touching = std::count(s.pairs.touching.begin(), s.pairs.touching.end(), 1);
  return {out, -s.bodies.velocity[index[grain]].z(), touching};
}

TEST(Links, TheSameBytesForAnyThreadCountAndStorageOrder) {
  const NetRun one = run_on_a_net(1, false);
  EXPECT_LT(one.grain_speed, 1.95);  // the net is catching it
  EXPECT_GE(one.touching, 1);
  EXPECT_EQ(one.bytes, run_on_a_net(2, false).bytes);
  EXPECT_EQ(one.bytes, run_on_a_net(2, true).bytes);
  EXPECT_EQ(one.bytes, run_on_a_net(1, true).bytes);
}

// a net large enough for the stage's passes to run on every thread (8,320 links on 4,096
// nodes): the same bytes as on one.
TEST(Links, ALargeNetGivesTheSameBytesOnTwoThreads) {
  const NetRun one = run_on_a_net(1, false, 64);
  EXPECT_LT(one.grain_speed, 1.95);
  EXPECT_EQ(one.bytes, run_on_a_net(2, false, 64).bytes);
  EXPECT_EQ(one.bytes, run_on_a_net(2, true, 64).bytes);
}

// unit: J; the springs of the sphere pairs in contact, 1/2 k_n overlap^2 (no friction here).
double contact_energy(const State& s) {
  double e = 0;
  for (size_t k = 0; k < s.pairs.size(); ++k) {
    const Index a = s.pairs.a[k], b = s.pairs.b[k];
    const double overlap = s.spheres.radius[a] + s.spheres.radius[b] -
                           (s.spheres.position[b] - s.spheres.position[a]).norm();
    const double kn = s.pairs.constants[k * pair_doubles<ViscoElasticLaw>];
    e += overlap > 0 ? 0.5 * kn * overlap * overlap : 0.0;
  }
  return e;
}

// (c) a block shot into a clamped net, with contacts that keep energy (restitution 1, no
// friction) and no gravity: the kinetic energy lost is what the wires hold, dissipated and
// took with them as they broke, and what the contacts hold.
TEST(Links, ABlockCaughtByANetLosesWhatTheWiresTake) {
  const OneThread one;
  Model m = net_model();
  m.contact.restitution = 1;
  m.grain.friction_deg = 0;
  m.wires[0].curve.resize(3);  // a wire that fails at 5 %: some break
  World world(m);
  world.set_time_step(2e-6);
  const int n = 7;
  const double spacing = 0.05;
  square_net(world, n, spacing, 0.02);
  BodyPose pose;
  pose.position = Vec3(3 * spacing, 3 * spacing, 0.06);
  pose.velocity = Vec3(0, 0, -15);
  world.add_body(testing::sphere_shape, 0.1, pose);
  const double start = kinetic_energy(world.state()).translational;  // unit: J, 159 J
  double worst = 0;
  for (int i = 1; i <= 6000; ++i) {
    world.step();
    if (i % 250 != 0) continue;
    const KineticEnergy k = kinetic_energy(world.state());
    const LinkEnergies w = world.link_energies();
    const double lost = start - k.translational - k.rotational;
    worst = std::max(
        worst, std::abs(lost - (w.elastic + w.plastic + w.broken + contact_energy(world.state()))));
  }
  const LinkEnergies w = world.link_energies();
  const auto broken = std::count(world.state().links.broken.begin(),
                                 world.state().links.broken.end(), std::uint8_t{1});
  EXPECT_GT(broken, 0);
  EXPECT_GT(w.broken, 0.0);
  EXPECT_GT(w.plastic, 0.3 * start);
  EXPECT_LT(worst, 1e-3 * start);  // 6e-5 of it, measured
}

// unit: J; the sphere pairs' springs in contact: 1/2 k_n overlap^2 and the tangential
// spring's |s|^2 / (2 k_t).
double contact_spring_energy(const State& s, double tangential_ratio) {
  double e = contact_energy(s);
  for (size_t k = 0; k < s.pairs.size(); ++k) {
    const double kt = tangential_ratio * s.pairs.constants[k * pair_doubles<ViscoElasticLaw>];
    e += s.pairs.touching[k] ? s.pairs.spring[k].squaredNorm() / (2 * kt) : 0.0;
  }
  return e;
}

struct Catch {
  double brought;     // unit: J, the kinetic energy and the most potential energy released
  double worst;       // unit: J, the balance's largest residual, every 250 steps
  double dissipated;  // unit: J, in contacts
  LinkEnergies wires;
  long broken;
  double rebound;  // unit: m/s, the block's vertical speed at the end
};

// the block of (c) dropped at `speed` (m/s) with gravity into the net through ordinary
// contacts (restitution 0.3, friction 30 degrees), the contacts' losses counted
// (World::set_energy_tracking), for 0.05 s; `weak`: the wire that fails at 5 %.
Catch catch_block(double speed, bool weak) {
  const OneThread one;
  Model m = net_model();
  m.gravity = Vec3(0, 0, -9.81);
  m.contact.restitution = 0.3;
  m.grain.friction_deg = 30;
  if (weak) m.wires[0].curve.resize(3);
  World world(m);
  world.set_time_step(2e-6);
  world.set_energy_tracking(true);
  const int n = 7;
  const double spacing = 0.05;
  square_net(world, n, spacing, 0.02);
  BodyPose pose;
  pose.position = Vec3(3 * spacing, 3 * spacing, 0.06);
  pose.velocity = Vec3(0, 0, -speed);
  const Index block = world.add_body(testing::sphere_shape, 0.1, pose);
  auto potential = [&] {  // unit: J, -sum m g . x
    const State& s = world.state();
    double e = 0;
    for (size_t i = 0; i < s.bodies.size(); ++i)
      e -= s.bodies.mass[i] * m.gravity.dot(s.bodies.position[i]);
    return e;
  };
  const double start = kinetic_energy(world.state()).translational, start_potential = potential();
  Catch c{start, 0, 0, {}, 0, 0};
  for (int i = 1; i <= 25000; ++i) {
    world.step();
    if (i % 250 != 0) continue;
    const KineticEnergy k = kinetic_energy(world.state());
    const LinkEnergies w = world.link_energies();
    const double lost = start - k.translational - k.rotational + start_potential - potential();
    const double held = w.elastic + w.plastic + w.broken +
                        contact_spring_energy(world.state(), m.contact.tangential_ratio) +
                        world.contact_dissipation();
    c.brought = std::max(c.brought, start + start_potential - potential());
    c.worst = std::max(c.worst, std::abs(lost - held));
  }
  c.dissipated = world.contact_dissipation();
  c.wires = world.link_energies();
  c.broken = std::count(world.state().links.broken.begin(), world.state().links.broken.end(),
                        std::uint8_t{1});
  c.rebound = world.state().bodies.velocity[index_by_id(world.state().bodies.id)[block]].z();
  std::printf(
      "%.0f m/s: brought %.4f J; wires elastic %.4f, plastic %.4f, broken %.4f (%ld); "
      "contacts dissipated %.4f J; worst residual %.3e J (%.4f %%); block at %.3f m/s\n",
      speed, c.brought, c.wires.elastic, c.wires.plastic, c.wires.broken, c.broken, c.dissipated,
      c.worst, 100 * c.worst / c.brought, c.rebound);
  return c;
}

// (d) the kinetic and potential energy lost is what the wires hold, dissipated and took with
// them as they broke, what the contacts hold and what they dissipated, over the whole catch:
// at 5 m/s the net throws the block back (no wire breaks), at 15 m/s it tears through.
// within 1 % asked; 0.033 % and 0.025 % of the energy brought in, measured. the contacts'
// count is 2.2 % and 2.6 % of it: without it the balance would not close to 1 %.
TEST(Links, ABlockCaughtByANetThroughDissipativeContactsLosesWhatTheWiresAndContactsTake) {
  const Catch caught = catch_block(5, false);
  EXPECT_EQ(caught.broken, 0);
  EXPECT_GT(caught.rebound, 1.0);  // thrown back up
  EXPECT_GT(caught.wires.plastic, 0.3 * caught.brought);
  EXPECT_GT(caught.dissipated, 0.015 * caught.brought);
  EXPECT_LT(caught.worst, 1e-3 * caught.brought);
  const Catch torn = catch_block(15, true);
  EXPECT_GT(torn.broken, 0);
  EXPECT_GT(torn.wires.broken, 0.0);
  EXPECT_LT(torn.rebound, -5.0);  // through the net
  EXPECT_GT(torn.dissipated, 0.015 * torn.brought);
  EXPECT_LT(torn.worst, 1e-3 * torn.brought);
}

TEST(Links, NodesTouchGrainsButNotEachOther) {
  World world(net_model());
  BodyPose a, b, c;
  a.position = Vec3(0, 0, 0);
  b.position = Vec3(0.009, 0, 0);  // overlapping nodes of 1 cm
  c.position = Vec3(0, 0.009, 0);  // a grain overlapping node a
  world.add_node(node_shape, 0.01, 0.01, 2e9, a);
  world.add_node(node_shape, 0.01, 0.01, 2e9, b);
  world.add_body(testing::sphere_shape, 0.01, c);
  world.set_time_step(1e-6);
  world.step();
  const State& s = world.state();
  ASSERT_EQ(s.pairs.size(), 1u);
  EXPECT_EQ(s.bodies.shape[s.spheres.body[s.pairs.a[0]]], node_shape);
  EXPECT_EQ(s.bodies.shape[s.spheres.body[s.pairs.b[0]]], testing::sphere_shape);
  // a node's stiffness from its own modulus, its mass as given.
  EXPECT_DOUBLE_EQ(s.spheres.stiffness[0], 2e9 * 0.01);
  EXPECT_DOUBLE_EQ(s.bodies.mass[0], 0.01);
  EXPECT_DOUBLE_EQ(s.bodies.inertia[0].x(), 0.4 * 0.01 * 0.005 * 0.005);
  EXPECT_DOUBLE_EQ(s.spheres.stiffness[2], world.model().grain.young_modulus * 0.01);
}

TEST(Links, AWorldWithoutLinksNeverRunsTheStage) {
  World world(testing::test_model());
  BodyPose pose;
  world.add_body(testing::sphere_shape, 0.01, pose);
  world.set_time_step(1e-6);
  for (int i = 0; i < 10; ++i) world.step();
  EXPECT_EQ(world.stage_seconds()[static_cast<int>(Stage::links)], 0.0);
}

TEST(Links, ALinkNamesItsBodiesByIdAfterASort) {
  World world(net_model());
  for (int i = 0; i < 3; ++i) {
    BodyPose pose;
    pose.position = Vec3(0.1 * i, 0, 0);
    world.add_node(node_shape, 0.01, 0.01, 1e9, pose);
  }
  reorder_bodies(world.state(), {2, 1, 0});
  world.add_link(0, 1, 0, 0.1);
  const State& s = world.state();
  EXPECT_EQ(s.bodies.id[s.links.a[0]], 0u);
  EXPECT_EQ(s.bodies.id[s.links.b[0]], 1u);
  EXPECT_EQ(s.links.a[0], 2u);
}

TEST(Links, BadLinksAndWiresAreRefused) {
  World world(net_model());
  BodyPose pose;
  const Index a = world.add_node(node_shape, 0.01, 0.01, 1e9, pose);
  EXPECT_THROW(world.add_link(a, a, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(world.add_link(a, 7, 0, 0.1), std::invalid_argument);
  EXPECT_THROW(world.add_anchor_link(a, 0, 0, 0.1), std::invalid_argument);  // no anchor yet
  const Index anchor = world.add_anchor(Vec3::Zero());
  EXPECT_THROW(world.add_anchor_link(a, anchor, 1, 0.1), std::invalid_argument);  // no wire 1
  EXPECT_THROW(world.add_anchor_link(a, anchor, 0, 0.0), std::invalid_argument);
  EXPECT_EQ(world.add_anchor_link(a, anchor, 0, 0.1), 0u);
  Model bad = net_model();
  bad.wires[0].diameter = -1;
  try {
    World refused(bad);
    FAIL() << "a wire of negative diameter was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wire 0.diameter = -1 m"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace talus
