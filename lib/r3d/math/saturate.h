// Doubles to integers without undefined behaviour: converting a double outside the integer
// type's range (or NaN) is undefined, and the scene language and input files hand any double
// to code that wants a count, an index or a grid cell.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace r3d {

// d truncated toward zero and clamped to I's range; NaN gives 0.
template <class I>
I saturate(double d) {
  using L = std::numeric_limits<I>;
  if (std::isnan(d)) return 0;
  if (d <= double(L::min())) return L::min();
  if (d >= double(L::max())) return L::max();  // 2^64 or 2^63 for the wide types: out of range
  return static_cast<I>(d);
}

// The cell floor(x) of a uniform grid, clamped to +-2^62 so that a neighbour (cell +- 1) and
// hashing stay defined; NaN gives cell 0.
inline std::int64_t grid_cell(double x) {
  constexpr double kLimit = 4611686018427387904.0;  // 2^62
  if (std::isnan(x)) return 0;
  return std::int64_t(std::fmax(-kLimit, std::fmin(kLimit, std::floor(x))));
}

}  // namespace r3d
