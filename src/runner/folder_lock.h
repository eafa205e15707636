#pragma once
// one live writer per folder: an advisory lock (flock) on DIR/.talus-lock, taken before anything
// in the folder is touched and released by the kernel when the process ends, however it ends,
// so a kill -9 leaves no stale lock. the file keeps the holder's pid and command line for the
// message of whoever is refused. a process may take the lock on a folder it holds already (a
// sweep's case: the run, then its report): the lock goes when the last of its holders does.
#include <filesystem>
#include <string>

#include "runner/output_files.h"

namespace talus::runner {

// another process writes the folder (exit code 2).
struct FolderBusy : OutputError {
  using OutputError::OutputError;
};

class FolderLock {
 public:
  // creates the folder (and its parents) if need be; throws FolderBusy naming the folder and
  // its holder, OutputError when the lock file cannot be made.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  std::string key_;  // the folder's canonical path
};

// this process's command line, cut for a message.
std::string own_command_line();

}  // namespace talus::runner
