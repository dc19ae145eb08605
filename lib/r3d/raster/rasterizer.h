// Triangle setup and the scanline Z-buffer.
//
// The rasterizer writes a visibility buffer: one 64-bit key per sample holding the depth in
// its high half and the primitive id in its low half. A smaller key is nearer, and equal
// depths are ordered by primitive id, so the result does not depend on the order in which
// triangles are drawn (the same bytes for any number of threads). Shading happens once per
// visible sample afterwards, from the primitive id.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <cstring>

namespace r3d {

using VisKey = std::uint64_t;
constexpr VisKey kEmptyKey = ~VisKey(0);
constexpr int kSubpixelBits = 8;
constexpr int kSubpixel = 1 << kSubpixelBits;

// depth in [0, 1] (clip z / w), prim < 2^32 - 1.
inline VisKey make_key(float depth, std::uint32_t prim) {
  std::uint32_t bits;
  std::memcpy(&bits, &depth, 4);  // non-negative floats order like their bit patterns
  return (VisKey(bits) << 32) | prim;
}
inline std::uint32_t key_prim(VisKey k) { return std::uint32_t(k); }
inline float key_depth(VisKey k) {
  std::uint32_t bits = std::uint32_t(k >> 32);
  float d;
  std::memcpy(&d, &bits, 4);
  return d;
}

// Columns [first, last] of a row.
struct RowSpan {
  std::int32_t first, last;
  void add(std::int32_t lo, std::int32_t hi) {
    first = lo < first ? lo : first;
    last = hi > last ? hi : last;
  }
};
constexpr RowSpan kNoColumns{1 << 30, -1};

enum class CullMode : std::uint8_t { none, back };

// A triangle ready to rasterize: vertices snapped to 1/256 pixel in screen space (x right,
// y down, pixel (i, j) has its centre at (i + 0.5, j + 0.5)), oriented so that its signed
// area is positive, with the depth plane and the row range it covers.
struct ScreenTriangle {
  std::int32_t x[3], y[3];  // fixed point, kSubpixelBits fraction bits
  float z0, dzdx, dzdy;     // depth = z0 + dzdx * px + dzdy * py at pixel centre (px, py)
  std::uint32_t prim;
  std::int32_t row_min, row_max;  // inclusive pixel rows
};

// A vertex in samples: fixed-point x, y (kSubpixelBits fraction bits), depth z in [0, 1].
struct ScreenVertex {
  std::int32_t x, y;
  float z;
};

// Projects a clip-space vertex inside the clip volume (guard band included) onto a target of
// width x height samples.
ScreenVertex project_vertex(const glm::vec4& v, int width, int height);

// Builds the screen triangle of three projected vertices. Returns false when the triangle is
// culled, degenerate or covers no sample row.
bool setup_triangle(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int height,
                    CullMode cull, std::uint32_t prim, ScreenTriangle& out);

// The same from clip-space vertices inside the clip volume.
bool setup_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, int width,
                    int height, CullMode cull, std::uint32_t prim, ScreenTriangle& out);

// A horizontal band of the visibility buffer: rows [y0, y1) of a target `width` samples wide.
struct VisBand {
  VisKey* keys;  // (y1 - y0) * width keys, row y0 first
  int width, y0, y1;
  // Optional, two per row: the first and last column any triangle may have written (first >
  // last while none). Everything outside is still empty, so its keys need not be read.
  RowSpan* covered = nullptr;
};

// Rasterizes one triangle into a band: every sample whose centre is inside (top-left rule on
// edges) and nearer than the stored key gets the triangle's key. Never allocates.
void rasterize(const ScreenTriangle& tri, const VisBand& band) noexcept;

}  // namespace r3d
