#include "scenario/stl.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>

#include "io/input_file.h"

namespace talus::scenario {
namespace {

constexpr std::size_t binary_header = 80, binary_facet = 50;  // unit: bytes

// whitespace-separated words of an ascii stl, with the line each one is on.
class Words {
 public:
  Words(std::string_view text, const std::string& source) : text_(text), source_(source) {}

  // the next word, or "" at the end.
  std::string_view next() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) {
      line_ += text_[at_] == '\n';
      ++at_;
    }
    const std::size_t begin = at_;
    while (at_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
    return text_.substr(begin, at_ - begin);
  }
  // the rest of the current line (a solid's name).
  void skip_line() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }
  void expect(std::string_view word) {
    const std::string_view got = next();
    if (got != word) fail(fmt::format("expected '{}', found {}", word, shown(got)));
  }
  double number() {
    const std::string_view got = next();
    double value = 0;
    const auto [end, error] = std::from_chars(got.data(), got.data() + got.size(), value);
    if (got.empty() || error != std::errc() || end != got.data() + got.size() ||
        !std::isfinite(value))
      fail(fmt::format("expected a finite number, found {}", shown(got)));
    return value;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw StlError(fmt::format("{}: line {}: {}", source_, line_, what));
  }

  static std::string shown(std::string_view word) {
    return word.empty() ? "the end of the file" : fmt::format("'{}'", word);
  }

 private:
  std::string_view text_;
  const std::string& source_;
  std::size_t at_ = 0;
  int line_ = 1;
};

Vec3 placed(const Vec3& v, const StlPlacement& p) {
  return p.scale * v + p.offset;
}

TriangleMesh parse_ascii(std::string_view text, const std::string& source,
                         const StlPlacement& placement) {
  TriangleMesh mesh;
  Words words(text, source);
  words.expect("solid");
  words.skip_line();  // the name, possibly empty or of several words
  for (;;) {
    const std::string_view word = words.next();
    if (word == "endsolid") break;
    if (word != "facet")
      words.fail(fmt::format("expected 'facet' or 'endsolid', found {}", Words::shown(word)));
    words.expect("normal");
    for (int c = 0; c < 3; ++c) words.number();  // ignored: taken from the corners
    words.expect("outer");
    words.expect("loop");
    std::array<Vec3, 3> corners;
    for (Vec3& corner : corners) {
      words.expect("vertex");
      for (int c = 0; c < 3; ++c) corner[c] = words.number();
      corner = placed(corner, placement);
    }
    words.expect("endloop");
    words.expect("endfacet");
    mesh.triangles.push_back(corners);
  }
  if (mesh.triangles.empty()) words.fail("no facets");
  return mesh;
}

TriangleMesh parse_binary(std::string_view bytes, const std::string& source,
                          const StlPlacement& placement) {
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + binary_header, sizeof count);  // little-endian, as x86
  TriangleMesh mesh;
  mesh.triangles.reserve(count);
  for (std::uint32_t f = 0; f < count; ++f) {
    const char* facet = bytes.data() + binary_header + 4 + binary_facet * f;
    float values[12];  // normal, three corners
    std::memcpy(values, facet, sizeof values);
    std::array<Vec3, 3> corners;
    for (int k = 0; k < 3; ++k) {
      for (int c = 0; c < 3; ++c) {
        const float v = values[3 + 3 * k + c];
        if (!std::isfinite(v))
          throw StlError(
              fmt::format("{}: facet {}: corner {} is not finite", source, f + 1, k + 1));
        corners[k][c] = v;
      }
      corners[k] = placed(corners[k], placement);
    }
    mesh.triangles.push_back(corners);
  }
  if (mesh.triangles.empty()) throw StlError(fmt::format("{}: no facets", source));
  return mesh;
}

bool binary_size_matches(std::string_view bytes) {
  if (bytes.size() < binary_header + 4) return false;
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + binary_header, sizeof count);
  return bytes.size() == binary_header + 4 + binary_facet * static_cast<std::size_t>(count);
}

}  // namespace

TriangleMesh parse_stl(std::string_view bytes, const std::string& source,
                       const StlPlacement& placement) {
  if (!(placement.scale > 0) || !std::isfinite(placement.scale) || !placement.offset.allFinite())
    throw StlError(fmt::format("{}: scale must be finite and > 0, offset finite", source));
  if (binary_size_matches(bytes)) return parse_binary(bytes, source, placement);
  std::string binary_size;  // why it is not binary
  if (bytes.size() >= binary_header + 4) {
    std::uint32_t count = 0;
    std::memcpy(&count, bytes.data() + binary_header, sizeof count);
    binary_size = fmt::format("{} bytes where a header of {} facets needs {}", bytes.size(), count,
                              binary_header + 4 + binary_facet * std::size_t{count});
  }
  const std::size_t first = bytes.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && bytes.substr(first, 5) == "solid") {
    // a binary file whose header begins with "solid" but whose size is off (cut short) reads as
    // broken ascii: say both.
    const bool has_nul = bytes.find('\0') != std::string_view::npos;
    try {
      return parse_ascii(bytes, source, placement);
    } catch (const StlError& e) {
      if (!has_nul || binary_size.empty()) throw;
      throw StlError(fmt::format("{} (read as ascii; as binary it is {})", e.what(), binary_size));
    }
  }
  if (!binary_size.empty())
    throw StlError(
        fmt::format("{}: neither ascii (no leading 'solid') nor binary ({})", source, binary_size));
  throw StlError(
      fmt::format("{}: neither ascii (no leading 'solid') nor binary ({} bytes, "
                  "shorter than the 84-byte header)",
                  source, bytes.size()));
}

TriangleMesh read_stl(const std::filesystem::path& file, const StlPlacement& placement) {
  if (const auto what = io::not_a_file(file))
    throw StlError(fmt::format("{}: is {}, not an stl file", file.string(), *what));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw StlError(fmt::format("{}: cannot read the stl file", file.string()));
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return parse_stl(bytes.str(), file.string(), placement);
}

std::vector<Wall> mesh_walls(const TriangleMesh& mesh, const WallMaterial& material,
                             std::uint32_t mesh_id, const std::string& name) {
  std::vector<Wall> walls;
  walls.reserve(mesh.triangles.size());
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& [a, b, c] = mesh.triangles[f];
    if ((b - a).cross(c - a).squaredNorm() == 0) continue;
    walls.push_back(triangle_wall(fmt::format("{} {}", name, f + 1), a, b, c, mesh_id, material));
  }
  return walls;
}

}  // namespace talus::scenario
