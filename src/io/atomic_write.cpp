#include "io/atomic_write.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

namespace talus::io {

namespace fs = std::filesystem;

void write_atomically(const fs::path& path, const std::string& text) {
  const fs::path part = path.string() + ".part";
  std::error_code ignore;
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();  // the last bytes reach the disk here, or fail
    if (!out) {
      const std::string reason = std::strerror(errno);  // the failed open or write's
      fs::remove(part, ignore);
      throw std::runtime_error(fmt::format("{}: cannot be written: {}", part.string(), reason));
    }
  }
  std::error_code ec;
  fs::rename(part, path, ec);
  if (ec) {
    fs::remove(part, ignore);
    throw std::runtime_error(
        fmt::format("{}: cannot be renamed to {}: {}", part.string(), path.string(), ec.message()));
  }
}

}  // namespace talus::io
