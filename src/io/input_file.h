#pragma once
// what a path given as an input file is, when it is not a file: a folder read as a scenario
// gave the default test with every key at its default, and a pipe would block the read.
#include <filesystem>
#include <optional>
#include <string>

namespace talus::io {

// "a folder", "a device", "a pipe", "a socket" or "not a regular file" for a path that exists
// and is no regular file (after links); none for a file, or for a path that is not there (the
// reader's own error names it).
inline std::optional<std::string> not_a_file(const std::filesystem::path& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status s = fs::status(path, ec);
  if (ec || !fs::exists(s) || fs::is_regular_file(s)) return std::nullopt;
  if (fs::is_directory(s)) return "a folder";
  if (fs::is_block_file(s) || fs::is_character_file(s)) return "a device";
  if (fs::is_fifo(s)) return "a pipe";
  if (fs::is_socket(s)) return "a socket";
  return "not a regular file";
}

}  // namespace talus::io
