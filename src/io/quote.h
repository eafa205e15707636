#pragma once
// input quoted back in a message: cut at about 80 characters with "…", so that a value of
// 100,000 characters gives a line, not a page. one function for every message that echoes a
// value, a key or a line of the user's.
#include <cstddef>
#include <string>
#include <string_view>

namespace talus::io {

inline std::string quoted(std::string_view text, std::size_t most = 80) {
  if (text.size() <= most) return std::string(text);
  std::size_t cut = most;
  // never inside a utf-8 character: back off over its continuation bytes.
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return std::string(text.substr(0, cut)) + "…";
}

}  // namespace talus::io
