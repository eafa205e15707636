#pragma once
// the python interpreter the plotting script runs under (DESIGN 4, python): TALUS_PYTHON when
// set, else the first python3 on PATH that imports matplotlib, else /usr/bin/python3.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace talus::io {

// no usable interpreter, or a script that failed; the message says what was tried.
struct PythonError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// where to look, separate from the environment so that it can be tested.
struct PythonSearch {
  std::optional<std::string> talus_python;  // $TALUS_PYTHON: used alone when set
  std::string path_variable;                // $PATH
  std::filesystem::path fallback = "/usr/bin/python3";
};

PythonSearch python_search_from_environment();

// the interpreter to use. each candidate must run `import matplotlib`; throws PythonError listing
// every interpreter tried (and why it failed) and saying to set TALUS_PYTHON.
std::string find_python(const PythonSearch& search = python_search_from_environment());

// runs `interpreter script args...` and returns its output (stdout and stderr); throws
// PythonError with the command and that output when it exits non-zero.
std::string run_python(const std::string& interpreter, const std::filesystem::path& script,
                       const std::vector<std::string>& args);

// single-quoted for /bin/sh.
std::string shell_quoted(const std::string& text);

}  // namespace talus::io
