#include "analysis/atomic_write.h"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>
#include <system_error>

namespace talus::analysis {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path part = path.string() + ".part";
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(fmt::format("{}: cannot be written", part.string()));
  }
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec)
    throw std::runtime_error(
        fmt::format("{}: cannot be renamed to {}: {}", part.string(), path.string(), ec.message()));
}

}  // namespace talus::analysis
