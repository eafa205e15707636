#pragma once
// the whole of a file, for byte-for-byte comparisons of run outputs.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace talus::testing {

inline std::string file_bytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace talus::testing
