#include "runner/folder_lock.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "io/quote.h"

namespace talus::runner {
namespace {

namespace fs = std::filesystem;

struct Held {
  int fd = -1;
  int holders = 0;
};

// the folders this process holds: flock is per open file, so a second open of the same lock
// file in this process would refuse itself.
std::mutex held_lock;
std::map<std::string, Held>& held() {
  static std::map<std::string, Held> folders;
  return folders;
}

}  // namespace

std::string own_command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  std::string line = s.str();
  while (!line.empty() && line.back() == '\0') line.pop_back();
  for (char& c : line)
    if (c == '\0' || c == '\n') c = ' ';
  return io::quoted(line, 200);
}

FolderLock::FolderLock(const fs::path& folder) {
  std::error_code ec;
  if (fs::exists(folder, ec) && !fs::is_directory(folder, ec))
    throw OutputError(fmt::format("{}: exists and is not a folder", folder.string()));
  fs::create_directories(folder, ec);
  if (ec)
    throw OutputError(
        fmt::format("{}: cannot create the folder: {}", folder.string(), ec.message()));
  key_ = fs::canonical(folder, ec).string();
  if (ec) key_ = fs::absolute(folder).lexically_normal().string();
  const std::lock_guard<std::mutex> guard(held_lock);
  auto found = held().find(key_);
  if (found != held().end()) {
    ++found->second.holders;
    return;
  }
  const fs::path file = folder / lock_file;
  const int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0)
    throw OutputError(
        fmt::format("{}: cannot be written: {}", file.string(), std::strerror(errno)));
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char buffer[512] = {};
    const ssize_t n = ::pread(fd, buffer, sizeof buffer - 1, 0);
    ::close(fd);
    if (error != EWOULDBLOCK)
      throw OutputError(
          fmt::format("{}: cannot be locked: {}", file.string(), std::strerror(error)));
    std::string holder(buffer, n > 0 ? static_cast<std::size_t>(n) : 0);
    while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' ')) holder.pop_back();
    throw FolderBusy(fmt::format(
        "{}: another talus is writing this folder ({}); wait for it to end, or choose another "
        "folder",
        folder.string(), holder.empty() ? "its pid unknown" : io::quoted(holder, 120)));
  }
  const std::string me = fmt::format("pid {}: {}\n", ::getpid(), own_command_line());
  // without its note the lock still holds: a refused writer's message then says less.
  const bool noted = ::ftruncate(fd, 0) == 0 &&
                     ::pwrite(fd, me.data(), me.size(), 0) == static_cast<ssize_t>(me.size());
  (void)noted;
  held()[key_] = {fd, 1};
}

FolderLock::~FolderLock() {
  const std::lock_guard<std::mutex> guard(held_lock);
  auto found = held().find(key_);
  if (found == held().end()) return;
  if (--found->second.holders == 0) {
    ::close(found->second.fd);  // the kernel drops the lock
    held().erase(found);
  }
}

}  // namespace talus::runner
