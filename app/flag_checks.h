#pragma once
// the flags' accepted values in words: an error names the flag, the value given and what is
// accepted ("--checkpoint-every: got 0; must be > 0 s of simulated time"), never a library's
// default limits.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include "io/quote.h"

namespace talus::app {

// the whole text as a finite number, or nothing.
inline std::optional<double> finite_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    return std::nullopt;
  return v;
}

// a number above `low` (or at least `low` where `inclusive`); `unit` says of what.
inline CLI::Validator number_above(double low, bool inclusive, const std::string& unit) {
  const std::string accepted = fmt::format("{} {:g} {}", inclusive ? ">=" : ">", low, unit);
  return CLI::Validator(
      [low, inclusive, accepted](std::string& text) -> std::string {
        const auto v = finite_number(text);
        if (v && (inclusive ? *v >= low : *v > low)) return "";
        return fmt::format("got {}; must be a number {}", talus::io::quoted(text), accepted);
      },
      accepted, "");
}

inline CLI::Validator seconds_above_zero(const std::string& clock) {
  return number_above(0, false, "s of " + clock);
}

// a whole number from `low` to `high`, counting `what`.
inline CLI::Validator whole_number(long low, long high, const std::string& what) {
  const std::string accepted = fmt::format("from {} to {} ({})", low, high, what);
  return CLI::Validator(
      [low, high, accepted](std::string& text) -> std::string {
        const auto v = finite_number(text);
        if (v && *v == std::floor(*v) && *v >= low && *v <= high) return "";
        return fmt::format("got {}; must be a whole number {}", talus::io::quoted(text), accepted);
      },
      accepted, "");
}

}  // namespace talus::app
