#include "engine/hexagonal_net.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace talus {
namespace {

HexagonalNetSpec mesh_8x10() {
  HexagonalNetSpec s;
  s.mesh_opening = 0.08;
  s.twist_length = 0.04;
  s.rise = 0.03;
  s.wire_diameter = 0.0027;
  s.border_diameter = 0.0034;
  s.columns = 4;
  s.rows = 5;
  return s;
}

TEST(HexagonalNet, CountsOfNodesAndLinks) {
  const NetMesh net = hexagonal_net(mesh_8x10());
  // 3 full rows of 4 twists, 2 shifted rows of 3: 18 twists, two nodes each.
  EXPECT_EQ(net.node.size(), 36u);
  int twists = 0, singles = 0, borders = 0;
  for (const NetLink& l : net.link) {
    twists += l.wire == NetWire::twist;
    singles += l.wire == NetWire::single;
    borders += l.wire == NetWire::border;
  }
  EXPECT_EQ(twists, 18);
  EXPECT_EQ(singles, 2 * 3 * 4);  // 2 a shifted twist and a row gap, 3 a row, 4 gaps
  // 3 links along the bottom and the top, 2 along each side (between 3 full rows).
  EXPECT_EQ(borders, 3 + 3 + 2 + 2);
  EXPECT_EQ(net.bottom.size(), 4u);
  EXPECT_EQ(net.top.size(), 4u);
  EXPECT_EQ(net.left.size(), 6u);
  EXPECT_EQ(net.right.size(), 6u);
  EXPECT_DOUBLE_EQ(net.width, 0.24);
  EXPECT_DOUBLE_EQ(net.height, 4 * 0.07 + 0.04);
}

TEST(HexagonalNet, LinkLengthsByWire) {
  const NetMesh net = hexagonal_net(mesh_8x10());
  const double single = std::hypot(0.04, 0.03);       // half an opening across, a rise up
  const double side = 0.04 + 2 * 0.03, along = 0.08;  // border: up a side, along an edge
  for (const NetLink& l : net.link) {
    EXPECT_DOUBLE_EQ(l.rest_length, (net.node[l.b] - net.node[l.a]).norm());
    switch (l.wire) {
      case NetWire::twist:
        EXPECT_NEAR(l.rest_length, 0.04, 1e-15);
        EXPECT_EQ(net.node[l.a].x(), net.node[l.b].x());
        break;
      case NetWire::single:
        EXPECT_NEAR(l.rest_length, single, 1e-15);
        break;
      case NetWire::border:
        EXPECT_NEAR(l.rest_length, net.node[l.a].x() == net.node[l.b].x() ? side : along, 1e-15);
        break;
    }
  }
}

TEST(HexagonalNet, EveryInnerNodeHasATwistAndTwoSingleWires) {
  const NetMesh net = hexagonal_net(mesh_8x10());
  std::vector<int> twist(net.node.size()), single(net.node.size());
  for (const NetLink& l : net.link) {
    for (std::uint32_t n : {l.a, l.b}) {
      twist[n] += l.wire == NetWire::twist;
      single[n] += l.wire == NetWire::single;
    }
  }
  int inner = 0;
  for (size_t n = 0; n < net.node.size(); ++n) {
    EXPECT_EQ(twist[n], 1) << n;
    const Vec3& x = net.node[n];
    const bool bottom_or_top = x.y() == 0 || std::abs(x.y() - net.height) < 1e-12;
    const bool side = x.x() == 0 || std::abs(x.x() - net.width) < 1e-12;
    if (!bottom_or_top && !side) {
      EXPECT_EQ(single[n], 2) << n;
      ++inner;
    }
    if (bottom_or_top) {
      EXPECT_LE(single[n], 2) << n;
    }
  }
  EXPECT_GT(inner, 10);
}

TEST(HexagonalNet, TheWiresMassIsLumpedAtTheNodes) {
  const HexagonalNetSpec s = mesh_8x10();
  const NetMesh net = hexagonal_net(s);
  const double mesh = std::numbers::pi * 0.0027 * 0.0027 / 4;
  const double border = std::numbers::pi * 0.0034 * 0.0034 / 4;
  // every wire's length by kind: 18 twists of two wires, 24 singles, the border.
  const double expected = 7850 * (18 * 0.04 * 2 * mesh + 24 * std::hypot(0.04, 0.03) * mesh +
                                  (6 * 0.08 + 4 * 0.1) * border);
  double total = 0;
  for (double m : net.mass) {
    EXPECT_GT(m, 0);
    total += m;
  }
  EXPECT_NEAR(total, expected, 1e-12 * expected);
}

TEST(HexagonalNet, BadSpecsNameTheField) {
  HexagonalNetSpec s = mesh_8x10();
  s.rows = 4;
  EXPECT_NE(hexagonal_net_error(s, "barrier.net").find("barrier.net.rows = 4"), std::string::npos);
  EXPECT_THROW(hexagonal_net(s), std::invalid_argument);
  s = mesh_8x10();
  s.mesh_opening = -0.08;
  EXPECT_NE(hexagonal_net_error(s, "barrier.net").find("barrier.net.mesh_opening = -0.08"),
            std::string::npos);
  s = mesh_8x10();
  s.columns = 1;
  EXPECT_NE(hexagonal_net_error(s, "n").find("n.columns = 1"), std::string::npos);
  EXPECT_EQ(hexagonal_net_error(mesh_8x10(), "n"), "");
}

}  // namespace
}  // namespace talus
