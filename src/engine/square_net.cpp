#include "engine/square_net.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace talus {

std::string square_net_error(const SquareNetSpec& s, const std::string& name) {
  const std::pair<const char*, double> lengths[] = {{"opening_x", s.opening_x},
                                                    {"opening_y", s.opening_y},
                                                    {"wire_diameter", s.wire_diameter},
                                                    {"border_diameter", s.border_diameter},
                                                    {"wire_density", s.wire_density}};
  std::ostringstream out;
  for (const auto& [field, value] : lengths) {
    if (value > 0 && std::isfinite(value)) continue;
    out << name << "." << field << " = " << value << ": must be > 0";
    return out.str();
  }
  if (s.columns < 2 || s.rows < 2) {
    out << name << ".columns x rows = " << s.columns << " x " << s.rows << ": 2 or more each";
    return out.str();
  }
  return "";
}

NetMesh square_net(const SquareNetSpec& s) {
  const std::string error = square_net_error(s, "net");
  if (!error.empty()) throw std::invalid_argument(error);
  NetMesh net;
  const int c = s.columns, r = s.rows;
  auto at = [c](int i, int j) { return static_cast<std::uint32_t>(j * c + i); };
  for (int j = 0; j < r; ++j)
    for (int i = 0; i < c; ++i) net.node.push_back(Vec3(i * s.opening_x, j * s.opening_y, 0));
  // a link along an edge is the border wire's.
  for (int j = 0; j < r; ++j)
    for (int i = 0; i + 1 < c; ++i)
      net.link.push_back({at(i, j), at(i + 1, j), s.opening_x,
                          j == 0 || j == r - 1 ? NetWire::border : NetWire::single});
  for (int i = 0; i < c; ++i)
    for (int j = 0; j + 1 < r; ++j)
      net.link.push_back({at(i, j), at(i, j + 1), s.opening_y,
                          i == 0 || i == c - 1 ? NetWire::border : NetWire::single});
  for (int i = 0; i < c; ++i) {
    net.bottom.push_back(at(i, 0));
    net.top.push_back(at(i, r - 1));
  }
  for (int j = 0; j < r; ++j) {
    net.left.push_back(at(0, j));
    net.right.push_back(at(c - 1, j));
  }
  lump_wire_mass(net, std::numbers::pi * s.wire_diameter * s.wire_diameter / 4,
                 std::numbers::pi * s.border_diameter * s.border_diameter / 4, s.wire_density);
  net.width = (c - 1) * s.opening_x;
  net.height = (r - 1) * s.opening_y;
  return net;
}

}  // namespace talus
