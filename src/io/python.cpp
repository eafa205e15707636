#include "io/python.h"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>

namespace talus::io {
namespace {

std::optional<std::string> environment(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr || *value == '\0') return std::nullopt;
  return std::string(value);
}

// why a candidate cannot serve, or nothing when it can.
std::optional<std::string> unusable(const std::string& interpreter) {
  const std::string command = shell_quoted(interpreter) + " -c 'import matplotlib' >/dev/null 2>&1";
  const int status = std::system(command.c_str());
  if (status == 0) return std::nullopt;
  if (status != -1 && WIFEXITED(status) && WEXITSTATUS(status) == 127) return "cannot be run";
  return "cannot import matplotlib";
}

}  // namespace

std::string shell_quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'')
      out += "'\\''";  // close, escaped quote, reopen
    else
      out += c;
  }
  out += '\'';
  return out;
}

PythonSearch python_search_from_environment() {
  PythonSearch search;
  search.talus_python = environment("TALUS_PYTHON");
  search.path_variable = environment("PATH").value_or("");
  return search;
}

std::string find_python(const PythonSearch& search) {
  std::vector<std::string> tried;
  const auto give_up = [&]() -> PythonError {
    std::string list;
    for (const auto& t : tried) list += "\n  " + t;
    return PythonError(fmt::format(
        "no python interpreter with matplotlib for the figures; tried:{}\nset TALUS_PYTHON to a "
        "python3 that has matplotlib (e.g. TALUS_PYTHON=/usr/bin/python3 after apt-get install "
        "python3-matplotlib)",
        list.empty() ? std::string("\n  (none found)") : list));
  };

  // an explicit choice is not second-guessed: a broken one is an error, not a fallback.
  if (search.talus_python) {
    if (auto why = unusable(*search.talus_python)) {
      tried.push_back(fmt::format("TALUS_PYTHON={} ({})", *search.talus_python, *why));
      throw give_up();
    }
    return *search.talus_python;
  }

  std::vector<std::string> seen;
  const auto try_candidate = [&](const std::string& candidate) -> bool {
    for (const auto& s : seen)
      if (s == candidate) return false;
    seen.push_back(candidate);
    if (auto why = unusable(candidate)) {
      tried.push_back(fmt::format("{} ({})", candidate, *why));
      return false;
    }
    return true;
  };

  std::size_t start = 0;
  const std::string& path = search.path_variable;
  while (start <= path.size()) {
    const std::size_t colon = std::min(path.find(':', start), path.size());
    const std::string folder = path.substr(start, colon - start);
    start = colon + 1;
    if (folder.empty()) continue;
    const std::string candidate = (std::filesystem::path(folder) / "python3").string();
    if (::access(candidate.c_str(), X_OK) != 0) continue;  // no python3 here
    if (try_candidate(candidate)) return candidate;
  }
  const std::string fallback = search.fallback.string();
  if (::access(fallback.c_str(), X_OK) != 0) {
    tried.push_back(fmt::format("{} (not found)", fallback));
    throw give_up();
  }
  if (try_candidate(fallback)) return fallback;
  throw give_up();
}

std::string run_python(const std::string& interpreter, const std::filesystem::path& script,
                       const std::vector<std::string>& args) {
  // appended piece by piece: "x" + std::string trips a false -Wrestrict in gcc 12 at -O3.
  std::string command = shell_quoted(interpreter);
  command += ' ';
  command += shell_quoted(script.string());
  for (const auto& a : args) {
    command += ' ';
    command += shell_quoted(a);
  }
  command += " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) throw PythonError(fmt::format("cannot start: {}", command));
  std::string output;
  char buffer[4096];
  std::size_t got = 0;
  while ((got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) output.append(buffer, got);
  const int status = ::pclose(pipe);
  if (status != 0) {
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    throw PythonError(fmt::format("{} failed (exit {}):\n{}", command, code, output));
  }
  return output;
}

}  // namespace talus::io
