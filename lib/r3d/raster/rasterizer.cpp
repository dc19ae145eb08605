#include "r3d/raster/rasterizer.h"

#include <algorithm>
#include <cmath>

namespace r3d {
namespace {

std::int64_t floor_div(std::int64_t a, std::int64_t b) {  // b > 0
  std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}
std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }  // b > 0

}  // namespace

bool setup_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, int width,
                    int height, CullMode cull, std::uint32_t prim, ScreenTriangle& out) {
  const glm::vec4* v[3] = {&a, &b, &c};
  double sx[3], sy[3], sz[3];
  for (int i = 0; i < 3; ++i) {
    const double inv_w = 1.0 / double(v[i]->w);
    // NDC to samples: x right, y down.
    sx[i] = (double(v[i]->x) * inv_w * 0.5 + 0.5) * width;
    sy[i] = (0.5 - double(v[i]->y) * inv_w * 0.5) * height;
    sz[i] = std::clamp(double(v[i]->z) * inv_w, 0.0, 1.0);
    out.x[i] = std::int32_t(std::lround(sx[i] * kSubpixel));
    out.y[i] = std::int32_t(std::lround(sy[i] * kSubpixel));
  }
  // Twice the signed area in fixed point; with y down, a triangle counter-clockwise in world
  // (front facing) has negative area.
  std::int64_t area = std::int64_t(out.x[1] - out.x[0]) * (out.y[2] - out.y[0]) -
                      std::int64_t(out.x[2] - out.x[0]) * (out.y[1] - out.y[0]);
  if (area == 0) return false;
  if (area > 0 && cull == CullMode::back) return false;
  if (area < 0) {  // make the area positive; edges are then "inside on the left"
    std::swap(out.x[1], out.x[2]);
    std::swap(out.y[1], out.y[2]);
    std::swap(sz[1], sz[2]);
    area = -area;
  }
  // Depth plane through the snapped vertices, in sample units.
  const double x0 = out.x[0] / double(kSubpixel), y0 = out.y[0] / double(kSubpixel);
  const double x1 = out.x[1] / double(kSubpixel) - x0, y1 = out.y[1] / double(kSubpixel) - y0;
  const double x2 = out.x[2] / double(kSubpixel) - x0, y2 = out.y[2] / double(kSubpixel) - y0;
  const double z1 = sz[1] - sz[0], z2 = sz[2] - sz[0];
  const double det = x1 * y2 - x2 * y1;
  const double dzdx = (z1 * y2 - z2 * y1) / det;
  const double dzdy = (x1 * z2 - x2 * z1) / det;
  out.dzdx = float(dzdx);
  out.dzdy = float(dzdy);
  out.z0 = float(sz[0] - dzdx * x0 - dzdy * y0);
  out.prim = prim;

  const std::int32_t ymin = std::min({out.y[0], out.y[1], out.y[2]});
  const std::int32_t ymax = std::max({out.y[0], out.y[1], out.y[2]});
  // Rows whose centre (row + 0.5) lies in [ymin, ymax].
  out.row_min = std::max<std::int32_t>(0, std::int32_t(ceil_div(ymin - kSubpixel / 2, kSubpixel)));
  out.row_max = std::min<std::int32_t>(height - 1,
                                       std::int32_t(floor_div(ymax - kSubpixel / 2, kSubpixel)));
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
  const int col_lo = std::max<int>(0, int(ceil_div(xmin - kSubpixel / 2, kSubpixel)));
  const int col_hi = std::min<int>(band.width - 1, int(floor_div(xmax - kSubpixel / 2, kSubpixel)));
  if (col_lo > col_hi) return;

  for (int row = row_begin; row <= row_end; ++row) {
    const std::int64_t py = std::int64_t(row) * kSubpixel + kSubpixel / 2;
    // The span of columns where all three edge functions (plus bias) are >= 0. Per edge,
    // E(col) = base + step * col with step = -dy * kSubpixel; solve exactly in integers.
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
    VisKey* keys = band.keys + std::size_t(row - band.y0) * band.width;
    const double zrow = double(t.z0) + double(t.dzdy) * (row + 0.5);
    for (std::int64_t col = lo; col <= hi; ++col) {
      float z = float(zrow + double(t.dzdx) * (double(col) + 0.5));
      z = std::clamp(z, 0.0f, 1.0f);
      const VisKey key = make_key(z, t.prim);
      if (key < keys[col]) keys[col] = key;
    }
  }
}

}  // namespace r3d
