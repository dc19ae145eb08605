// Numbers in mesh files' text, read as std::from_chars reads them (correctly rounded, C locale).
#pragma once

#include <charconv>
#include <system_error>

namespace r3d {

// The double at [begin, end): the end of its text, or nullptr when there is none there (or it
// is out of the range of a double).
inline const char* parse_double(const char* begin, const char* end, double& x) {
  const auto [p, ec] = std::from_chars(begin, end, x);
  return ec == std::errc() ? p : nullptr;
}

}  // namespace r3d
