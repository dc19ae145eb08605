// Shading the visibility buffer a row at a time: each run of a triangle's samples has its
// position and normal stepped along the row into a batch (the per-sample path, with
// perspective-correct barycentrics, serves AOVs, Gouraud, line modes and degenerate cases),
// then all flat and Phong samples of the row are lit as one vectorized batch.
#include "r3d/render/frame.h"

#include "r3d/core/simd_clones.h"
#include "r3d/shading/lighting_batch.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace r3d::detail {
namespace {

// What the samples of one triangle share.
struct TriangleCache {
  std::uint32_t prim = ~0u;
  const PreparedObject* obj = nullptr;
  std::uint32_t obj_index = 0;
  uvec3 tri{0};
  glm::vec4 clip[3]{};
  // Homogeneous barycentrics: e_i = dot((sx, sy, 1), edge[i]), normalised by their sum.
  glm::vec3 edge[3]{};
  glm::vec3 cross{0};  // the face normal, unnormalised, as the vertices turn
  float side = 1;      // -1 when the viewer sees the triangle's back
  bool has_face = false;
  glm::vec3 face{0};   // unit face normal turned towards the viewer, once face_normal ran
};

// Only flat shading and degenerate samples need the unit face normal, so it is computed when
// first asked for rather than for every triangle loaded.
const glm::vec3& face_normal(const Frame& f, TriangleCache& c) {
  if (!c.has_face) {
    const float len = glm::length(c.cross);
    c.face = len > 0 ? c.side * c.cross / len : -f.forward;
    c.has_face = true;
  }
  return c.face;
}

void load_triangle(const Frame& f, std::uint32_t prim, TriangleCache& c) {
  c.prim = prim;
  std::size_t k = 0;
  if (f.objects.size() > 1)
    k = std::size_t(std::upper_bound(f.objects.begin(), f.objects.end(), prim,
                                     [](std::uint32_t v, const PreparedObject& o) { return v < o.first_prim; }) -
                    f.objects.begin() - 1);
  c.obj = &f.objects[k];
  c.obj_index = std::uint32_t(k);
  c.tri = c.obj->triangles[prim - c.obj->first_prim];
  for (int i = 0; i < 3; ++i) c.clip[i] = c.obj->clip[c.tri[i]];
  const glm::vec3 va(c.clip[0].x, c.clip[0].y, c.clip[0].w), vb(c.clip[1].x, c.clip[1].y, c.clip[1].w),
      vc(c.clip[2].x, c.clip[2].y, c.clip[2].w);
  c.edge[0] = glm::cross(vb, vc);
  c.edge[1] = glm::cross(vc, va);
  c.edge[2] = glm::cross(va, vb);
  const glm::vec3 &p0 = c.obj->pos[c.tri.x], &p1 = c.obj->pos[c.tri.y], &p2 = c.obj->pos[c.tri.z];
  c.cross = glm::cross(p1 - p0, p2 - p0);
  // The plane's side facing the eye is the same at every point of the triangle.
  const glm::vec3 to_eye = f.perspective ? f.eye - p0 : -f.forward;
  c.side = glm::dot(c.cross, to_eye) < 0 ? -1.0f : 1.0f;
  c.has_face = false;
}

// Distance in samples from sample (px, py) to the nearest feature edge of the triangle, from
// the triangle's edge lines in homogeneous sample coordinates (exact under perspective).
float edge_distance(const glm::vec4 v[3], std::uint8_t edge_bits, float px, float py, int w, int h) {
  glm::vec3 s[3];
  for (int i = 0; i < 3; ++i)
    s[i] = {(v[i].x * 0.5f + 0.5f * v[i].w) * w, (0.5f * v[i].w - 0.5f * v[i].y) * h, v[i].w};
  float best = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (!(edge_bits & (1u << i))) continue;
    const glm::vec3 line = glm::cross(s[i], s[(i + 1) % 3]);
    const float len = std::hypot(line.x, line.y);
    if (len > 0) best = std::min(best, std::abs(line.x * px + line.y * py + line.z) / len);
  }
  return best;
}

struct RowScratch {
  LightingBatch batch;
  // Sample column and triangle of each batch entry of a textured material (texture_run).
  std::vector<int> column;
  std::vector<std::uint32_t> prim;
  std::vector<glm::vec3> at, right, below;  // textures: the entries' places (texture_colors)
  // Runs of batch entries sharing a material: (first entry, material).
  std::vector<std::pair<std::size_t, const Material*>> runs;
  // Pieces of a run whose entries are consecutive columns, so that their colours are
  // stored into the row in one loop: (first entry, its column). Each run starts a piece.
  std::vector<std::pair<std::size_t, int>> pieces;
  int next_col = -1;  // the column after the last entry's

  // Room for `count` entries of material m for columns col, col + 1, ...; returns the first.
  std::size_t add(const Material* m, std::uint32_t triangle, int col, int count = 1) {
    const bool new_run = runs.empty() || runs.back().second != m;
    if (new_run) runs.emplace_back(batch.size, m);
    if (new_run || next_col != col) pieces.emplace_back(batch.size, col);
    next_col = col + count;
    const std::size_t first = batch.size;
    if (m->texture) {
      for (int k = 0; k < count; ++k) column[first + k] = col + k;
      std::fill_n(prim.begin() + std::ptrdiff_t(first), count, triangle);
    }
    batch.size += std::size_t(count);
    return first;
  }
};

bool batched(const PreparedObject& o) {
  return o.material.draw == DrawMode::surface && (o.material.lighting != Lighting::gouraud || o.lit.empty());
}

// Whether a sample of the run of n samples from column col has a zero weight, the sum of its
// edge values taken directly or stepped from the first (the per-sample path handles those).
bool has_zero_weight(const glm::vec3* ed, float sum_base, float sum_step, int col, int n, float sy, int width) {
  int zeros = 0;
  for (int j = 0; j < n; ++j) {
    const float sx = (col + j + 0.5f) / width * 2.0f - 1.0f;
    const float sum = (sx * ed[0].x + sy * ed[0].y + ed[0].z) + (sx * ed[1].x + sy * ed[1].y + ed[1].z) +
                      (sx * ed[2].x + sy * ed[2].y + ed[2].z);
    const float w = sum_base + float(j) * sum_step;
    zeros += (sum == 0.0f) | (w == 0.0f);
  }
  return zeros != 0;
}

// A cheap proof that has_zero_weight is false: both weights are linear along the run, so
// when each is of one sign at the run's two ends, and further from 0 there than its rounding
// error could reach (a few units in the last place of its terms' sizes; 1e-4 of them here),
// no sample in between is 0. False (and the loop decides) when in doubt, NaN included.
bool clear_of_zero(const glm::vec3* ed, float sum_base, float sum_step, int col, int n, float sy, int width) {
  const float sx_last = (col + n - 1 + 0.5f) / width * 2.0f - 1.0f;
  const float sum_last = (sx_last * ed[0].x + sy * ed[0].y + ed[0].z) + (sx_last * ed[1].x + sy * ed[1].y + ed[1].z) +
                         (sx_last * ed[2].x + sy * ed[2].y + ed[2].z);
  float size = 0;  // sx is within [-1, 1]
  for (int i = 0; i < 3; ++i) size += std::abs(ed[i].x) * 1.01f + std::abs(sy * ed[i].y) + std::abs(ed[i].z);
  const float w_last = sum_base + float(n - 1) * sum_step;
  const float w_size = std::abs(sum_base) + float(n - 1) * std::abs(sum_step);
  constexpr float margin = 1e-4f;
  if (!(size > 1e-30f && w_size > 1e-30f)) return false;  // no relative bound among subnormals
  return ((sum_base > 0 && sum_last > 0) || (sum_base < 0 && sum_last < 0)) &&
         std::min(std::abs(sum_base), std::abs(sum_last)) > margin * size &&
         ((sum_base > 0 && w_last > 0) || (sum_base < 0 && w_last < 0)) &&
         std::min(std::abs(sum_base), std::abs(w_last)) > margin * w_size;
}

// The common case, for the whole run of samples of the triangle starting at `col`: positions
// and normals stepped from the run's first sample, without a division or square root (the
// batch divides the position by w and normalises the normal, vectorized), in loops the compiler
// vectorizes. Returns the samples taken: 0 when the run needs the per-sample path of
// shade_row (other shadings, a sample with a zero weight).
int batch_run(const Frame& f, TriangleCache& tc, const VisKey* keys, int col, float sy, const RowAovs& aovs,
              RowScratch& s) {
  const PreparedObject& o = *tc.obj;
  if (!batched(o)) return 0;
  int end = col + 1;
  while (end < f.width && keys[end] != kEmptyKey && key_prim(keys[end]) == tc.prim) ++end;
  const int n = end - col;
  const float k = 2.0f / f.width;  // d(sx)/d(col)
  const glm::vec3 de(tc.edge[0].x * k, tc.edge[1].x * k, tc.edge[2].x * k);
  const float sum_step = de.x + de.y + de.z;
  const glm::vec3* ed = tc.edge;
  const float sx0 = (col + 0.5f) / f.width * 2.0f - 1.0f;
  const glm::vec3 e(sx0 * ed[0].x + sy * ed[0].y + ed[0].z, sx0 * ed[1].x + sy * ed[1].y + ed[1].z,
                    sx0 * ed[2].x + sy * ed[2].y + ed[2].z);
  const float sum_base = e.x + e.y + e.z;
  if (!clear_of_zero(ed, sum_base, sum_step, col, n, sy, f.width) &&
      has_zero_weight(ed, sum_base, sum_step, col, n, sy, f.width))
    return 0;
  // The edge values and everything linear in them (the unnormalised position and normal)
  // change by a constant step per column: value(col + j) = base + j * step.
  const uvec3 t = tc.tri;
  const glm::vec3 pb = e.x * o.pos[t.x] + e.y * o.pos[t.y] + e.z * o.pos[t.z];
  const glm::vec3 ps = de.x * o.pos[t.x] + de.y * o.pos[t.y] + de.z * o.pos[t.z];
  const bool smooth = !o.nrm.empty() && o.material.lighting != Lighting::flat;
  glm::vec3 nb{0}, ns{0};
  if (smooth) {
    nb = e.x * o.nrm[t.x] + e.y * o.nrm[t.y] + e.z * o.nrm[t.z];
    ns = de.x * o.nrm[t.x] + de.y * o.nrm[t.y] + de.z * o.nrm[t.z];
  }
  const std::size_t i0 = s.add(&o.material, tc.prim, col, n);
  LightingBatch& bt = s.batch;
  float *px = bt.px.data() + i0, *py = bt.py.data() + i0, *pz = bt.pz.data() + i0, *pw = bt.pw.data() + i0;
  float *nx = bt.nx.data() + i0, *ny = bt.ny.data() + i0, *nz = bt.nz.data() + i0;
  const float side = tc.side;
  for (int j = 0; j < n; ++j) {
    const float step = float(j);
    const float w = sum_base + step * sum_step;
    px[j] = pb.x + step * ps.x;
    py[j] = pb.y + step * ps.y;
    pz[j] = pb.z + step * ps.z;
    pw[j] = w;
  }
  if (smooth) {
    for (int j = 0; j < n; ++j) {
      const float step = float(j);
      const float sgn = sum_base + step * sum_step < 0 ? -side : side;
      nx[j] = sgn * (nb.x + step * ns.x);
      ny[j] = sgn * (nb.y + step * ns.y);
      nz[j] = sgn * (nb.z + step * ns.z);
    }
  } else {
    const glm::vec3 face = face_normal(f, tc);
    std::fill_n(nx, n, face.x);
    std::fill_n(ny, n, face.y);
    std::fill_n(nz, n, face.z);
  }
  if (aovs.id) std::fill_n(aovs.id + col, n, float(tc.obj_index + 1));
  return n;
}

// Perspective-correct barycentrics of the triangle at NDC point (sx, sy).
glm::vec3 barycentrics(const TriangleCache& tc, float sx, float sy) {
  const glm::vec3 e(sx * tc.edge[0].x + sy * tc.edge[0].y + tc.edge[0].z,
                    sx * tc.edge[1].x + sy * tc.edge[1].y + tc.edge[1].z,
                    sx * tc.edge[2].x + sy * tc.edge[2].y + tc.edge[2].z);
  const float sum = e.x + e.y + e.z;
  return sum != 0.0f ? e / sum : glm::vec3(1.0f / 3);
}

// The surface colours of the batch entries [begin, end), all of one textured object: each
// entry's place at its sample and one sample to the right and below, on the triangle's plane.
void texture_run(const Frame& f, RowScratch& s, std::size_t begin, std::size_t end, int row) {
  const std::size_t n = end - begin;
  if (s.at.size() < n) s.at.resize(n), s.right.resize(n), s.below.resize(n);
  TriangleCache tc;
  const float dx = 2.0f / f.width;
  const float sy = 1.0f - (row + 0.5f) / f.height * 2.0f, sy_below = 1.0f - (row + 1.5f) / f.height * 2.0f;
  for (std::size_t i = begin; i < end; ++i) {
    if (s.prim[i] != tc.prim) load_triangle(f, s.prim[i], tc);
    const PreparedObject& o = *tc.obj;
    const float sx = (s.column[i] + 0.5f) / f.width * 2.0f - 1.0f;
    const glm::vec3 b[3] = {barycentrics(tc, sx, sy), barycentrics(tc, sx + dx, sy), barycentrics(tc, sx, sy_below)};
    const uvec3 t = tc.tri;
    const glm::vec3 corner[3] = {o.pos[t.x], o.pos[t.y], o.pos[t.z]};
    s.at[i - begin] = o.texture.place(corner, t, b[0]);
    s.right[i - begin] = o.texture.place(corner, t, b[1]);
    s.below[i - begin] = o.texture.place(corner, t, b[2]);
  }
  load_triangle(f, s.prim[begin], tc);
  LightingBatch& bt = s.batch;
  texture_colors(tc.obj->texture, n, s.at.data(), s.right.data(), s.below.data(), bt.cr.data() + begin,
                 bt.cg.data() + begin, bt.cb.data() + begin);
}

void put(float* rgba, const glm::vec4& c) {
  rgba[0] = c.r;
  rgba[1] = c.g;
  rgba[2] = c.b;
  rgba[3] = c.a;
}

// n pixels of one colour (the loop vectorizes: the colour is in locals, not behind a pointer
// that could alias the row).
R3D_CLONES void fill_rgba(float* __restrict rgba, std::size_t n, float r, float g, float b, float a) {
  for (std::size_t i = 0; i < n; ++i) {
    rgba[4 * i] = r;
    rgba[4 * i + 1] = g;
    rgba[4 * i + 2] = b;
    rgba[4 * i + 3] = a;
  }
}

// The lit colours of n consecutive columns of material alpha a over the background bg:
// (r a, g a, b a, a) + bg (1 - a), the very operations of put(glm::vec4(...) + bg * (1 - a)).
R3D_CLONES void store_over(float* __restrict rgba, std::size_t n, const float* __restrict r,
                           const float* __restrict g, const float* __restrict b, float a, float br, float bg,
                           float bb, float ba) {
  const float t = 1.0f - a, kr = br * t, kg = bg * t, kb = bb * t, ka = a + ba * t;
  for (std::size_t i = 0; i < n; ++i) {
    rgba[4 * i] = r[i] * a + kr;
    rgba[4 * i + 1] = g[i] * a + kg;
    rgba[4 * i + 2] = b[i] * a + kb;
    rgba[4 * i + 3] = ka;
  }
}

// A layer's colours (premultiplied already) of n consecutive columns, as they are.
R3D_CLONES void store_layer(float* __restrict rgba, std::size_t n, const float* __restrict r,
                            const float* __restrict g, const float* __restrict b, float a) {
  for (std::size_t i = 0; i < n; ++i) {
    rgba[4 * i] = r[i];
    rgba[4 * i + 1] = g[i];
    rgba[4 * i + 2] = b[i];
    rgba[4 * i + 3] = a;
  }
}

// Columns [begin, end) of the row are background, colour bg.
void fill_background(const glm::vec4& bg, float* rgba, const RowAovs& aovs, int begin, int end) {
  if (begin >= end) return;
  fill_rgba(rgba + 4 * begin, std::size_t(end - begin), bg.r, bg.g, bg.b, bg.a);
  if (aovs.depth) std::fill(aovs.depth + begin, aovs.depth + end, std::numeric_limits<float>::infinity());
  if (aovs.id) std::fill(aovs.id + begin, aovs.id + end, 0.0f);
  if (aovs.normal) std::fill(aovs.normal + begin, aovs.normal + end, glm::vec3(0));
}

}  // namespace

void shade_row(const Frame& f, const VisKey* keys, int row, RowSpan covered, float* rgba, const RowAovs& aovs,
               bool layer) {
  thread_local RowScratch scratch;
  LightingBatch& bt = scratch.batch;
  bt.reserve(std::size_t(f.width));
  if (scratch.column.size() < std::size_t(f.width)) scratch.column.resize(f.width), scratch.prim.resize(f.width);
  bt.clear();
  scratch.runs.clear();
  scratch.pieces.clear();
  scratch.next_col = -1;
  TriangleCache tc;
  const float sy = 1.0f - (row + 0.5f) / f.height * 2.0f;
  const int first = std::clamp(covered.first, 0, f.width), last = std::clamp(covered.last + 1, first, f.width);
  const glm::vec4 bg = layer ? glm::vec4(0) : f.background;
  fill_background(bg, rgba, aovs, 0, first);
  fill_background(bg, rgba, aovs, last, f.width);
  for (int col = first; col < last; ++col) {
    const VisKey key = keys[col];
    if (key == kEmptyKey) {
      int end = col + 1;
      while (end < last && keys[end] == kEmptyKey) ++end;
      fill_background(bg, rgba, aovs, col, end);
      col = end - 1;
      continue;
    }
    const std::uint32_t prim = key_prim(key);
    if (prim != tc.prim) {
      load_triangle(f, prim, tc);
      if (const int taken = batch_run(f, tc, keys, col, sy, aovs, scratch)) {
        col += taken - 1;
        continue;
      }
    }
    const PreparedObject& o = *tc.obj;
    const Material& m = o.material;
    const float sx = (col + 0.5f) / f.width * 2.0f - 1.0f;
    const glm::vec3 e(sx * tc.edge[0].x + sy * tc.edge[0].y + tc.edge[0].z,
                      sx * tc.edge[1].x + sy * tc.edge[1].y + tc.edge[1].z,
                      sx * tc.edge[2].x + sy * tc.edge[2].y + tc.edge[2].z);
    const float sum = e.x + e.y + e.z;
    const uvec3 t = tc.tri;
    const float a = m.color.a;
    const bool smooth = !o.nrm.empty() && m.lighting != Lighting::flat;
    const glm::vec3 b = sum != 0.0f ? e / sum : glm::vec3(1.0f / 3);
    const glm::vec3 p = b.x * o.pos[t.x] + b.y * o.pos[t.y] + b.z * o.pos[t.z];
    glm::vec3 n;
    float len = 0;
    if (smooth) {
      const glm::vec3 s = b.x * o.nrm[t.x] + b.y * o.nrm[t.y] + b.z * o.nrm[t.z];
      len = glm::length(s);
      if (len > 0) n = tc.side * s / len;
    }
    if (!(len > 0)) n = face_normal(f, tc);
    if (aovs.depth) aovs.depth[col] = glm::dot(p - f.eye, f.forward);
    if (aovs.id) aovs.id[col] = float(tc.obj_index + 1);
    if (aovs.normal) aovs.normal[col] = n;
    if (m.lighting == Lighting::gouraud && !o.lit.empty()) {
      glm::vec3 rgb = b.x * o.lit[t.x] + b.y * o.lit[t.y] + b.z * o.lit[t.z];
      for (std::size_t k = 0; k < o.lit_shadowed.size(); ++k) {
        const auto& lk = o.lit_shadowed[k];
        const float vis = f.lights[f.shadowed[k]].shadow->visibility(p, n);
        if (vis > 0.0f) rgb += vis * (b.x * lk[t.x] + b.y * lk[t.y] + b.z * lk[t.z]);
      }
      // A layer's colour is premultiplied already (PreparedObject::see_through).
      put(rgba + 4 * col, layer ? glm::vec4(rgb, a) : glm::vec4(rgb * a, a) + f.background * (1.0f - a));
      continue;
    }
    if (m.draw != DrawMode::surface) {
      const float d = edge_distance(tc.clip, o.edges[prim - o.first_prim], col + 0.5f, row + 0.5f, f.width, f.height);
      // Lines one output pixel wide on the background colour.
      put(rgba + 4 * col, d <= 0.5f * f.aa ? glm::vec4(glm::vec3(m.color) * kLineDarkening, 1.0f) : f.background);
      continue;
    }
    const std::size_t i = scratch.add(&m, prim, col);
    bt.px[i] = p.x; bt.py[i] = p.y; bt.pz[i] = p.z; bt.pw[i] = 1.0f;
    bt.nx[i] = n.x; bt.ny[i] = n.y; bt.nz[i] = n.z;
  }
  std::size_t piece = 0;
  for (std::size_t r = 0; r < scratch.runs.size(); ++r) {
    const std::size_t begin = scratch.runs[r].first;
    const std::size_t end = r + 1 < scratch.runs.size() ? scratch.runs[r + 1].first : bt.size;
    const Material& m = *scratch.runs[r].second;
    const bool textured = m.texture && m.draw == DrawMode::surface;
    if (textured) texture_run(f, scratch, begin, end, row);
    light_batch(bt, begin, end, m, f.lights, f.perspective, f.eye, -f.forward, textured);
    const float a = m.color.a;
    // The run's pieces of consecutive columns, each stored in one loop.
    while (piece < scratch.pieces.size() && scratch.pieces[piece].first < end) {
      const std::size_t p0 = scratch.pieces[piece].first;
      const std::size_t p1 = ++piece < scratch.pieces.size() ? std::min(scratch.pieces[piece].first, end) : end;
      const int col0 = scratch.pieces[piece - 1].second;
      float* out = rgba + 4 * std::size_t(col0);
      // The AOVs from the very points and normals lit, so that asking for them changes no colour.
      for (std::size_t i = p0; aovs.depth && i < p1; ++i)
        aovs.depth[col0 + int(i - p0)] = glm::dot(glm::vec3(bt.px[i], bt.py[i], bt.pz[i]) - f.eye, f.forward);
      for (std::size_t i = p0; aovs.normal && i < p1; ++i)
        aovs.normal[col0 + int(i - p0)] = glm::vec3(bt.nx[i], bt.ny[i], bt.nz[i]);
      if (layer)
        store_layer(out, p1 - p0, bt.r.data() + p0, bt.g.data() + p0, bt.b.data() + p0, a);
      else
        store_over(out, p1 - p0, bt.r.data() + p0, bt.g.data() + p0, bt.b.data() + p0, a, f.background.r,
                   f.background.g, f.background.b, f.background.a);
    }
  }
}

}  // namespace r3d::detail
