#pragma once
// a numeric csv file with a header line, read into named columns (the files a talus run writes:
// wall_forces.csv, energy.csv, flow_window.csv).
#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace talus::io {

// a results file that is missing, malformed or lacks what the analysis needs; the message names
// the file (and the line, for a bad row).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CsvTable {
 public:
  CsvTable(std::filesystem::path source, std::vector<std::string> names,
           std::vector<std::vector<double>> columns);

  const std::filesystem::path& source() const { return source_; }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool has(std::string_view name) const;
  // throws InputError naming the file and the columns it does have.
  const std::vector<double>& column(std::string_view name) const;

 private:
  std::filesystem::path source_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

// the first line names the columns; every other non-blank line holds one finite number per
// column. throws InputError ("FILE:LINE: what") on a missing file, an empty or duplicate column
// name, a row with the wrong field count, or a field that is not a finite number.
CsvTable read_csv(const std::filesystem::path& file);

}  // namespace talus::io
