#include "engine/hexagonal_net.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace talus {
namespace {

std::string refused(const std::string& name, const std::string& field, double value,
                    const std::string& why) {
  std::ostringstream out;
  out << name << "." << field << " = " << value << ": " << why;
  return out.str();
}

}  // namespace

std::string hexagonal_net_error(const HexagonalNetSpec& s, const std::string& name) {
  const std::pair<const char*, double> lengths[] = {{"mesh_opening", s.mesh_opening},
                                                    {"twist_length", s.twist_length},
                                                    {"rise", s.rise},
                                                    {"wire_diameter", s.wire_diameter},
                                                    {"border_diameter", s.border_diameter},
                                                    {"wire_density", s.wire_density}};
  for (const auto& [field, value] : lengths)
    if (!(value > 0) || !std::isfinite(value)) return refused(name, field, value, "must be > 0");
  if (s.columns < 2) return refused(name, "columns", s.columns, "a net needs 2 or more");
  if (s.rows < 3 || s.rows % 2 == 0)
    return refused(name, "rows", s.rows, "must be odd and 3 or more (full first and last rows)");
  return "";
}

NetMesh hexagonal_net(const HexagonalNetSpec& s) {
  const std::string error = hexagonal_net_error(s, "net");
  if (!error.empty()) throw std::invalid_argument(error);
  NetMesh net;
  const double a = s.twist_length, pitch = s.twist_length + s.rise;  // unit: m
  // the first twist of each row: its bottom node is 2 first[r], its top one 2 first[r] + 1.
  std::vector<std::uint32_t> first(s.rows + 1, 0);
  for (int r = 0; r < s.rows; ++r) {
    const int count = r % 2 == 0 ? s.columns : s.columns - 1;
    const double shift = r % 2 == 0 ? 0.0 : 0.5 * s.mesh_opening;
    for (int i = 0; i < count; ++i) {
      const double x = shift + i * s.mesh_opening, y = r * pitch;
      net.node.push_back(Vec3(x, y, 0));
      net.node.push_back(Vec3(x, y + a, 0));
    }
    first[r + 1] = first[r] + static_cast<std::uint32_t>(count);
  }
  auto bottom_of = [&](int r, int i) { return 2 * (first[r] + i); };
  auto top_of = [&](int r, int i) { return 2 * (first[r] + i) + 1; };
  auto join = [&](std::uint32_t p, std::uint32_t q, NetWire wire) {
    net.link.push_back({p, q, (net.node[q] - net.node[p]).norm(), wire});
  };
  for (int r = 0; r < s.rows; ++r)
    for (std::uint32_t t = first[r]; t < first[r + 1]; ++t) join(2 * t, 2 * t + 1, NetWire::twist);
  // between a full row and a shifted one, shifted twist j meets full twists j and j + 1.
  for (int r = 0; r + 1 < s.rows; ++r) {
    for (int j = 0; j + 1 < s.columns; ++j) {
      for (int i : {j, j + 1}) {
        if (r % 2 == 0)
          join(top_of(r, i), bottom_of(r + 1, j), NetWire::single);
        else
          join(top_of(r, j), bottom_of(r + 1, i), NetWire::single);
      }
    }
  }
  const int last = s.rows - 1;
  for (int i = 0; i < s.columns; ++i) {
    net.bottom.push_back(bottom_of(0, i));
    net.top.push_back(top_of(last, i));
  }
  for (int r = 0; r < s.rows; r += 2) {
    for (int i : {0, s.columns - 1}) {
      std::vector<std::uint32_t>& edge = i == 0 ? net.left : net.right;
      edge.push_back(bottom_of(r, i));
      edge.push_back(top_of(r, i));
    }
  }
  for (const std::vector<std::uint32_t>* edge : {&net.bottom, &net.top})
    for (size_t k = 0; k + 1 < edge->size(); ++k) join((*edge)[k], (*edge)[k + 1], NetWire::border);
  // along a side the border wire runs from a twist's top to the next full row's twist bottom;
  // the twist itself is already a link.
  for (const std::vector<std::uint32_t>* edge : {&net.left, &net.right})
    for (size_t k = 1; k + 1 < edge->size(); k += 2)
      join((*edge)[k], (*edge)[k + 1], NetWire::border);
  const double mesh_area = std::numbers::pi * s.wire_diameter * s.wire_diameter / 4;
  const double border_area = std::numbers::pi * s.border_diameter * s.border_diameter / 4;
  lump_wire_mass(net, mesh_area, border_area, s.wire_density);
  net.width = (s.columns - 1) * s.mesh_opening;
  net.height = last * pitch + a;
  return net;
}

}  // namespace talus
