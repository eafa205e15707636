#include "io/share_dir.h"

#include <fmt/format.h>

#include <cstdlib>
#include <string>
#include <system_error>
#include <vector>

namespace talus::io {
namespace {

namespace fs = std::filesystem;

// the files a share folder must hold: a candidate lacking one is passed over.
std::vector<fs::path> share_files(const ShareDir& dir) {
  return {dir.scripts / "plot_report.py", dir.scripts / "plot_ensemble.py",
          dir.scripts / "plot_calibration.py", dir.data / "paper-values.json"};
}

// the first file the candidate lacks, or nothing when it holds them all.
std::optional<fs::path> missing_file(const ShareDir& dir) {
  for (const auto& file : share_files(dir)) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return file;
  }
  return std::nullopt;
}

}  // namespace

ShareSearch share_search_from_environment() {
  ShareSearch search;
  const char* value = std::getenv("TALUS_SHARE_DIR");
  if (value != nullptr && *value != '\0') search.talus_share_dir = fs::path(value);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) search.executable = exe;
#ifdef TALUS_SOURCE_DIR
  search.source_dir = fs::path(TALUS_SOURCE_DIR);
#endif
  return search;
}

ShareDir share_dir(const ShareSearch& search) {
  std::vector<std::string> tried;
  const auto give_up = [&]() -> PythonError {
    std::string list;
    for (const auto& t : tried) list += "\n  " + t;
    return PythonError(fmt::format(
        "talus's share folder (the plotting scripts and paper-values.json) is not found; "
        "tried:{}\nset TALUS_SHARE_DIR to one (an installed <prefix>/share/talus)",
        list.empty() ? std::string("\n  (nothing: no executable path, no source tree)") : list));
  };

  // an explicit choice is not second-guessed: one lacking a file is an error, not a fallback.
  if (search.talus_share_dir) {
    const ShareDir dir{*search.talus_share_dir, *search.talus_share_dir};
    if (auto file = missing_file(dir)) {
      tried.push_back(
          fmt::format("TALUS_SHARE_DIR={} (no {})", dir.scripts.string(), file->string()));
      throw give_up();
    }
    return dir;
  }
  if (search.executable) {
    const fs::path installed = search.executable->parent_path().parent_path() / "share" / "talus";
    const ShareDir dir{installed, installed};
    auto file = missing_file(dir);
    if (!file) return dir;
    tried.push_back(fmt::format("{}, beside the binary {} (no {})", installed.string(),
                                search.executable->string(), file->string()));
  }
  if (search.source_dir) {
    const ShareDir dir{*search.source_dir / "share", *search.source_dir / "data"};
    auto file = missing_file(dir);
    if (!file) return dir;
    tried.push_back(
        fmt::format("the source tree {} (no {})", search.source_dir->string(), file->string()));
  }
  throw give_up();
}

}  // namespace talus::io
