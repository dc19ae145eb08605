// Triangle setup and the scanline Z-buffer, driven directly in screen coordinates.
#include "r3d/raster/rasterizer.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

using namespace r3d;

namespace {

constexpr int W = 64, H = 64;

// The clip-space point (w = 1) that lands on sample coordinates (sx, sy), x right, y down.
glm::vec4 at_sample(double sx, double sy, float depth = 0.5f) {
  return {float(sx / W * 2 - 1), float(1 - sy / H * 2), depth, 1.0f};
}

struct Buffer {
  std::vector<VisKey> keys = std::vector<VisKey>(std::size_t(W) * H, kEmptyKey);
  VisBand band() { return {keys.data(), W, 0, H}; }
  VisKey at(int x, int y) const { return keys[std::size_t(y) * W + x]; }
};

// Coverage of one triangle, rasterized alone, as a 0/1 mask.
std::vector<int> coverage(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c,
                          CullMode cull = CullMode::none) {
  Buffer buf;
  ScreenTriangle st;
  if (setup_triangle(a, b, c, W, H, cull, 0, st)) rasterize(st, buf.band());
  std::vector<int> mask(buf.keys.size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = buf.keys[i] != kEmptyKey;
  return mask;
}

// Fixed-point (1/256 sample) point, as setup_triangle snaps vertices.
struct Fx { std::int64_t x, y; };
Fx snap(double sx, double sy) { return {std::lround(sx * kSubpixel), std::lround(sy * kSubpixel)}; }
std::int64_t cross(Fx o, Fx a, Fx b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }
// Whether q lies on the closed segment [a, b] (exact).
bool on_segment(Fx q, Fx a, Fx b) {
  return cross(a, b, q) == 0 && std::min(a.x, b.x) <= q.x && q.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= q.y && q.y <= std::max(a.y, b.y);
}
// Strictly inside triangle (a, b, c) of either orientation (exact).
bool strictly_inside(Fx q, Fx a, Fx b, Fx c) {
  const std::int64_t d0 = cross(a, b, q), d1 = cross(b, c, q), d2 = cross(c, a, q);
  return (d0 > 0 && d1 > 0 && d2 > 0) || (d0 < 0 && d1 < 0 && d2 < 0);
}

// Whether the pixel centre q belongs to triangle (a, b, c) by the top-left rule, decided from
// the geometry (y down): inside, or on an edge that is a top edge (horizontal, interior below)
// or a left edge (interior to its right).
bool covers_top_left(Fx q, Fx a, Fx b, Fx c) {
  const Fx v[3] = {a, b, c};
  const std::int64_t area = cross(a, b, c);
  if (area == 0) return false;
  for (int i = 0; i < 3; ++i) {
    const Fx p = v[i], r = v[(i + 1) % 3], o = v[(i + 2) % 3];
    const std::int64_t e = cross(p, r, q) * (area > 0 ? 1 : -1);  // > 0: interior side
    if (e > 0) continue;
    if (e < 0) return false;
    bool top_left;
    if (p.y == r.y) top_left = o.y > p.y;
    else  // sign of (o.x - x of the edge at o.y)
      top_left = ((o.x - p.x) * (r.y - p.y) - (o.y - p.y) * (r.x - p.x)) * (r.y > p.y ? 1 : -1) > 0;
    if (!top_left) return false;
  }
  return true;
}

struct FanResult {
  std::size_t inside = 0, shared_edge = 0, outline = 0;  // classified pixel centres
};

// Rasterizes a closed fan (centre, outer[i], outer[i+1]) triangle by triangle, alternating
// the winding, and checks every pixel against the exact outline.
FanResult check_fan(double cx, double cy, const std::vector<std::array<double, 2>>& outer) {
  const std::size_t n = outer.size();
  std::vector<int> count(std::size_t(W) * H, 0);
  const Fx c = snap(cx, cy);
  std::vector<Fx> p;
  for (const auto& o : outer) p.push_back(snap(o[0], o[1]));
  for (std::size_t i = 0; i < n; ++i) {
    const auto& o0 = outer[i];
    const auto& o1 = outer[(i + 1) % n];
    const glm::vec4 a = at_sample(cx, cy), b = at_sample(o0[0], o0[1]), d = at_sample(o1[0], o1[1]);
    // Both orientations, and the centre in different vertex slots.
    const auto mask = (i % 3 == 0) ? coverage(a, b, d) : (i % 3 == 1) ? coverage(d, b, a) : coverage(b, a, d);
    ScreenTriangle st;
    REQUIRE(setup_triangle(a, b, d, W, H, CullMode::none, 0, st));
    // The snapped vertices are the ones this test reasons about.
    std::vector<std::pair<std::int64_t, std::int64_t>> got, want{{c.x, c.y}, {p[i].x, p[i].y},
                                                                  {p[(i + 1) % n].x, p[(i + 1) % n].y}};
    for (int k = 0; k < 3; ++k) got.emplace_back(st.x[k], st.y[k]);
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    REQUIRE(got == want);
    for (std::size_t k = 0; k < mask.size(); ++k) count[k] += mask[k];
  }
  FanResult r;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const Fx q{std::int64_t(x) * kSubpixel + kSubpixel / 2, std::int64_t(y) * kSubpixel + kSubpixel / 2};
      const int k = count[std::size_t(y) * W + x];
      INFO("pixel (" << x << ", " << y << ") covered " << k << " times");
      bool outline = false, spoke = q.x == c.x && q.y == c.y, inside = false;
      for (std::size_t i = 0; i < n; ++i) {
        outline = outline || on_segment(q, p[i], p[(i + 1) % n]);
        spoke = spoke || on_segment(q, c, p[i]);
        inside = inside || strictly_inside(q, c, p[i], p[(i + 1) % n]);
      }
      if (outline) {
        ++r.outline;
        CHECK(k <= 1);
      } else if (spoke) {
        ++r.shared_edge;
        CHECK(k == 1);  // on an edge shared by two triangles, or the shared centre vertex
      } else if (inside) {
        ++r.inside;
        CHECK(k == 1);
      } else {
        CHECK(k == 0);
      }
    }
  return r;
}

}  // namespace

TEST_CASE("make_key orders by depth, then by primitive", "[raster]") {
  CHECK(make_key(0.25f, 7) < make_key(0.5f, 0));
  CHECK(make_key(0.5f, 3) < make_key(0.5f, 4));
  CHECK(make_key(0.0f, 0) < make_key(1.0f, 0));
  CHECK(make_key(1.0f, 0xfffffffeu) < kEmptyKey);
  for (float d : {0.0f, 1e-30f, 0.125f, 0.3f, 0.999999f, 1.0f}) {
    CHECK(key_depth(make_key(d, 42)) == d);
    CHECK(key_prim(make_key(d, 42)) == 42u);
  }
}

TEST_CASE("setup_triangle snaps to 1/256 sample and finds the rows it covers", "[raster]") {
  ScreenTriangle st;
  // Vertex y from 10.3 to 20.7: rows whose centre lies in between are 10 .. 20.
  REQUIRE(setup_triangle(at_sample(5.1, 10.3), at_sample(30.2, 20.7), at_sample(12.9, 15.0), W, H,
                         CullMode::none, 9, st));
  CHECK(st.row_min == 10);
  CHECK(st.row_max == 20);
  CHECK(st.prim == 9u);
  // Rows are clamped to the target.
  REQUIRE(setup_triangle(at_sample(-20, -20), at_sample(90, -20), at_sample(10, 90), W, H,
                         CullMode::none, 0, st));
  CHECK(st.row_min == 0);
  CHECK(st.row_max == H - 1);
  // A triangle between two row centres covers no row.
  CHECK_FALSE(setup_triangle(at_sample(5, 10.6), at_sample(30, 10.6), at_sample(12, 11.4), W, H,
                             CullMode::none, 0, st));
  // Degenerate (collinear after snapping).
  CHECK_FALSE(setup_triangle(at_sample(1, 1), at_sample(20, 20), at_sample(40, 40), W, H,
                             CullMode::none, 0, st));
}

TEST_CASE("setup_triangle is invariant under the homogeneous scale of clip coordinates", "[raster]") {
  const glm::vec4 a = at_sample(5.25, 10.5), b = at_sample(30.75, 20.25), c = at_sample(12.5, 40.0);
  ScreenTriangle s1, s2;
  REQUIRE(setup_triangle(a, b, c, W, H, CullMode::none, 0, s1));
  REQUIRE(setup_triangle(a * 4.0f, b * 4.0f, c * 4.0f, W, H, CullMode::none, 0, s2));
  for (int k = 0; k < 3; ++k) {
    CHECK(s1.x[k] == s2.x[k]);
    CHECK(s1.y[k] == s2.y[k]);
  }
  CHECK(s1.x[0] == 5 * kSubpixel + kSubpixel / 4);
}

TEST_CASE("back-face culling keeps counter-clockwise (front-facing) triangles", "[raster]") {
  // Counter-clockwise in NDC (y up) is front facing; with y down that is clockwise on screen.
  const glm::vec4 a{-0.5f, -0.5f, 0.5f, 1}, b{0.5f, -0.5f, 0.5f, 1}, c{0.0f, 0.5f, 0.5f, 1};
  ScreenTriangle st;
  CHECK(setup_triangle(a, b, c, W, H, CullMode::back, 0, st));
  CHECK_FALSE(setup_triangle(a, c, b, W, H, CullMode::back, 0, st));
  CHECK(setup_triangle(a, c, b, W, H, CullMode::none, 0, st));
  // Either way the covered samples are the same.
  CHECK(coverage(a, b, c, CullMode::back) == coverage(a, c, b, CullMode::none));
}

TEST_CASE("coverage does not depend on the vertex order", "[raster]") {
  const glm::vec4 v[3] = {at_sample(3.5, 4.5), at_sample(40.5, 12.5), at_sample(20.5, 50.5)};
  const auto ref = coverage(v[0], v[1], v[2]);
  const int perms[6][3] = {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}};
  for (const auto& p : perms) CHECK(coverage(v[p[0]], v[p[1]], v[p[2]]) == ref);
  CHECK(std::count(ref.begin(), ref.end(), 1) > 100);
}

TEST_CASE("a sample is covered when its centre is inside, on an edge only for top-left edges",
          "[raster]") {
  // The square [10.5, 20.5]^2 as two triangles: corners at integer + 0.5, so every edge,
  // the diagonal included, runs through pixel centres.
  const double x0 = 10.5, x1 = 20.5, y0 = 10.5, y1 = 20.5;
  const auto t1 = coverage(at_sample(x0, y0), at_sample(x1, y0), at_sample(x1, y1));
  const auto t2 = coverage(at_sample(x0, y0), at_sample(x1, y1), at_sample(x0, y1));
  int total = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const std::size_t i = std::size_t(y) * W + x;
      INFO("pixel " << x << ", " << y);
      CHECK(t1[i] + t2[i] <= 1);
      // Top and left edges are in, bottom and right out: exactly columns/rows 10..19.
      const bool in = x >= 10 && x <= 19 && y >= 10 && y <= 19;
      CHECK((t1[i] + t2[i] == 1) == in);
      total += t1[i] + t2[i];
    }
  CHECK(total == 100);  // the square's area in pixels
}

TEST_CASE("a fan of triangles at non-integer positions covers every pixel exactly once",
          "[raster][fan]") {
  // 11 spokes at irregular angles and radii around a non-integer centre.
  const double cx = 31.37, cy = 30.81;
  const double angles[] = {0.0, 0.41, 1.02, 1.5, 2.2, 2.71, 3.3, 3.9, 4.6, 5.1, 5.7};
  const double radii[] = {20.3, 17.9, 25.1, 12.6, 22.2, 19.7, 15.3, 24.4, 18.8, 21.6, 14.1};
  std::vector<std::array<double, 2>> outer;
  for (int i = 0; i < 11; ++i)
    outer.push_back({cx + radii[i] * std::cos(angles[i]), cy + radii[i] * std::sin(angles[i])});
  const FanResult r = check_fan(cx, cy, outer);
  CHECK(r.inside > 800);
}

TEST_CASE("a fan with edges exactly through pixel centres covers every pixel exactly once",
          "[raster][fan]") {
  // Centre and outer vertices on pixel centres (integer + 0.5): spokes and outline edges are
  // horizontal, vertical, diagonal and steep lines through many pixel centres, and the shared
  // centre vertex is itself a pixel centre. Both fan directions.
  const double cx = 32.5, cy = 32.5;
  const int offsets[][2] = {{12, 0}, {9, 9}, {3, 13}, {0, 12}, {-7, 7}, {-12, 0},
                            {-11, -4}, {-8, -8}, {0, -12}, {5, -10}, {9, -9}, {13, -2}};
  for (bool reversed : {false, true}) {
    std::vector<std::array<double, 2>> outer;
    for (const auto& o : offsets) outer.push_back({cx + o[0], cy + o[1]});
    if (reversed) std::reverse(outer.begin(), outer.end());
    const FanResult r = check_fan(cx, cy, outer);
    CHECK(r.shared_edge > 60);  // the top-left rule decided these
    CHECK(r.outline > 10);
    CHECK(r.inside > 200);
  }
}

TEST_CASE("a fan of small (narrow) triangles covers every pixel exactly once", "[raster][fan]") {
  // Triangles under 8 columns wide take the rasterizer's per-sample path.
  std::vector<std::array<double, 2>> outer;
  for (int i = 0; i < 9; ++i) {
    const double a = 2 * 3.14159265358979 * (i + 0.3 * (i % 2)) / 9, r = 3.7 + 0.6 * (i % 3);
    outer.push_back({20.37 + r * std::cos(a), 22.81 + r * std::sin(a)});
  }
  CHECK(check_fan(20.37, 22.81, outer).inside > 20);
  const int offsets[][2] = {{3, 0}, {2, 2}, {0, 3}, {-1, 2}, {-3, 0}, {-2, -3}, {0, -3}, {3, -3}};
  std::vector<std::array<double, 2>> centred;
  for (const auto& o : offsets) centred.push_back({40.5 + o[0], 40.5 + o[1]});
  const FanResult r = check_fan(40.5, 40.5, centred);
  CHECK(r.shared_edge > 10);
}

TEST_CASE("random triangles cover exactly the pixel centres the top-left rule gives them",
          "[raster]") {
  std::mt19937 rng(2024);
  // Vertices on the 1/256 grid, often on pixel centres or half-way between them.
  std::uniform_int_distribution<int> coord(-4 * kSubpixel, (W + 4) * kSubpixel), pick(0, 2),
      size(1, 40);
  auto snap_to = [&](int v) {
    switch (pick(rng)) {
      case 0: return (v / kSubpixel) * kSubpixel + kSubpixel / 2;  // a pixel centre
      case 1: return (v / (kSubpixel / 2)) * (kSubpixel / 2);      // centres and corners
      default: return v;
    }
  };
  int narrow = 0, wide = 0;
  for (int iter = 0; iter < 1500; ++iter) {
    Fx v[3];
    v[0] = {snap_to(coord(rng)), snap_to(coord(rng))};
    const int extent = size(rng) * kSubpixel;
    std::uniform_int_distribution<int> d(-extent, extent);
    for (int k = 1; k < 3; ++k) v[k] = {snap_to(int(v[0].x) + d(rng)), snap_to(int(v[0].y) + d(rng))};
    glm::vec4 clip[3];
    for (int k = 0; k < 3; ++k) clip[k] = at_sample(double(v[k].x) / kSubpixel, double(v[k].y) / kSubpixel);
    const auto mask = coverage(clip[0], clip[1], clip[2]);
    int mismatches = 0, covered = 0;
    std::int64_t cmin = W, cmax = -1;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const Fx q{std::int64_t(x) * kSubpixel + kSubpixel / 2, std::int64_t(y) * kSubpixel + kSubpixel / 2};
        const bool want = covers_top_left(q, v[0], v[1], v[2]);
        const bool got = mask[std::size_t(y) * W + x] != 0;
        mismatches += want != got;
        covered += got;
        if (got) { cmin = std::min<std::int64_t>(cmin, x); cmax = std::max<std::int64_t>(cmax, x); }
      }
    INFO("iteration " << iter << ": (" << v[0].x << ", " << v[0].y << ") (" << v[1].x << ", " << v[1].y
                      << ") (" << v[2].x << ", " << v[2].y << ")");
    REQUIRE(mismatches == 0);
    if (covered) (cmax - cmin < 8 ? narrow : wide)++;
  }
  CHECK(narrow > 100);
  CHECK(wide > 100);
}

TEST_CASE("project_vertex and the ScreenVertex setup match the clip-space setup", "[raster]") {
  const glm::vec4 a{-0.3f, 0.2f, 0.25f, 1.5f}, b{0.9f, -0.4f, 0.5f, 2.0f}, c{0.1f, 0.8f, 0.3f, 0.8f};
  ScreenTriangle s1, s2;
  REQUIRE(setup_triangle(a, b, c, W, H, CullMode::none, 3, s1));
  REQUIRE(setup_triangle(project_vertex(a, W, H), project_vertex(b, W, H), project_vertex(c, W, H), H,
                         CullMode::none, 3, s2));
  CHECK(std::memcmp(&s1, &s2, sizeof(ScreenTriangle)) == 0);
  const ScreenVertex p = project_vertex(a, W, H);
  CHECK(p.x == std::lround((-0.3 / 1.5 * 0.5 + 0.5) * W * kSubpixel));
  CHECK(p.y == std::lround((0.5 - 0.2 / 1.5 * 0.5) * H * kSubpixel));
  CHECK(p.z == Approx(0.25 / 1.5));
}

TEST_CASE("two triangles sharing a diagonal edge through pixel centres never double-draw",
          "[raster][fan]") {
  // Several quads split along diagonals of varying slope, all edges on pixel centres.
  for (int dx = 1; dx <= 6; ++dx) {
    const double ax = 8.5, ay = 8.5, bx = 8.5 + 6 * dx, by = 50.5;
    const auto t1 = coverage(at_sample(ax, ay), at_sample(bx, ay), at_sample(bx, by));
    const auto t2 = coverage(at_sample(ax, ay), at_sample(bx, by), at_sample(ax, by));
    int sum = 0;
    for (std::size_t i = 0; i < t1.size(); ++i) {
      CHECK(t1[i] + t2[i] <= 1);
      sum += t1[i] + t2[i];
    }
    CHECK(sum == (6 * dx) * 42);  // the rectangle's area, by the same top-left argument
  }
}

TEST_CASE("the depth plane interpolates NDC depth affinely across the screen", "[raster]") {
  const double sx[3] = {4.3, 58.1, 20.7}, sy[3] = {6.2, 17.9, 57.4};
  const float z[3] = {0.2f, 0.5f, 0.8f};
  Buffer buf;
  ScreenTriangle st;
  REQUIRE(setup_triangle(at_sample(sx[0], sy[0], z[0]), at_sample(sx[1], sy[1], z[1]),
                         at_sample(sx[2], sy[2], z[2]), W, H, CullMode::none, 5, st));
  rasterize(st, buf.band());
  int checked = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const VisKey k = buf.at(x, y);
      if (k == kEmptyKey) continue;
      // Barycentrics of the pixel centre in screen space.
      const double px = x + 0.5, py = y + 0.5;
      const double det = (sx[1] - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (sy[1] - sy[0]);
      const double l1 = ((px - sx[0]) * (sy[2] - sy[0]) - (sx[2] - sx[0]) * (py - sy[0])) / det;
      const double l2 = ((sx[1] - sx[0]) * (py - sy[0]) - (px - sx[0]) * (sy[1] - sy[0])) / det;
      const double want = z[0] + l1 * (z[1] - z[0]) + l2 * (z[2] - z[0]);
      CHECK(key_depth(k) == Approx(want).margin(1e-4));
      CHECK(key_prim(k) == 5u);
      ++checked;
    }
  CHECK(checked > 500);
}

TEST_CASE("the nearer triangle wins whatever the drawing order, ties go to the lower prim",
          "[raster]") {
  const glm::vec4 a = at_sample(2, 2, 0.3f), b = at_sample(60, 5, 0.3f), c = at_sample(10, 60, 0.3f);
  const glm::vec4 d = at_sample(62, 62, 0.6f), e = at_sample(3, 40, 0.6f), f = at_sample(50, 1, 0.6f);
  auto draw = [&](bool near_first, float far_z, std::uint32_t near_prim, std::uint32_t far_prim) {
    Buffer buf;
    ScreenTriangle tn, tf;
    REQUIRE(setup_triangle(a, b, c, W, H, CullMode::none, near_prim, tn));
    glm::vec4 dd = d, ee = e, ff = f;
    dd.z = ee.z = ff.z = far_z;
    REQUIRE(setup_triangle(dd, ee, ff, W, H, CullMode::none, far_prim, tf));
    if (near_first) { rasterize(tn, buf.band()); rasterize(tf, buf.band()); }
    else { rasterize(tf, buf.band()); rasterize(tn, buf.band()); }
    return buf.keys;
  };
  const auto k1 = draw(true, 0.6f, 1, 2), k2 = draw(false, 0.6f, 1, 2);
  CHECK(k1 == k2);
  std::size_t near = 0, far = 0;
  for (auto k : k1) {
    if (k == kEmptyKey) continue;
    (key_prim(k) == 1 ? near : far)++;
  }
  CHECK(near > 500);
  CHECK(far > 100);
  // Equal depth: the lower primitive id takes every shared sample, in either order.
  const auto t1 = draw(true, 0.3f, 8, 3), t2 = draw(false, 0.3f, 8, 3);
  CHECK(t1 == t2);
  const auto only_near = coverage(a, b, c), only_far = coverage(d, e, f);
  for (std::size_t i = 0; i < t1.size(); ++i)
    if (only_near[i] && only_far[i]) CHECK(key_prim(t1[i]) == 3u);
}

TEST_CASE("rasterizing band by band gives the same keys as the whole target", "[raster]") {
  const glm::vec4 a = at_sample(1.3, 0.2, 0.1f), b = at_sample(63.2, 20.6, 0.9f),
                  c = at_sample(17.8, 63.9, 0.4f);
  ScreenTriangle st;
  REQUIRE(setup_triangle(a, b, c, W, H, CullMode::none, 1, st));
  Buffer whole;
  rasterize(st, whole.band());
  std::vector<VisKey> banded;
  const int cuts[] = {0, 13, 16, 40, 41, 64};
  for (int i = 0; i + 1 < 6; ++i) {
    std::vector<VisKey> keys(std::size_t(cuts[i + 1] - cuts[i]) * W, kEmptyKey);
    rasterize(st, VisBand{keys.data(), W, cuts[i], cuts[i + 1]});
    banded.insert(banded.end(), keys.begin(), keys.end());
  }
  CHECK(banded == whole.keys);
}

TEST_CASE("triangles partly off screen are cut at the target's edges", "[raster]") {
  // Far outside the target on every side: every sample is covered, nothing is written out of
  // bounds (a band smaller than the triangle's rows).
  const glm::vec4 a{-30, -30, 0.5f, 1}, b{30, -30, 0.5f, 1}, c{0, 30, 0.5f, 1};
  ScreenTriangle st;
  REQUIRE(setup_triangle(a, b, c, W, H, CullMode::none, 0, st));
  std::vector<VisKey> keys(std::size_t(8 + 2) * W, kEmptyKey);  // a guard row either side
  rasterize(st, VisBand{keys.data() + W, W, 20, 28});
  for (int x = 0; x < W; ++x) {
    CHECK(keys[x] == kEmptyKey);
    CHECK(keys[std::size_t(9) * W + x] == kEmptyKey);
    for (int r = 1; r <= 8; ++r) CHECK(keys[std::size_t(r) * W + x] != kEmptyKey);
  }
}
