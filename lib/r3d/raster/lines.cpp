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

void rasterize_segment(const ScreenSegment& s, float half_width, std::uint16_t* mask, int width,
                       int y0, int y1) noexcept {
  // In double precision: a segment cut at the near plane close to the eye can end millions of
  // samples away, where float keeps no sub-sample position (and the interval arithmetic below
  // subtracts such large terms). Bounds are clamped before they become ints.
  const double hw = half_width, x0 = s.x0, sy0 = s.y0, x1 = s.x1, sy1 = s.y1;
  auto to_int = [](double v, int lo, int hi) { return int(std::clamp(v, double(lo), double(hi))); };
  const double ymin = std::min(sy0, sy1) - hw, ymax = std::max(sy0, sy1) + hw;
  const int row_begin = std::max(y0, to_int(std::ceil(ymin - 0.5), y0, y1));
  const int row_end = std::min(y1 - 1, to_int(std::floor(ymax - 0.5), y0 - 1, y1 - 1));
  const double dx = x1 - x0, dy = sy1 - sy0, len = std::hypot(dx, dy);
  for (int row = row_begin; row <= row_end; ++row) {
    const double yc = row + 0.5;
    // The capsule (points within hw of the segment) is convex, so each row meets it in one
    // interval: the union of the two end discs and the band around the segment's interior.
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& [ex, ey] : {std::pair{x0, sy0}, std::pair{x1, sy1}}) {
      const double h2 = hw * hw - (yc - ey) * (yc - ey);
      if (h2 >= 0) {
        const double h = std::sqrt(h2);
        lo = std::min(lo, ex - h);
        hi = std::max(hi, ex + h);
      }
    }
    if (len > 0) {
      const double ux = dx / len, uy = dy / len;
      // Along the segment: 0 <= (x - x0) * ux + (yc - y0) * uy <= len, and across it:
      // |-(x - x0) * uy + (yc - y0) * ux| <= hw. Each is an interval in x (or all or nothing).
      double a = -INFINITY, b = INFINITY;
      auto clamp_interval = [&](double coef, double base, double min_v, double max_v) {
        // min_v <= coef * x + base <= max_v
        if (coef == 0) {
          if (base < min_v || base > max_v) { a = 1; b = 0; }
          return;
        }
        double p = (min_v - base) / coef, q = (max_v - base) / coef;
        if (p > q) std::swap(p, q);
        a = std::max(a, p);
        b = std::min(b, q);
      };
      clamp_interval(ux, -x0 * ux + (yc - sy0) * uy, 0.0, len);
      clamp_interval(-uy, x0 * uy + (yc - sy0) * ux, -hw, hw);
      if (a <= b) { lo = std::min(lo, a); hi = std::max(hi, b); }
    }
    if (!(lo <= hi)) continue;
    const int c0 = to_int(std::ceil(lo - 0.5), 0, width);
    const int c1 = to_int(std::floor(hi - 0.5), -1, width - 1);
    std::uint16_t* line = mask + std::size_t(row - y0) * width;
    for (int c = c0; c <= c1; ++c) line[c] = s.tag;
  }
}

}  // namespace r3d
