// sRGB encoding and colour parsing.
#include "r3d/image/color.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

using namespace r3d;

namespace {

// The sRGB transfer function from IEC 61966-2-1, in double precision.
double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double srgb_encode(double v) { return v <= 0.0031308 ? v * 12.92 : 1.055 * std::pow(v, 1 / 2.4) - 0.055; }

void check_rgba(const std::optional<glm::vec4>& c, double r, double g, double b, double a) {
  REQUIRE(c);
  CHECK(c->r == Approx(r).margin(1e-6));
  CHECK(c->g == Approx(g).margin(1e-6));
  CHECK(c->b == Approx(b).margin(1e-6));
  CHECK(c->a == Approx(a).margin(1e-6));
}

}  // namespace

TEST_CASE("srgb transfer functions follow IEC 61966-2-1", "[color]") {
  for (double v : {0.0, 0.002, 0.04, 0.05, 0.2, 0.5, 0.73, 1.0}) {
    CHECK(srgb_to_linear(float(v)) == Approx(srgb_decode(v)).margin(1e-6));
    CHECK(linear_to_srgb(float(v)) == Approx(srgb_encode(v)).margin(1e-6));
  }
  CHECK(srgb_to_linear(0.5f) == Approx(0.214041).margin(1e-6));
  CHECK(linear_to_srgb(-1.0f) == 0.0f);  // clamped
  CHECK(linear_to_srgb(2.0f) == Approx(1.0f));
}

TEST_CASE("linear_to_srgb8 round-trips all 256 codes", "[color]") {
  for (int i = 0; i < 256; ++i) {
    INFO("code " << i);
    CHECK(linear_to_srgb8(srgb_to_linear(i / 255.0f)) == i);
    CHECK(linear_to_srgb8(float(srgb_decode(i / 255.0))) == i);
  }
}

TEST_CASE("linear_to_srgb8 rounds to the nearest code and clamps", "[color]") {
  int checked = 0;
  for (int k = 0; k <= 20000; ++k) {
    const double v = k / 20000.0;
    const double code = srgb_encode(v) * 255;
    if (std::abs(code - std::floor(code) - 0.5) < 1e-3) continue;  // too close to call
    INFO("linear " << v);
    CHECK(int(linear_to_srgb8(float(v))) == int(std::lround(code)));
    ++checked;
  }
  CHECK(checked > 19000);
  CHECK(linear_to_srgb8(-0.5f) == 0);
  CHECK(linear_to_srgb8(1.5f) == 255);
  CHECK(linear_to_srgb8(INFINITY) == 255);
  CHECK(linear_to_srgb8(NAN) == 0);
}

TEST_CASE("parse_color: hex is sRGB, with optional alpha", "[color]") {
  check_rgba(parse_color("#ff0000"), 1, 0, 0, 1);
  check_rgba(parse_color("#FFFFFF"), 1, 1, 1, 1);
  const double half = srgb_decode(128 / 255.0);
  check_rgba(parse_color("#808080"), half, half, half, 1);
  check_rgba(parse_color("#00ff0080"), 0, 1, 0, 128 / 255.0);
  check_rgba(parse_color("#f9d72c"), srgb_decode(0xf9 / 255.0), srgb_decode(0xd7 / 255.0),
             srgb_decode(0x2c / 255.0), 1);
  for (const char* bad : {"#ff00", "#ff00000", "#gg0000", "#", "#ff0000ff00", "#-12345", "#0x1234",
                          "#+12345", "# 12345x"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parse_color(bad));
  }
}

TEST_CASE("parse_color: CSS/SVG names are sRGB, case-insensitive", "[color]") {
  check_rgba(parse_color("red"), 1, 0, 0, 1);
  check_rgba(parse_color("Black"), 0, 0, 0, 1);
  check_rgba(parse_color("WHITE"), 1, 1, 1, 1);
  // CSS Color Module Level 4 values.
  check_rgba(parse_color("gray"), srgb_decode(128 / 255.0), srgb_decode(128 / 255.0), srgb_decode(128 / 255.0), 1);
  check_rgba(parse_color("cornflowerblue"), srgb_decode(0x64 / 255.0), srgb_decode(0x95 / 255.0),
             srgb_decode(0xed / 255.0), 1);
  check_rgba(parse_color("rebeccapurple"), srgb_decode(0x66 / 255.0), srgb_decode(0x33 / 255.0),
             srgb_decode(0x99 / 255.0), 1);
  CHECK_FALSE(parse_color("notacolor"));
  CHECK_FALSE(parse_color("re d0"));
}

TEST_CASE("parse_color: r,g,b[,a] are linear 0..1", "[color]") {
  check_rgba(parse_color("0.5,0.25,1"), 0.5, 0.25, 1, 1);
  check_rgba(parse_color(" 1 , 0 , 0.125 , 0.5 "), 1, 0, 0.125, 0.5);
  check_rgba(parse_color("0,0,0"), 0, 0, 0, 1);
  for (const char* bad : {"", "1,2,3", "-0.1,0,0", "0.5,0.5", "0.1,0.2,0.3,0.4,0.5", "1,,0", "a,b,c",
                          "0.5;0.5;0.5", "0.5,0.5,0.5x"}) {
    INFO("'" << bad << "'");
    CHECK_FALSE(parse_color(bad));
  }
}

TEST_CASE("linear_to_srgb8 steps exactly where a code's half-way value decodes", "[color]") {
  // The table lookup's buckets must not move a step: on either side of every threshold.
  for (int i = 1; i < 256; ++i) {
    INFO("code " << i);
    const float threshold = srgb_to_linear((i - 0.5f) / 255.0f);
    CHECK(linear_to_srgb8(threshold) == i);
    CHECK(linear_to_srgb8(std::nextafter(threshold, 0.0f)) == i - 1);
  }
  CHECK(linear_to_srgb8(1.0f) == 255);
  CHECK(linear_to_srgb8(std::nextafter(1.0f, 2.0f)) == 255);
  CHECK(linear_to_srgb8(1e-30f) == 0);
}

TEST_CASE("premultiplied_to_srgb8 is linear_to_srgb8 of the straight colour, alpha in 255ths", "[color]") {
  // Values around every code threshold, a sweep of [0, 1.25], and what must clamp or be 0.
  std::vector<float> values{0.0f, -0.0f, -1.0f, 1.0f, 2.0f, INFINITY, -INFINITY, NAN, 1e-30f};
  for (int i = 0; i < 256; ++i) {
    float t = srgb_to_linear((i + 0.5f) / 255.0f);
    for (int k = 0; k < 3; ++k) t = std::nextafter(t, 0.0f);
    for (int k = 0; k < 7; ++k, t = std::nextafter(t, 2.0f)) values.push_back(t);
  }
  for (int i = 0; i <= 5000; ++i) values.push_back(1.25f * float(i) / 5000);
  const float alphas[] = {1.0f, 1.0f, 0.5f, 0.3f, 0.0f, -0.25f, 1.5f, NAN, 0.999f};
  std::vector<float> rgba;
  for (std::size_t i = 0; i < values.size(); ++i) {
    const float a = alphas[i % 9];
    // Runs of repeated pixels too (the encoder encodes a repeated pixel once).
    for (int repeat = 0; repeat < 1 + int(i % 7 == 0) * 6; ++repeat)
      for (float c : {values[i] * a, values[(i * 7 + 3) % values.size()], values[(i * 13 + 5) % values.size()], a})
        rgba.push_back(c);
  }
  rgba.resize(rgba.size() - 4);  // not a multiple of four pixels
  const std::size_t pixels = rgba.size() / 4;
  std::vector<std::uint8_t> out(rgba.size());
  premultiplied_to_srgb8(rgba.data(), pixels, out.data());
  std::size_t wrong = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    const float* px = &rgba[4 * p];
    const float a = px[3];
    for (int c = 0; c < 3; ++c) wrong += out[4 * p + c] != linear_to_srgb8(a > 0.0f ? px[c] / a : px[c]);
    wrong += out[4 * p + 3] != std::uint8_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f));
  }
  CHECK(pixels > 10000);
  CHECK(wrong == 0);
}
