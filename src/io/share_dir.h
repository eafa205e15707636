#pragma once
// where talus finds the files it reads at run time beside its own: the plotting scripts and the
// paper's values. an installed talus keeps them in <prefix>/share/talus beside <prefix>/bin/talus;
// a talus run from its build folder reads them from the source tree (share/ and data/).
#include <filesystem>
#include <optional>

#include "io/python.h"

namespace talus::io {

// the folders the files are in: one folder when installed, two in the source tree.
struct ShareDir {
  std::filesystem::path scripts;  // plot_report.py, plot_ensemble.py, plot_calibration.py
  std::filesystem::path data;     // paper-values.json
};

// where to look, separate from the environment so that it can be tested.
struct ShareSearch {
  std::optional<std::filesystem::path> talus_share_dir;  // $TALUS_SHARE_DIR: used alone when set
  std::optional<std::filesystem::path> executable;       // the running binary (/proc/self/exe)
  std::optional<std::filesystem::path> source_dir;       // the tree talus was built from
};

ShareSearch share_search_from_environment();

// the first of: $TALUS_SHARE_DIR; <prefix>/share/talus for an executable in <prefix>/bin; the
// source tree. throws PythonError listing each candidate tried and the file it lacks (the
// figures cannot be drawn without it), and saying to set TALUS_SHARE_DIR.
ShareDir share_dir(const ShareSearch& search = share_search_from_environment());

}  // namespace talus::io
