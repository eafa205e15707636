// the checkpoint's optional section of links: written only for a world with links, read back
// whole, a run continued from it the same bytes as one never stopped, and a corrupt one
// refused.
#include "runner/checkpoint.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "engine/scene.h"
#include "engine/world.h"

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

Model net_model() {
  Model m = testing::test_model();
  m.gravity = Vec3(0, 0, -9.81);
  m.shapes.push_back(node_template());
  WireSpec w;
  w.diameter = 0.002;
  w.curve = {{0.002, 2.6e8}, {0.02, 3.2e8}, {0.05, 3.8e8}};
  m.wires = {w};
  return m;
}

// a line of 4 nodes between two anchors, sagging, with a grain on it.
World line_world() {
  World world(net_model());
  world.set_time_step(1e-5);
  std::vector<Index> nodes;
  for (int i = 0; i < 4; ++i) {
    BodyPose pose;
    pose.position = Vec3(0.05 * (i + 1), 0, 0);
    nodes.push_back(world.add_node(2, 0.01, 0.02, 1e9, pose));
  }
  for (int i = 0; i + 1 < 4; ++i) world.add_link(nodes[i], nodes[i + 1], 0, 0.05);
  world.add_anchor_link(nodes[0], world.add_anchor(Vec3::Zero()), 0, 0.05);
  world.add_anchor_link(nodes[3], world.add_anchor(Vec3(0.25, 0, 0)), 0, 0.05);
  BodyPose grain;
  grain.position = Vec3(0.125, 0, 0.02);
  world.add_body(testing::sphere_shape, 0.02, grain);
  return world;
}

std::string file_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string bytes_after(World& world, int steps) {
  for (int i = 0; i < steps; ++i) world.step();
  const State& s = world.state();
  std::string out;
  for (const Vec3& x : s.bodies.position) out.append(reinterpret_cast<const char*>(x.data()), 24);
  for (double t : s.links.tension) out.append(reinterpret_cast<const char*>(&t), 8);
  return out;
}

TEST(Checkpoint, LinksComeBackWholeAndTheRunGoesOnAsIfNeverStopped) {
  World world = line_world();
  for (int i = 0; i < 400; ++i) world.step();
  Checkpoint c;
  c.scenario_json = "{}";
  c.state = world.state();
  ASSERT_GT(c.state.links.tension[1], 0.0);  // the wires carry the sag
  const fs::path dir = fs::temp_directory_path() / "talus_checkpoint_links_test";
  fs::create_directories(dir);
  write_checkpoint(dir / "with.bin", c);
  Checkpoint bare = c;
  bare.state.links = LinkArrays{};
  write_checkpoint(dir / "without.bin", bare);
  // without links no section: the bytes of a world without links are this version's; with
  // links, the same bytes and the section after them.
  const std::string with = file_bytes(dir / "with.bin"), without = file_bytes(dir / "without.bin");
  const size_t header = 8 + 4 + 8;
  ASSERT_GT(with.size(), without.size());
  EXPECT_EQ(with.compare(header, without.size() - header, without, header), 0);
  EXPECT_EQ(with.find("ATLINKS1"), without.size());
  EXPECT_EQ(without.find("ATLINKS1"), std::string::npos);

  const Checkpoint back = read_checkpoint(dir / "with.bin");
  const LinkArrays &a = c.state.links, &b = back.state.links;
  EXPECT_EQ(a.a, b.a);
  EXPECT_EQ(a.b, b.b);
  EXPECT_EQ(a.to_anchor, b.to_anchor);
  EXPECT_EQ(a.rest_length, b.rest_length);
  EXPECT_EQ(a.force_area, b.force_area);
  EXPECT_EQ(a.plastic_strain, b.plastic_strain);
  EXPECT_EQ(a.largest_strain, b.largest_strain);
  EXPECT_EQ(a.broken, b.broken);
  EXPECT_EQ(a.tension, b.tension);
  EXPECT_EQ(a.anchor_position, b.anchor_position);
  EXPECT_EQ(a.anchor_force, b.anchor_force);
  EXPECT_EQ(a.broken_energy, b.broken_energy);
  EXPECT_TRUE(read_checkpoint(dir / "without.bin").state.links.a.empty());

  World resumed(net_model());
  resumed.set_time_step(1e-5);
  resumed.restore_state(back.state);
  EXPECT_EQ(bytes_after(resumed, 300), bytes_after(world, 300));
  fs::remove_all(dir);
}

TEST(Checkpoint, ALinkToABodyThatDoesNotExistIsRefused) {
  World world = line_world();
  Checkpoint c;
  c.state = world.state();
  c.state.links.a[0] = 99;
  const fs::path dir = fs::temp_directory_path() / "talus_checkpoint_bad_link_test";
  fs::create_directories(dir);
  write_checkpoint(dir / "bad.bin", c);
  try {
    read_checkpoint(dir / "bad.bin");
    FAIL() << "a link to body 99 of 5 was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find("a link to a body or anchor that does not exist"),
              std::string::npos)
        << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace talus::runner
