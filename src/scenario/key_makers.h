#pragma once
// the makers of a key-table row (keys.h): a key's name, kind, meaning, range and the field of
// the spec it lands in. the shared blocks (shared_keys.cpp) and each kind's table use them.
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "scenario/keys.h"

namespace talus::scenario::key {

inline constexpr double inf = std::numeric_limits<double>::infinity();

// every maker below goes through this one: a key and where in the spec it lands.
template <class F>
Key make_key(std::string name, KeyKind kind, std::string meaning, double min, double max,
             bool min_open, bool max_open, std::vector<std::string> choices, F field) {
  return {std::move(name),
          kind,
          std::move(meaning),
          min,
          max,
          min_open,
          max_open,
          std::move(choices),
          [field](ScenarioSpec& s) -> void* { return &field(s); }};
}
template <class F>
Key number(std::string name, std::string meaning, double min, double max, bool min_open,
           bool max_open, F field) {
  return make_key(std::move(name), KeyKind::number, std::move(meaning), min, max, min_open,
                  max_open, {}, field);
}
// a length, time or modulus: > 0.
template <class F>
Key positive(std::string name, std::string meaning, F field) {
  return number(std::move(name), std::move(meaning), 0, inf, true, false, field);
}
template <class F>
Key angle(std::string name, std::string meaning, F field) {
  return number(std::move(name), std::move(meaning), 0, 90, false, true, field);
}
template <class F>
Key optional_positive(std::string name, std::string meaning, F field) {
  return make_key(std::move(name), KeyKind::optional_number, std::move(meaning), 0, inf, true,
                  false, {}, field);
}
template <class F>
Key text(std::string name, std::string meaning, std::vector<std::string> choices, F field) {
  return make_key(std::move(name), KeyKind::text, std::move(meaning), -inf, inf, false, false,
                  std::move(choices), field);
}
template <class F>
Key integer(std::string name, std::string meaning, double min, double max, F field) {
  return make_key(std::move(name), KeyKind::integer, std::move(meaning), min, max, false, false, {},
                  field);
}
template <class F>
Key number_list(std::string name, std::string meaning, double min, double max, F field) {
  return make_key(std::move(name), KeyKind::number_list, std::move(meaning), min, max, false, false,
                  {}, field);
}

}  // namespace talus::scenario::key
