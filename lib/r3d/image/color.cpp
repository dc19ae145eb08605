#include "r3d/image/color.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <string_view>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace r3d {

float srgb_to_linear(float v) {
  return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float linear_to_srgb(float v) {
  v = std::clamp(v, 0.0f, 1.0f);
  return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

namespace {

// Encoding by table lookup: exact for every code boundary and much faster than pow per pixel.
// A value's bucket of 1/8192 gives the code at the bucket's start; the code rises by at most
// one within a bucket (the curve's steepest slope, 12.92 * 255 codes per unit, is under 8192).
struct Srgb8Table {
  static constexpr int buckets = 8192;
  std::array<float, 257> thresholds;  // linear value where code i-1 turns into code i; [256] above 1
  std::array<std::uint8_t, buckets + 1> start;
  Srgb8Table() {
    thresholds[0] = -1.0f;
    for (int i = 1; i < 256; ++i) thresholds[i] = srgb_to_linear((i - 0.5f) / 255.0f);
    thresholds[256] = INFINITY;
    for (int b = 0, code = 0; b <= buckets; ++b) {
      while (thresholds[code + 1] <= float(b) / buckets) ++code;
      start[b] = std::uint8_t(code);
    }
  }
};

struct NamedColor { std::string_view name; std::uint32_t rgb; };
// The CSS/SVG colour names OpenSCAD accepts in color("name"), sRGB.
constexpr NamedColor kNamedColors[] = {
    {"aliceblue", 0xf0f8ff}, {"antiquewhite", 0xfaebd7}, {"aqua", 0x00ffff}, {"aquamarine", 0x7fffd4},
    {"azure", 0xf0ffff}, {"beige", 0xf5f5dc}, {"bisque", 0xffe4c4}, {"black", 0x000000},
    {"blanchedalmond", 0xffebcd}, {"blue", 0x0000ff}, {"blueviolet", 0x8a2be2}, {"brown", 0xa52a2a},
    {"burlywood", 0xdeb887}, {"cadetblue", 0x5f9ea0}, {"chartreuse", 0x7fff00}, {"chocolate", 0xd2691e},
    {"coral", 0xff7f50}, {"cornflowerblue", 0x6495ed}, {"cornsilk", 0xfff8dc}, {"crimson", 0xdc143c},
    {"cyan", 0x00ffff}, {"darkblue", 0x00008b}, {"darkcyan", 0x008b8b}, {"darkgoldenrod", 0xb8860b},
    {"darkgray", 0xa9a9a9}, {"darkgreen", 0x006400}, {"darkgrey", 0xa9a9a9}, {"darkkhaki", 0xbdb76b},
    {"darkmagenta", 0x8b008b}, {"darkolivegreen", 0x556b2f}, {"darkorange", 0xff8c00},
    {"darkorchid", 0x9932cc}, {"darkred", 0x8b0000}, {"darksalmon", 0xe9967a}, {"darkseagreen", 0x8fbc8f},
    {"darkslateblue", 0x483d8b}, {"darkslategray", 0x2f4f4f}, {"darkslategrey", 0x2f4f4f},
    {"darkturquoise", 0x00ced1}, {"darkviolet", 0x9400d3}, {"deeppink", 0xff1493},
    {"deepskyblue", 0x00bfff}, {"dimgray", 0x696969}, {"dimgrey", 0x696969}, {"dodgerblue", 0x1e90ff},
    {"firebrick", 0xb22222}, {"floralwhite", 0xfffaf0}, {"forestgreen", 0x228b22}, {"fuchsia", 0xff00ff},
    {"gainsboro", 0xdcdcdc}, {"ghostwhite", 0xf8f8ff}, {"gold", 0xffd700}, {"goldenrod", 0xdaa520},
    {"gray", 0x808080}, {"green", 0x008000}, {"greenyellow", 0xadff2f}, {"grey", 0x808080},
    {"honeydew", 0xf0fff0}, {"hotpink", 0xff69b4}, {"indianred", 0xcd5c5c}, {"indigo", 0x4b0082},
    {"ivory", 0xfffff0}, {"khaki", 0xf0e68c}, {"lavender", 0xe6e6fa}, {"lavenderblush", 0xfff0f5},
    {"lawngreen", 0x7cfc00}, {"lemonchiffon", 0xfffacd}, {"lightblue", 0xadd8e6}, {"lightcoral", 0xf08080},
    {"lightcyan", 0xe0ffff}, {"lightgoldenrodyellow", 0xfafad2}, {"lightgray", 0xd3d3d3},
    {"lightgreen", 0x90ee90}, {"lightgrey", 0xd3d3d3}, {"lightpink", 0xffb6c1}, {"lightsalmon", 0xffa07a},
    {"lightseagreen", 0x20b2aa}, {"lightskyblue", 0x87cefa}, {"lightslategray", 0x778899},
    {"lightslategrey", 0x778899}, {"lightsteelblue", 0xb0c4de}, {"lightyellow", 0xffffe0},
    {"lime", 0x00ff00}, {"limegreen", 0x32cd32}, {"linen", 0xfaf0e6}, {"magenta", 0xff00ff},
    {"maroon", 0x800000}, {"mediumaquamarine", 0x66cdaa}, {"mediumblue", 0x0000cd},
    {"mediumorchid", 0xba55d3}, {"mediumpurple", 0x9370db}, {"mediumseagreen", 0x3cb371},
    {"mediumslateblue", 0x7b68ee}, {"mediumspringgreen", 0x00fa9a}, {"mediumturquoise", 0x48d1cc},
    {"mediumvioletred", 0xc71585}, {"midnightblue", 0x191970}, {"mintcream", 0xf5fffa},
    {"mistyrose", 0xffe4e1}, {"moccasin", 0xffe4b5}, {"navajowhite", 0xffdead}, {"navy", 0x000080},
    {"oldlace", 0xfdf5e6}, {"olive", 0x808000}, {"olivedrab", 0x6b8e23}, {"orange", 0xffa500},
    {"orangered", 0xff4500}, {"orchid", 0xda70d6}, {"palegoldenrod", 0xeee8aa}, {"palegreen", 0x98fb98},
    {"paleturquoise", 0xafeeee}, {"palevioletred", 0xdb7093}, {"papayawhip", 0xffefd5},
    {"peachpuff", 0xffdab9}, {"peru", 0xcd853f}, {"pink", 0xffc0cb}, {"plum", 0xdda0dd},
    {"powderblue", 0xb0e0e6}, {"purple", 0x800080}, {"rebeccapurple", 0x663399}, {"red", 0xff0000},
    {"rosybrown", 0xbc8f8f}, {"royalblue", 0x4169e1}, {"saddlebrown", 0x8b4513}, {"salmon", 0xfa8072},
    {"sandybrown", 0xf4a460}, {"seagreen", 0x2e8b57}, {"seashell", 0xfff5ee}, {"sienna", 0xa0522d},
    {"silver", 0xc0c0c0}, {"skyblue", 0x87ceeb}, {"slateblue", 0x6a5acd}, {"slategray", 0x708090},
    {"slategrey", 0x708090}, {"snow", 0xfffafa}, {"springgreen", 0x00ff7f}, {"steelblue", 0x4682b4},
    {"tan", 0xd2b48c}, {"teal", 0x008080}, {"thistle", 0xd8bfd8}, {"tomato", 0xff6347},
    {"turquoise", 0x40e0d0}, {"violet", 0xee82ee}, {"wheat", 0xf5deb3}, {"white", 0xffffff},
    {"whitesmoke", 0xf5f5f5}, {"yellow", 0xffff00}, {"yellowgreen", 0x9acd32},
};

glm::vec4 from_srgb_hex(std::uint32_t rgb, float alpha) {
  auto ch = [&](int shift) { return srgb_to_linear(float((rgb >> shift) & 0xff) / 255.0f); };
  return {ch(16), ch(8), ch(0), alpha};
}

}  // namespace

namespace {

const Srgb8Table& srgb8_table() {
  static const Srgb8Table table;
  return table;
}

inline std::uint8_t srgb8_code(const Srgb8Table& table, float v) {
  if (!(v > 0.0f)) return 0;  // also catches NaN
  v = std::min(v, 1.0f);
  int code = table.start[int(v * Srgb8Table::buckets)];  // exact: a power of two
  while (v >= table.thresholds[code + 1]) ++code;
  return std::uint8_t(code);
}

}  // namespace

std::uint8_t linear_to_srgb8(float v) { return srgb8_code(srgb8_table(), v); }

namespace {

// linear_to_srgb8 for a value already known to be in [0, 1] (0 for what it maps to 0): its
// bucket's code, raised by one where the value is past the next threshold (a bucket holds at
// most one threshold: the codes are over 1/8192 apart everywhere).
inline std::uint32_t srgb8_code_in_range(const Srgb8Table& table, float v) {
  const int code = table.start[int(v * Srgb8Table::buckets)];
  return std::uint32_t(code + (v >= table.thresholds[code + 1]));
}

std::uint32_t srgb8_pixel(const Srgb8Table& table, const float* px) {
  const float a = px[3];
  std::uint32_t out = a == 1.0f ? 255u << 24 : std::uint32_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f)) << 24;
#if defined(__SSE2__)
  // The three colours at once up to the table look-ups; x / 1 is x, so opaque pixels skip it.
  __m128 v = _mm_loadu_ps(px);
  if (a > 0.0f && a != 1.0f) v = _mm_div_ps(v, _mm_set1_ps(a));
  const __m128 positive = _mm_cmpgt_ps(v, _mm_setzero_ps());  // false for NaN, as !(v > 0)
  v = _mm_and_ps(_mm_min_ps(v, _mm_set1_ps(1.0f)), positive);
  const float c[3] = {_mm_cvtss_f32(v), _mm_cvtss_f32(_mm_shuffle_ps(v, v, 1)), _mm_cvtss_f32(_mm_shuffle_ps(v, v, 2))};
#else
  float c[3];
  for (int k = 0; k < 3; ++k) {
    const float v = a > 0.0f ? px[k] / a : px[k];
    c[k] = v > 0.0f ? std::min(v, 1.0f) : 0.0f;
  }
#endif
  for (int k = 0; k < 3; ++k) out |= srgb8_code_in_range(table, c[k]) << (8 * k);
  return out;
}

#if defined(__SSE2__)
// Four pixels at once, as srgb8_pixel each: the arithmetic on the four pixels' channels side
// by side, then the table look-ups.
// Returns the last pixel's code (built in registers: reading back the bytes just stored would
// stall on the store).
std::uint32_t srgb8_four(const Srgb8Table& table, const float* px, std::uint8_t* out) {
  __m128 r = _mm_loadu_ps(px), g = _mm_loadu_ps(px + 4), b = _mm_loadu_ps(px + 8), a = _mm_loadu_ps(px + 12);
  _MM_TRANSPOSE4_PS(r, g, b, a);
  const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps();
  const bool opaque = _mm_movemask_ps(_mm_cmpeq_ps(a, one)) == 0xf;
  if (!opaque) {
    // a > 0 ? v / a : v, as v / 1 is v.
    const __m128 positive = _mm_cmpgt_ps(a, zero);
    const __m128 denom = _mm_or_ps(_mm_and_ps(positive, a), _mm_andnot_ps(positive, one));
    r = _mm_div_ps(r, denom);
    g = _mm_div_ps(g, denom);
    b = _mm_div_ps(b, denom);
  }
  alignas(16) float v[12];
  alignas(16) std::int32_t bucket[12];
  const __m128 scale = _mm_set1_ps(float(Srgb8Table::buckets));
  const __m128 channel[3] = {r, g, b};
  for (int c = 0; c < 3; ++c) {
    // !(v > 0) (NaN too) gives 0; min(NaN, 1) is 1, masked to 0 with it.
    const __m128 x = _mm_and_ps(_mm_min_ps(channel[c], one), _mm_cmpgt_ps(channel[c], zero));
    _mm_store_ps(v + 4 * c, x);
    _mm_store_si128(reinterpret_cast<__m128i*>(bucket + 4 * c), _mm_cvttps_epi32(_mm_mul_ps(x, scale)));
  }
  std::uint32_t codes[4];
  for (int j = 0; j < 4; ++j) {
    std::uint32_t bytes =
        opaque ? 255u : std::uint32_t(std::uint8_t(std::lround(std::clamp(px[4 * j + 3], 0.0f, 1.0f) * 255.0f)));
    for (int c = 2; c >= 0; --c) {
      const int code = table.start[bucket[4 * c + j]];
      bytes = bytes << 8 | std::uint32_t(code + (v[4 * c + j] >= table.thresholds[code + 1]));
    }
    codes[j] = bytes;  // little-endian: r, g, b, a
  }
  std::memcpy(out, codes, sizeof codes);
  return codes[3];
}

#endif

}  // namespace

void premultiplied_to_srgb8(const float* rgba, std::size_t pixels, std::uint8_t* out) {
  const Srgb8Table& table = srgb8_table();
  if (pixels == 0) return;
  // Runs of one colour (the background) are encoded once.
  std::uint32_t code = srgb8_pixel(table, rgba);
  std::size_t i = 0;
#if defined(__SSE2__)
  __m128i last = _mm_loadu_si128(reinterpret_cast<const __m128i*>(rgba));
  const auto* in = reinterpret_cast<const __m128i*>(rgba);
  for (; i + 4 <= pixels; i += 4) {
    const __m128i same = _mm_and_si128(_mm_and_si128(_mm_cmpeq_epi32(_mm_loadu_si128(in + i), last),
                                                     _mm_cmpeq_epi32(_mm_loadu_si128(in + i + 1), last)),
                                       _mm_and_si128(_mm_cmpeq_epi32(_mm_loadu_si128(in + i + 2), last),
                                                     _mm_cmpeq_epi32(_mm_loadu_si128(in + i + 3), last)));
    if (_mm_movemask_epi8(same) != 0xffff) {
      code = srgb8_four(table, rgba + 4 * i, out + 4 * i);
      last = _mm_loadu_si128(in + i + 3);
      continue;
    }
    _mm_storeu_si128(reinterpret_cast<__m128i*>(out + 4 * i), _mm_set1_epi32(int(code)));
  }
#endif
  for (; i < pixels; ++i) {
    if (i > 0 && std::memcmp(rgba + 4 * i, rgba + 4 * (i - 1), 4 * sizeof(float)) != 0)
      code = srgb8_pixel(table, rgba + 4 * i);
    const std::uint8_t bytes[4] = {std::uint8_t(code), std::uint8_t(code >> 8), std::uint8_t(code >> 16),
                                   std::uint8_t(code >> 24)};
    std::memcpy(out + 4 * i, bytes, 4);
  }
}

std::optional<glm::vec4> parse_color(const std::string& text) {
  std::string s;
  for (char c : text) if (!std::isspace(static_cast<unsigned char>(c))) s += char(std::tolower(c));
  if (s.empty()) return std::nullopt;
  if (s[0] == '#') {
    if (s.size() != 7 && s.size() != 9) return std::nullopt;
    // Hex digits only: strtoul alone would also take a sign or a "0x" prefix.
    if (!std::all_of(s.begin() + 1, s.end(), [](unsigned char c) { return std::isxdigit(c) != 0; }))
      return std::nullopt;
    char* end = nullptr;
    unsigned long v = std::strtoul(s.c_str() + 1, &end, 16);
    if (*end) return std::nullopt;
    if (s.size() == 9) return from_srgb_hex(std::uint32_t(v >> 8), float(v & 0xff) / 255.0f);
    return from_srgb_hex(std::uint32_t(v), 1.0f);
  }
  if (std::isalpha(static_cast<unsigned char>(s[0]))) {
    for (const auto& c : kNamedColors)
      if (c.name == s) return from_srgb_hex(c.rgb, 1.0f);
    return std::nullopt;
  }
  glm::vec4 out{0, 0, 0, 1};
  int n = 0;
  const char* p = s.c_str();
  while (*p) {
    char* end = nullptr;
    double v = std::strtod(p, &end);
    if (end == p || n == 4 || !(v >= 0.0 && v <= 1.0)) return std::nullopt;
    out[n++] = float(v);
    p = end;
    if (*p == ',') ++p; else if (*p) return std::nullopt;
  }
  if (n < 3) return std::nullopt;
  return out;
}

}  // namespace r3d
