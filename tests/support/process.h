#pragma once
// the talus binary as a child process, for tests of the command line: signals, exit codes.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace talus::testing {

// starts `program` (TALUS_BINARY, or mpirun) with these arguments, its output to a log file;
// returns the pid. `in_child` runs in the child before the exec (e.g. a resource limit).
inline pid_t start(const std::string& program, const std::vector<std::string>& arguments,
                   const std::filesystem::path& log, const std::function<void()>& in_child = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    if (in_child) in_child();
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> argv{const_cast<char*>(program.c_str())};
    for (const auto& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(program.c_str(), argv.data());
    _exit(127);
  }
  return pid;
}

// the exit code, 128 + signal for a process a signal ended.
inline int finish(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return WEXITSTATUS(status);
}

// polls `ready` every 10 ms for at most a minute.
inline void wait_for(const std::function<bool()>& ready) {
  for (int i = 0; i < 6000 && !ready(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

}  // namespace talus::testing
