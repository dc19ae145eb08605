// parse_double (io/number_text.h) reads every text as std::from_chars does: the same double,
// bit for bit, the same end, the same refusals, through its fast path and around it.
#include "r3d/io/number_text.h"

#include <catch2/catch.hpp>

#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

using namespace r3d;

namespace {

// "" when parse_double and from_chars agree on `text`, else what differs.
std::string disagreement(const std::string& text) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  double ours = 12345, theirs = 12345;
  const char* p = parse_double(begin, end, ours);
  const auto [q, ec] = std::from_chars(begin, end, theirs);
  if (ec != std::errc()) return p == nullptr ? "" : "'" + text + "': from_chars refuses it";
  if (p != q) return "'" + text + "': ends differ";
  if (std::memcmp(&ours, &theirs, sizeof ours) != 0) return "'" + text + "': values differ";
  return "";
}

}  // namespace

TEST_CASE("parse_double agrees with from_chars on short decimals, long ones and odd forms", "[io]") {
  std::vector<std::string> texts = {"0", "-0", "0.000000", "-0.000000", "1", "1.", ".5", "-.5", "5.25e", "1e5",
                                    "1E-3", "-1.5e+2", "inf", "-inf", "nan", "infinity", "-", ".", "", "+1", "x",
                                    "1.5x", "1/2", "123456789012345", "1234567890123456", "0.1234567890123456",
                                    "9007199254740993", "1e999", "1e-400", "0x1p3", "00000000000000000001.5",
                                    "3.14159 ", "2.5#", "-0.999999999999999", "1e22", "4.9e-324"};
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::uniform_int_distribution<int> exponent(-30, 30);
  char buffer[64];
  for (int i = 0; i < 20000; ++i) {
    const double x = unit(random) * std::pow(10.0, exponent(random));
    for (const char* format : {"%.6f", "%.17g", "%g", "%.15f", "%.3f", "%.0f", "%.9e"}) {
      std::snprintf(buffer, sizeof buffer, format, x);
      texts.emplace_back(buffer);
    }
  }
  std::size_t differing = 0;
  for (const std::string& t : texts)
    if (const std::string d = disagreement(t); !d.empty()) {
      if (differing++ < 5) UNSCOPED_INFO(d);
    }
  CHECK(differing == 0);
  // The fast path is taken and right where it matters.
  double x = 0;
  const std::string six = "-0.123456 ";
  CHECK(parse_double(six.data(), six.data() + six.size(), x) == six.data() + 9);
  CHECK(x == -0.123456);
}
