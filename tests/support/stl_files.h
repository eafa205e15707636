#pragma once
// stl files written by tests: a box as twelve facets, in ascii or binary, into a temp folder.
#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "engine/vec.h"

namespace talus::testing {

using Facet = std::array<Vec3, 3>;

// the twelve facets of the axis-aligned box [lower, upper], each corner order giving an outward
// normal, two per face, split along one diagonal.
inline std::vector<Facet> box_facets(const Vec3& lower, const Vec3& upper) {
  std::vector<Facet> out;
  for (int axis = 0; axis < 3; ++axis) {
    const int j = (axis + 1) % 3, k = (axis + 2) % 3;
    for (const bool high : {false, true}) {
      auto corner = [&](bool at_j, bool at_k) {
        Vec3 p;
        p[axis] = high ? upper[axis] : lower[axis];
        p[j] = at_j ? upper[j] : lower[j];
        p[k] = at_k ? upper[k] : lower[k];
        return p;
      };
      const Vec3 p00 = corner(false, false), p10 = corner(true, false), p11 = corner(true, true),
                 p01 = corner(false, true);
      // (e_j x e_k) = e_axis: counter-clockwise in (j, k) points along +axis.
      if (high) {
        out.push_back({p00, p10, p11});
        out.push_back({p00, p11, p01});
      } else {
        out.push_back({p00, p11, p10});
        out.push_back({p00, p01, p11});
      }
    }
  }
  return out;
}

inline std::filesystem::path temp_folder(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("talus-test-" + name);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_ascii_stl(const std::filesystem::path& file, const std::vector<Facet>& facets) {
  std::ofstream out(file);
  out.precision(17);
  out << "solid test box\n";
  for (const Facet& f : facets) {
    const Vec3 n = (f[1] - f[0]).cross(f[2] - f[0]).normalized();
    out << "  facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n    outer loop\n";
    for (const Vec3& v : f) out << "      vertex " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid test box\n";
}

// header: 80 bytes (beginning with "solid" when asked, as some exporters write), then the count.
inline void write_binary_stl(const std::filesystem::path& file, const std::vector<Facet>& facets,
                             bool header_says_solid = true) {
  std::ofstream out(file, std::ios::binary);
  char header[80] = {};
  if (header_says_solid) std::memcpy(header, "solid binary box", 16);
  out.write(header, 80);
  const std::uint32_t count = static_cast<std::uint32_t>(facets.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const Facet& f : facets) {
    const Vec3 n = (f[1] - f[0]).cross(f[2] - f[0]).normalized();
    float values[12];
    for (int c = 0; c < 3; ++c) values[c] = static_cast<float>(n[c]);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) values[3 + 3 * k + c] = static_cast<float>(f[k][c]);
    out.write(reinterpret_cast<const char*>(values), sizeof values);
    const std::uint16_t attribute = 0;
    out.write(reinterpret_cast<const char*>(&attribute), 2);
  }
}

}  // namespace talus::testing
