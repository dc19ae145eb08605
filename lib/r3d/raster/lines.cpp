#include "r3d/raster/lines.h"

#include <algorithm>
#include <cmath>

namespace r3d {

bool setup_segment(glm::vec4 a, glm::vec4 b, int width, int height, std::uint16_t tag, ScreenSegment& out) {
  // Near (z >= 0) and far (z <= w) planes; the sides are handled by the row/column bounds.
  for (int k = 0; k < 2; ++k) {
    const float da = k == 0 ? a.z : a.w - a.z, db = k == 0 ? b.z : b.w - b.z;
    if (da < 0 && db < 0) return false;
    if (da < 0) a = a + (b - a) * (da / (da - db));
    else if (db < 0) b = b + (a - b) * (db / (db - da));
  }
  if (a.w <= 0 || b.w <= 0) return false;
  out.x0 = (a.x / a.w * 0.5f + 0.5f) * width;
  out.y0 = (0.5f - a.y / a.w * 0.5f) * height;
  out.x1 = (b.x / b.w * 0.5f + 0.5f) * width;
  out.y1 = (0.5f - b.y / b.w * 0.5f) * height;
  out.tag = tag;
  return std::isfinite(out.x0) && std::isfinite(out.y0) && std::isfinite(out.x1) && std::isfinite(out.y1);
}

void rasterize_segment(const ScreenSegment& s, float hw, std::uint16_t* mask, int width, int y0,
                       int y1) noexcept {
  const float ymin = std::min(s.y0, s.y1) - hw, ymax = std::max(s.y0, s.y1) + hw;
  const int row_begin = std::max(y0, int(std::ceil(ymin - 0.5f)));
  const int row_end = std::min(y1 - 1, int(std::floor(ymax - 0.5f)));
  const float dx = s.x1 - s.x0, dy = s.y1 - s.y0, len = std::hypot(dx, dy);
  for (int row = row_begin; row <= row_end; ++row) {
    const float yc = row + 0.5f;
    // The capsule (points within hw of the segment) is convex, so each row meets it in one
    // interval: the union of the two end discs and the band around the segment's interior.
    float lo = INFINITY, hi = -INFINITY;
    for (const auto& [ex, ey] : {std::pair{s.x0, s.y0}, std::pair{s.x1, s.y1}}) {
      const float h2 = hw * hw - (yc - ey) * (yc - ey);
      if (h2 >= 0) {
        const float h = std::sqrt(h2);
        lo = std::min(lo, ex - h);
        hi = std::max(hi, ex + h);
      }
    }
    if (len > 0) {
      const float ux = dx / len, uy = dy / len;
      // Along the segment: 0 <= (x - x0) * ux + (yc - y0) * uy <= len, and across it:
      // |-(x - x0) * uy + (yc - y0) * ux| <= hw. Each is an interval in x (or all or nothing).
      float a = -INFINITY, b = INFINITY;
      auto clamp_interval = [&](float coef, float base, float min_v, float max_v) {
        // min_v <= coef * x + base <= max_v
        if (coef == 0) {
          if (base < min_v || base > max_v) { a = 1; b = 0; }
          return;
        }
        float p = (min_v - base) / coef, q = (max_v - base) / coef;
        if (p > q) std::swap(p, q);
        a = std::max(a, p);
        b = std::min(b, q);
      };
      clamp_interval(ux, -s.x0 * ux + (yc - s.y0) * uy, 0.0f, len);
      clamp_interval(-uy, s.x0 * uy + (yc - s.y0) * ux, -hw, hw);
      if (a <= b) { lo = std::min(lo, a); hi = std::max(hi, b); }
    }
    if (!(lo <= hi)) continue;
    const int c0 = std::max(0, int(std::ceil(lo - 0.5f)));
    const int c1 = std::min(width - 1, int(std::floor(hi - 0.5f)));
    std::uint16_t* line = mask + std::size_t(row - y0) * width;
    for (int c = c0; c <= c1; ++c) line[c] = s.tag;
  }
}

}  // namespace r3d
