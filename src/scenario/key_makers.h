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
// a row without its field: the makers below add it.
inline Key key_row(std::string name, KeyKind kind, std::string meaning, double min, double max,
                   bool min_open, bool max_open, std::vector<std::string> choices) {
  Key k;
  k.name = std::move(name);
  k.kind = kind;
  k.meaning = std::move(meaning);
  k.min = min;
  k.max = max;
  k.min_open = min_open;
  k.max_open = max_open;
  k.choices = std::move(choices);
  return k;
}

// every maker below goes through this one: a key and where in the spec it lands.
template <class F>
Key make_key(std::string name, KeyKind kind, std::string meaning, double min, double max,
             bool min_open, bool max_open, std::vector<std::string> choices, F field) {
  Key k = key_row(std::move(name), kind, std::move(meaning), min, max, min_open, max_open,
                  std::move(choices));
  k.field = [field](ScenarioSpec& s) -> void* { return &field(s); };
  return k;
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

// a key of one entry of an array of tables: its leaf name and the member of the entry's struct.
template <class Entry, class T>
Key entry_key(std::string leaf, KeyKind kind, std::string meaning, double min, double max,
              bool min_open, bool max_open, std::vector<std::string> choices, T Entry::*member) {
  Key k = key_row(std::move(leaf), kind, std::move(meaning), min, max, min_open, max_open,
                  std::move(choices));
  k.member = [member](void* e) -> void* { return &(static_cast<Entry*>(e)->*member); };
  return k;
}

// an array of tables ([[name]]): `list` gives the spec's vector of entries.
template <class F>
Key table_list(std::string name, std::string meaning, std::vector<Key> entry_keys, F list) {
  Key k = make_key(std::move(name), KeyKind::table_list, std::move(meaning), -inf, inf, false,
                   false, {}, list);
  k.entry_keys = std::move(entry_keys);
  k.entry_count = [list](ScenarioSpec& s) { return list(s).size(); };
  k.resize_entries = [list](ScenarioSpec& s, size_t n) { list(s).resize(n); };
  k.entry = [list](ScenarioSpec& s, size_t i) -> void* { return &list(s).at(i); };
  return k;
}

}  // namespace talus::scenario::key
