#include "io/csv_table.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

#include "io/input_file.h"

namespace talus::io {
namespace {

std::string_view trimmed(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trimmed(line.substr(start, comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& name : names) out += (out.empty() ? "" : ",") + name;
  return out;
}

}  // namespace

CsvTable::CsvTable(std::filesystem::path source, std::vector<std::string> names,
                   std::vector<std::vector<double>> columns)
    : source_(std::move(source)), names_(std::move(names)), columns_(std::move(columns)) {}

bool CsvTable::has(std::string_view name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double>& CsvTable::column(std::string_view name) const {
  const auto found = std::find(names_.begin(), names_.end(), name);
  if (found == names_.end())
    throw InputError(fmt::format("{}: no column '{}' (the header has: {})", source_.string(), name,
                                 joined(names_)));
  return columns_[static_cast<std::size_t>(found - names_.begin())];
}

CsvTable read_csv(const std::filesystem::path& file) {
  if (const auto what = not_a_file(file))
    throw InputError(fmt::format("{}: is {}, not a csv file", file.string(), *what));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot be opened", file.string()));
  const std::string where = file.string();

  std::string line;
  std::size_t line_number = 0;
  std::vector<std::string> names;
  while (names.empty() && std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty()) continue;
    for (std::string_view field : split_fields(line)) {
      if (field.empty())
        throw InputError(
            fmt::format("{}:{}: the header has an empty column name", where, line_number));
      if (std::find(names.begin(), names.end(), field) != names.end())
        throw InputError(fmt::format("{}:{}: column '{}' appears twice in the header", where,
                                     line_number, field));
      names.emplace_back(field);
    }
  }
  if (names.empty()) throw InputError(fmt::format("{}: empty file, no header line", where));

  std::vector<std::vector<double>> columns(names.size());
  while (std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty()) continue;
    const auto fields = split_fields(line);
    if (fields.size() != names.size())
      throw InputError(fmt::format("{}:{}: {} fields, but the header ({}) has {}", where,
                                   line_number, fields.size(), joined(names), names.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const std::string_view field = fields[c];
      double value = 0;
      const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
      if (error != std::errc() || end != field.data() + field.size() || !std::isfinite(value))
        throw InputError(fmt::format("{}:{}: column {} ('{}') holds '{}', not a finite number",
                                     where, line_number, c + 1, names[c], field));
      columns[c].push_back(value);
    }
  }
  return CsvTable(file, std::move(names), std::move(columns));
}

}  // namespace talus::io
