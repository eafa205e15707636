#include "runner/output_files.h"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>

#include "io/atomic_write.h"

namespace talus::runner {

namespace fs = std::filesystem;

namespace {

// whether the folder holds nothing but its lock file (an empty folder, to a new run).
bool holds_only_its_lock(const fs::path& folder) {
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.path().filename() != lock_file) return false;
  return true;
}

}  // namespace

void remove_all_but_lock(const fs::path& folder, std::error_code& ec) {
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.path().filename() == lock_file) continue;
    fs::remove_all(entry.path(), ec);
    if (ec) return;
  }
}

void prepare_output_folder(const fs::path& folder, bool force) {
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder, ec))
      throw OutputError(fmt::format("--out {}: exists and is not a folder", folder.string()));
    if (!holds_only_its_lock(folder)) {
      if (!fs::exists(folder / run_marker, ec))
        throw OutputError(fmt::format(
            "--out {}: the folder holds files that are not a talus run; choose another folder",
            folder.string()));
      if (!force)
        throw OutputError(fmt::format(
            "--out {}: holds a previous talus run; give --force to replace it", folder.string()));
      remove_all_but_lock(folder, ec);
      if (ec)
        throw OutputError(fmt::format("--out {}: cannot remove the previous run: {}",
                                      folder.string(), ec.message()));
    }
  }
  fs::create_directories(folder, ec);
  if (ec)
    throw OutputError(
        fmt::format("--out {}: cannot create the folder: {}", folder.string(), ec.message()));
  std::ofstream marker(folder / run_marker);
  marker << "talus run folder\n";
  if (!marker)
    throw OutputError(fmt::format("--out {}: the folder cannot be written", folder.string()));
}

PartFile::PartFile(fs::path final_path)
    : final_path_(std::move(final_path)), part_path_(final_path_.string() + ".part") {
  out_.open(part_path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw OutputError(fmt::format("{}: cannot be written", part_path_.string()));
}

PartFile::PartFile(fs::path final_path, std::uint64_t resume_length)
    : final_path_(std::move(final_path)), part_path_(final_path_.string() + ".part") {
  std::error_code ec;
  const auto size = fs::file_size(part_path_, ec);
  if (ec || size < resume_length)
    throw OutputError(
        fmt::format("{}: missing or shorter ({} bytes) than the checkpoint records ({})",
                    part_path_.string(), ec ? 0 : size, resume_length));
  fs::resize_file(part_path_, resume_length, ec);
  if (ec)
    throw OutputError(fmt::format("{}: cannot be cut back: {}", part_path_.string(), ec.message()));
  out_.open(part_path_, std::ios::binary | std::ios::app);
  if (!out_) throw OutputError(fmt::format("{}: cannot be written", part_path_.string()));
}

namespace {
[[noreturn]] void write_failed(const fs::path& part) {
  const std::string reason = std::strerror(errno);  // the failed write's
  throw WriteError(fmt::format("{}: write failed: {}", part.string(), reason));
}
}  // namespace

void PartFile::check() {
  if (!out_) write_failed(part_path_);
}

std::uint64_t PartFile::length() {
  out_.flush();
  if (!out_) write_failed(part_path_);
  std::error_code ec;
  const auto size = fs::file_size(part_path_, ec);
  if (ec) throw WriteError(fmt::format("{}: {}", part_path_.string(), ec.message()));
  return static_cast<std::uint64_t>(size);
}

PartFile::~PartFile() {
  if (!done_ && out_.is_open()) out_.flush();
}

void PartFile::finish() {
  out_.close();
  if (!out_) write_failed(part_path_);
  std::error_code ec;
  fs::rename(part_path_, final_path_, ec);
  if (ec)
    throw WriteError(fmt::format("{}: cannot be renamed: {}", part_path_.string(), ec.message()));
  done_ = true;
}

void write_file(const fs::path& path, const std::string& text) {
  try {
    io::write_atomically(path, text);
  } catch (const std::runtime_error& e) {
    throw WriteError(e.what());
  }
}

}  // namespace talus::runner
