#include "r3d/lang/number_format.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace r3d::lang {
namespace {

constexpr int kPrecision = 6;

// The first kPrecision significant digits of |v| > 0, rounded to nearest with ties away from
// zero (double-conversion's bignum rounding, which OpenSCAD uses), and the position of the
// decimal point relative to them (value = 0.d1d2... * 10^point).
void significant_digits(double v, char digits[kPrecision + 1], int& point) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.30e", v);
  // buf: "d.ddd...de[+-]xx"; collect 31 significant digits.
  char all[32];
  int n = 0;
  const char* p = buf;
  for (; *p && *p != 'e'; ++p)
    if (*p >= '0' && *p <= '9') all[n++] = *p;
  int exp10 = std::atoi(p + 1);
  // Only an exact decimal tie at the seventh digit rounds differently from glibc's
  // round-half-even; detect the candidates and settle them with the exact expansion.
  bool zeros = true, nines = true;
  for (int i = kPrecision + 1; i < n; ++i) {
    zeros &= all[i] == '0';
    nines &= all[i] == '9';
  }
  bool tie = false;
  if ((all[kPrecision] == '5' && zeros) || (all[kPrecision] == '4' && nines)) {
    std::vector<char> big(1200);
    std::snprintf(big.data(), big.size(), "%.800e", v);
    std::vector<char> d;
    const char* q = big.data();
    for (; *q && *q != 'e'; ++q)
      if (*q >= '0' && *q <= '9') d.push_back(*q);
    tie = d[kPrecision] == '5';
    for (std::size_t i = kPrecision + 1; tie && i < d.size(); ++i) tie = d[i] == '0';
  }
  if (tie) {
    // Round the first six digits up by one unit.
    std::memcpy(digits, all, kPrecision);
    int i = kPrecision - 1;
    while (i >= 0 && digits[i] == '9') digits[i--] = '0';
    if (i < 0) {
      digits[0] = '1';
      ++exp10;
    } else {
      ++digits[i];
    }
  } else {
    std::snprintf(buf, sizeof buf, "%.*e", kPrecision - 1, v);
    int k = 0;
    for (p = buf; *p && *p != 'e'; ++p)
      if (*p >= '0' && *p <= '9') digits[k++] = *p;
    exp10 = std::atoi(p + 1);
  }
  digits[kPrecision] = 0;
  point = exp10 + 1;
}

// double-conversion's trimTrailingZeroes: drop zeros after the decimal point (and the point).
void trim_trailing_zeros(std::string& s) {
  std::size_t dot = s.find('.');
  if (dot == std::string::npos) return;
  std::size_t e = s.find('e');
  std::string exp = e == std::string::npos ? "" : s.substr(e);
  std::string mant = e == std::string::npos ? s : s.substr(0, e);
  while (!mant.empty() && mant.back() == '0') mant.pop_back();
  if (!mant.empty() && mant.back() == '.') mant.pop_back();
  s = mant + exp;
}

}  // namespace

std::string format_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v < 0 ? "-inf" : "inf";
  if (v == 0) return "0";
  std::string s;
  if (v < 0) s += '-';
  char digits[kPrecision + 1];
  int point = 0;
  significant_digits(std::fabs(v), digits, point);
  const int exponent = point - 1;
  // double-conversion ToPrecision with max_leading_padding_zeroes 5 and trailing 0.
  if (-point + 1 > 5 || point - kPrecision > 0) {
    s += digits[0];
    s += '.';
    s.append(digits + 1, kPrecision - 1);
    s += 'e';
    s += exponent < 0 ? '-' : '+';
    s += std::to_string(std::abs(exponent));
  } else if (point <= 0) {
    s += "0.";
    s.append(-point, '0');
    s.append(digits, kPrecision);
  } else {
    s.append(digits, point);
    if (point < kPrecision) {
      s += '.';
      s.append(digits + point, kPrecision - point);
    }
  }
  trim_trailing_zeros(s);
  return s;
}

}  // namespace r3d::lang
