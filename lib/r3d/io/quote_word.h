// A word of a data file as an error message quotes it.
#pragma once

#include <string>

namespace r3d {

// Bytes outside printable ASCII as \xNN (a binary or mis-encoded file must not put raw bytes
// into diagnostics, which may be JSON), at most 12 characters, in single quotes: enough to
// recognise the word, too little to read a file through messages (a key, a password line).
inline constexpr std::size_t kQuotedChars = 12;

inline std::string quote_word(const std::string& w) {
  static const char* hex = "0123456789abcdef";
  std::string out = "'";
  for (std::size_t i = 0; i < w.size() && i < kQuotedChars; ++i) {
    const unsigned char c = static_cast<unsigned char>(w[i]);
    if (c >= 0x20 && c < 0x7f) out += char(c);
    else out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
  }
  return out + (w.size() > kQuotedChars ? "...'" : "'");
}

}  // namespace r3d
