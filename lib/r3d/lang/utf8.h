// UTF-8 helpers: OpenSCAD strings count and index code points.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace r3d::lang {

// Bytes in the sequence that starts with lead byte c (1 for invalid bytes).
inline std::size_t utf8_sequence_length(unsigned char c) {
  if (c < 0x80) return 1;
  if ((c >> 5) == 0x6) return 2;
  if ((c >> 4) == 0xe) return 3;
  if ((c >> 3) == 0x1e) return 4;
  return 1;
}

std::string utf8_encode(unsigned code_point);
// The code points of s, one string each.
std::vector<std::string> utf8_chars(std::string_view s);
std::size_t utf8_length(std::string_view s);
// The code point of the first character of s (0 for an empty string).
unsigned utf8_decode_first(std::string_view s);

}  // namespace r3d::lang
