#include "r3d/raster/rasterizer.h"

#include "r3d/core/simd_clones.h"

#include <algorithm>
#include <cmath>

namespace r3d {
namespace {

// Division by kSubpixel rounding down or up; an arithmetic shift floors negatives too.
std::int64_t floor_sub(std::int64_t a) { return a >> kSubpixelBits; }
std::int64_t ceil_sub(std::int64_t a) { return -((-a) >> kSubpixelBits); }

std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }  // b > 0

// Rounds half away from zero, like lround, without a library call.
std::int32_t round_fixed(double v) { return std::int32_t(v + (v >= 0 ? 0.5 : -0.5)); }

// Writes the triangle's key into columns [lo, hi] of a row where it is nearer. Every sample
// is stored (the old key where that is nearer) so that the loop vectorizes; the depth is the
// same double expression per sample as in the narrow path. Unsigned keys are compared as
// signed ones with the top bit flipped, which AVX2 has an instruction for.
R3D_CLONES void fill_span(VisKey* __restrict keys, int lo, int hi, double zrow, float dzdx,
                          std::uint32_t prim) noexcept {
  constexpr VisKey flip = VisKey(1) << 63;
  for (int col = lo; col <= hi; ++col) {
    float z = float(zrow + double(dzdx) * (double(col) + 0.5));
    z = z < 0.0f ? 0.0f : (1.0f < z ? 1.0f : z);  // std::clamp's comparisons, NaN kept alike
    const VisKey key = make_key(z, prim);
    const VisKey old = keys[col];
    keys[col] = std::int64_t(key ^ flip) < std::int64_t(old ^ flip) ? key : old;
  }
}

}  // namespace

ScreenVertex project_vertex(const glm::vec4& v, int width, int height) {
  const double inv_w = 1.0 / double(v.w);
  // NDC to samples: x right, y down.
  const double sx = (double(v.x) * inv_w * 0.5 + 0.5) * width;
  const double sy = (0.5 - double(v.y) * inv_w * 0.5) * height;
  return {round_fixed(sx * kSubpixel), round_fixed(sy * kSubpixel),
          float(std::clamp(double(v.z) * inv_w, 0.0, 1.0))};
}

bool setup_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, int width,
                    int height, CullMode cull, std::uint32_t prim, ScreenTriangle& out) {
  return setup_triangle(project_vertex(a, width, height), project_vertex(b, width, height),
                        project_vertex(c, width, height), height, cull, prim, out);
}

bool setup_triangle(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, int height,
                    CullMode cull, std::uint32_t prim, ScreenTriangle& out) {
  // Twice the signed area in fixed point; with y down, a triangle counter-clockwise in world
  // (front facing) has negative area.
  std::int64_t area = std::int64_t(b.x - a.x) * (c.y - a.y) - std::int64_t(c.x - a.x) * (b.y - a.y);
  if (area == 0) return false;
  if (area > 0 && cull == CullMode::back) return false;
  // Make the area positive (edges are then "inside on the left") by swapping b and c.
  const ScreenVertex* v[3] = {&a, area < 0 ? &c : &b, area < 0 ? &b : &c};
  for (int i = 0; i < 3; ++i) {
    out.x[i] = v[i]->x;
    out.y[i] = v[i]->y;
  }
  // Depth plane through the snapped vertices, in sample units.
  const double x0 = out.x[0] / double(kSubpixel), y0 = out.y[0] / double(kSubpixel);
  const double x1 = out.x[1] / double(kSubpixel) - x0, y1 = out.y[1] / double(kSubpixel) - y0;
  const double x2 = out.x[2] / double(kSubpixel) - x0, y2 = out.y[2] / double(kSubpixel) - y0;
  const double z0 = v[0]->z, z1 = double(v[1]->z) - z0, z2 = double(v[2]->z) - z0;
  const double det = x1 * y2 - x2 * y1;
  const double dzdx = (z1 * y2 - z2 * y1) / det;
  const double dzdy = (x1 * z2 - x2 * z1) / det;
  out.dzdx = float(dzdx);
  out.dzdy = float(dzdy);
  out.z0 = float(z0 - dzdx * x0 - dzdy * y0);
  out.prim = prim;

  const std::int32_t ymin = std::min({out.y[0], out.y[1], out.y[2]});
  const std::int32_t ymax = std::max({out.y[0], out.y[1], out.y[2]});
  // Rows whose centre (row + 0.5) lies in [ymin, ymax].
  out.row_min = std::max<std::int32_t>(0, std::int32_t(ceil_sub(ymin - kSubpixel / 2)));
  out.row_max = std::min<std::int32_t>(height - 1, std::int32_t(floor_sub(ymax - kSubpixel / 2)));
  return out.row_min <= out.row_max;
}

void rasterize(const ScreenTriangle& t, const VisBand& band) noexcept {
  const int row_begin = std::max(t.row_min, band.y0);
  const int row_end = std::min(t.row_max, band.y1 - 1);
  if (row_begin > row_end) return;

  // Edge i runs from vertex i to vertex i+1. E(P) = dx * (Py - yi) - dy * (Px - xi) is
  // positive inside. Samples exactly on an edge belong to the triangle only for top and left
  // edges (y down: a left edge goes up, a top edge is horizontal going right), so a sample on
  // an edge shared by two triangles is drawn exactly once.
  std::int64_t dx[3], dy[3], bias[3];
  for (int i = 0; i < 3; ++i) {
    const int j = (i + 1) % 3;
    dx[i] = t.x[j] - t.x[i];
    dy[i] = t.y[j] - t.y[i];
    const bool top_left = dy[i] < 0 || (dy[i] == 0 && dx[i] > 0);
    bias[i] = top_left ? 0 : -1;
  }
  const std::int32_t xmin = std::min({t.x[0], t.x[1], t.x[2]});
  const std::int32_t xmax = std::max({t.x[0], t.x[1], t.x[2]});
  const int col_lo = std::max<int>(0, int(ceil_sub(xmin - kSubpixel / 2)));
  const int col_hi = std::min<int>(band.width - 1, int(floor_sub(xmax - kSubpixel / 2)));
  if (col_lo > col_hi) return;
  // Narrow triangles (most of a dense mesh): test each sample of the row, which is cheaper
  // than solving for the span; both are exact, so they cover the same samples.
  const bool narrow = col_hi - col_lo < 8;

  for (int row = row_begin; row <= row_end; ++row) {
    const std::int64_t py = std::int64_t(row) * kSubpixel + kSubpixel / 2;
    // The span of columns where all three edge functions (plus bias) are >= 0. Per edge,
    // E(col) = base + step * col with step = -dy * kSubpixel; solve exactly in integers.
    const double zrow = double(t.z0) + double(t.dzdy) * (row + 0.5);
    VisKey* keys = band.keys + std::size_t(row - band.y0) * band.width;
    if (narrow) {
      if (band.covered) band.covered[row - band.y0].add(col_lo, col_hi);
      std::int64_t e[3], step[3];
      for (int i = 0; i < 3; ++i) {
        step[i] = -dy[i] * kSubpixel;
        e[i] = dx[i] * (py - t.y[i]) - dy[i] * (kSubpixel / 2 - t.x[i]) + bias[i] + step[i] * col_lo;
      }
      for (int col = col_lo; col <= col_hi; ++col) {
        if ((e[0] | e[1] | e[2]) >= 0) {  // all three non-negative
          float z = float(zrow + double(t.dzdx) * (double(col) + 0.5));
          z = std::clamp(z, 0.0f, 1.0f);
          const VisKey key = make_key(z, t.prim);
          if (key < keys[col]) keys[col] = key;
        }
        for (int i = 0; i < 3; ++i) e[i] += step[i];
      }
      continue;
    }
    std::int64_t lo = col_lo, hi = col_hi;
    for (int i = 0; i < 3; ++i) {
      const std::int64_t base =
          dx[i] * (py - t.y[i]) - dy[i] * (kSubpixel / 2 - t.x[i]) + bias[i];
      const std::int64_t step = -dy[i] * kSubpixel;
      if (step > 0) lo = std::max(lo, ceil_div(-base, step));
      else if (step < 0) hi = std::min(hi, floor_div(base, -step));
      else if (base < 0) { lo = 1; hi = 0; }
    }
    if (lo > hi) continue;
    if (band.covered) band.covered[row - band.y0].add(std::int32_t(lo), std::int32_t(hi));
    fill_span(keys, int(lo), int(hi), zrow, t.dzdx, t.prim);
  }
}

}  // namespace r3d
