#include "engine/square_net.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace talus {
namespace {

SquareNetSpec grid_5x4() {
  SquareNetSpec s;
  s.opening_x = 0.05;
  s.opening_y = 0.04;
  s.columns = 5;
  s.rows = 4;
  return s;
}

// 5 x 4 nodes: 4 links a row (4 rows) and 3 a column (5 columns); the edges' of the border wire.
TEST(SquareNet, CountsOfNodesLinksAndEdges) {
  const NetMesh net = square_net(grid_5x4());
  EXPECT_EQ(net.node.size(), 20u);
  ASSERT_EQ(net.link.size(), 4u * 4 + 3u * 5);
  int border = 0;
  for (const NetLink& l : net.link) border += l.wire == NetWire::border;
  EXPECT_EQ(border, 2 * 4 + 2 * 3);  // bottom and top rows, left and right columns
  EXPECT_EQ(net.bottom.size(), 5u);
  EXPECT_EQ(net.left.size(), 4u);
  EXPECT_NEAR(net.width, 0.2, 1e-15);
  EXPECT_NEAR(net.height, 0.12, 1e-15);
  for (const NetLink& l : net.link)
    EXPECT_NEAR((net.node[l.b] - net.node[l.a]).norm(), l.rest_length, 1e-15);
}

// the wire lumped at the nodes weighs what the wire does: each link's length times its area
// and density, summed.
TEST(SquareNet, TheNodesWeighTheWire) {
  const SquareNetSpec s = grid_5x4();
  const NetMesh net = square_net(s);
  const double mesh = std::numbers::pi * s.wire_diameter * s.wire_diameter / 4;
  const double border = std::numbers::pi * s.border_diameter * s.border_diameter / 4;
  // mesh wire: 2 inner rows x 4 links x 0.05 m, 3 inner columns x 3 links x 0.04 m; border:
  // 2 x 4 x 0.05 + 2 x 3 x 0.04 m.
  const double expected =
      s.wire_density * (mesh * (8 * 0.05 + 9 * 0.04) + border * (8 * 0.05 + 6 * 0.04));
  double total = 0;
  for (double m : net.mass) total += m;
  EXPECT_NEAR(total, expected, 1e-12 * expected);
}

TEST(SquareNet, RefusesWhatCannotBeBuilt) {
  SquareNetSpec s = grid_5x4();
  s.rows = 1;
  EXPECT_NE(square_net_error(s, "net").find("net.columns x rows = 5 x 1"), std::string::npos);
  EXPECT_THROW(square_net(s), std::invalid_argument);
  s = grid_5x4();
  s.opening_y = 0;
  EXPECT_NE(square_net_error(s, "n").find("n.opening_y = 0"), std::string::npos);
}

}  // namespace
}  // namespace talus
