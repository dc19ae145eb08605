// Homogeneous clipping against the near, far and guard-band side planes.
#include "r3d/raster/clip.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>

using namespace r3d;

namespace {

constexpr unsigned kNear = 1, kFar = 2, kLeft = 4, kRight = 8, kBottom = 16, kTop = 32, kAll = 63;

// How far p is inside each plane (negative: outside), in units of w.
bool inside_all(const glm::vec4& p, float guard, float eps) {
  return p.z >= -eps && p.z <= p.w + eps && std::abs(p.x) <= guard * p.w + eps &&
         std::abs(p.y) <= guard * p.w + eps;
}

// Twice the signed area of a polygon's projection onto (x, y) after the divide by w.
double ndc_area(const glm::vec4* v, int n) {
  double a = 0;
  for (int i = 0; i < n; ++i) {
    const glm::vec4 &p = v[i], &q = v[(i + 1) % n];
    a += double(p.x / p.w) * (q.y / q.w) - double(q.x / q.w) * (p.y / p.w);
  }
  return a;
}

}  // namespace

TEST_CASE("outcode sets one bit per plane the point is outside of", "[clip]") {
  CHECK(outcode({0, 0, 0.5f, 1}, 1) == 0u);
  CHECK(outcode({0, 0, -0.1f, 1}, 1) == kNear);
  CHECK(outcode({0, 0, 1.1f, 1}, 1) == kFar);
  CHECK(outcode({-1.5f, 0, 0.5f, 1}, 1) == kLeft);
  CHECK(outcode({1.5f, 0, 0.5f, 1}, 1) == kRight);
  CHECK(outcode({0, -1.5f, 0.5f, 1}, 1) == kBottom);
  CHECK(outcode({0, 1.5f, 0.5f, 1}, 1) == kTop);
  CHECK(outcode({2, 2, -1, 1}, 1) == (kNear | kRight | kTop));
  // The guard band widens the sides only.
  CHECK(outcode({1.5f, -1.5f, 0.5f, 1}, 2) == 0u);
  CHECK(outcode({2.5f, 0, 0.5f, 1}, 2) == kRight);
  CHECK(outcode({0, 0, 1.5f, 1}, 2) == kFar);
  // Points on a plane are inside it.
  CHECK(outcode({1, -1, 0, 1}, 1) == 0u);
  CHECK(outcode({0, 0, 1, 1}, 1) == 0u);
  // Homogeneous: scaling by w > 0 changes nothing.
  CHECK(outcode({3, 0, 0.5f * 4, 4}, 1) == 0u);
}

TEST_CASE("clip_triangle leaves a triangle inside the planes unchanged", "[clip]") {
  const glm::vec4 a{-0.5f, -0.5f, 0.2f, 1}, b{0.5f, -0.5f, 0.4f, 1}, c{0, 0.5f, 0.6f, 1};
  glm::vec4 out[kMaxClipVertices];
  REQUIRE(clip_triangle(a, b, c, kAll, 1, out) == 3);
  CHECK(out[0] == a);
  CHECK(out[1] == b);
  CHECK(out[2] == c);
  REQUIRE(clip_triangle(a, b, c, 0, 1, out) == 3);
}

TEST_CASE("clipping one vertex behind the near plane gives a quad on the plane", "[clip]") {
  // c is behind the near plane (z < 0); edges b-c and c-a cross it at their midpoints.
  const glm::vec4 a{-0.5f, 0, 0.5f, 1}, b{0.5f, 0, 0.5f, 1}, c{0, 0.8f, -0.5f, 1};
  glm::vec4 out[kMaxClipVertices];
  const int n = clip_triangle(a, b, c, kNear, 1, out);
  REQUIRE(n == 4);
  int on_plane = 0;
  for (int i = 0; i < n; ++i) {
    CHECK(out[i].z >= 0.0f);
    on_plane += out[i].z == 0.0f;
  }
  CHECK(on_plane == 2);
  // The crossing points are the midpoints (t = 0.5 along b-c and c-a).
  const glm::vec4 m_bc = (b + c) * 0.5f, m_ca = (c + a) * 0.5f;
  auto has = [&](const glm::vec4& p) {
    for (int i = 0; i < n; ++i)
      if (glm::length(out[i] - p) < 1e-6f) return true;
    return false;
  };
  CHECK(has(a));
  CHECK(has(b));
  CHECK(has(m_bc));
  CHECK(has(m_ca));
}

TEST_CASE("clipping two vertices behind the near plane gives a smaller triangle", "[clip]") {
  const glm::vec4 a{0, 0, 0.75f, 1}, b{1, 0, -0.25f, 1}, c{0, 1, -0.25f, 1};
  glm::vec4 out[kMaxClipVertices];
  const int n = clip_triangle(a, b, c, kNear, 1, out);
  REQUIRE(n == 3);
  // Crossings at t = 0.75 from a towards b and towards c.
  CHECK(out[0] == a);
  CHECK(out[1].x == Approx(0.75f));
  CHECK(out[1].z == Approx(0.0f).margin(1e-7));
  CHECK(out[2].y == Approx(0.75f));
  CHECK(out[2].z == Approx(0.0f).margin(1e-7));
}

TEST_CASE("a triangle wholly outside a plane is clipped away", "[clip]") {
  glm::vec4 out[kMaxClipVertices];
  CHECK(clip_triangle({0, 0, -1, 1}, {1, 0, -2, 1}, {0, 1, -0.5f, 1}, kNear, 1, out) == 0);
  CHECK(clip_triangle({2, 0, 0.5f, 1}, {3, 0, 0.5f, 1}, {2, 1, 0.5f, 1}, kRight, 1, out) == 0);
}

TEST_CASE("vertices lying on a clip plane count as inside", "[clip]") {
  glm::vec4 out[kMaxClipVertices];
  // One vertex on the near plane, the others inside: unchanged.
  const glm::vec4 a{0, 0, 0, 1}, b{1, 0, 0.5f, 1}, c{0, 1, 0.5f, 1};
  REQUIRE(clip_triangle(a, b, c, kNear, 1, out) == 3);
  CHECK(out[0] == a);
  // An edge on the near plane, the third vertex inside: unchanged.
  const glm::vec4 d{1, 0, 0, 1};
  REQUIRE(clip_triangle(a, d, c, kNear, 1, out) == 3);
  CHECK(out[1] == d);
  // An edge on the plane and the third vertex outside: nothing with area is left.
  const glm::vec4 e{0, 1, -0.5f, 1};
  const int n = clip_triangle(a, d, e, kNear, 1, out);
  for (int i = 0; i < n; ++i) CHECK(out[i].z == 0.0f);
  CHECK(ndc_area(out, n) == Approx(0.0).margin(1e-12));
  // Touching the plane in a single vertex from outside: no area either.
  const int m = clip_triangle(a, {1, 0, -0.5f, 1}, e, kNear, 1, out);
  for (int i = 0; i < m; ++i) CHECK(out[i] == a);
  CHECK(ndc_area(out, m) == Approx(0.0).margin(1e-12));
}

TEST_CASE("an edge shared by two triangles is cut at exactly the same point", "[clip]") {
  // Edge p-q crosses the near plane and the right plane; the two triangles traverse it in
  // opposite directions.
  const glm::vec4 p{0.3f, 0.1f, 0.7f, 1.1f}, q{3.7f, -0.4f, -0.9f, 0.6f};
  const glm::vec4 r{-0.5f, 0.9f, 0.4f, 1.0f}, s{0.2f, -0.9f, 0.6f, 1.3f};
  glm::vec4 o1[kMaxClipVertices], o2[kMaxClipVertices];
  const int n1 = clip_triangle(p, q, r, kNear | kRight, 1, o1);
  const int n2 = clip_triangle(q, p, s, kNear | kRight, 1, o2);
  REQUIRE(n1 >= 3);
  REQUIRE(n2 >= 3);
  // Vertices of each output that lie on the line p-q (not p itself).
  auto on_pq = [&](const glm::vec4& v) {
    const glm::vec4 d = q - p, e = v - p;
    const float t = glm::dot(e, d) / glm::dot(d, d);
    return t > 1e-4f && glm::length(e - d * t) < 1e-5f;
  };
  int matched = 0;
  for (int i = 0; i < n1; ++i) {
    if (!on_pq(o1[i])) continue;
    bool same = false;
    for (int j = 0; j < n2; ++j) same = same || std::memcmp(&o1[i], &o2[j], sizeof(glm::vec4)) == 0;
    CHECK(same);
    ++matched;
  }
  CHECK(matched >= 1);
}

TEST_CASE("clipped polygons stay inside every plane and within kMaxClipVertices", "[clip]") {
  std::mt19937 rng(12345);
  std::uniform_real_distribution<float> u(-4.0f, 4.0f), uw(-0.5f, 3.0f);
  int clipped = 0, max_n = 0;
  for (int iter = 0; iter < 20000; ++iter) {
    glm::vec4 v[3];
    for (auto& p : v) p = {u(rng), u(rng), u(rng), uw(rng)};
    const float guard = (iter % 2) ? 1.0f : 1.5f;
    const unsigned planes = outcode(v[0], guard) | outcode(v[1], guard) | outcode(v[2], guard);
    glm::vec4 out[kMaxClipVertices];
    const int n = clip_triangle(v[0], v[1], v[2], planes, guard, out);
    REQUIRE(n >= 0);
    REQUIRE(n <= kMaxClipVertices);
    max_n = std::max(max_n, n);
    if (n > 0) ++clipped;
    for (int i = 0; i < n; ++i) {
      INFO("iteration " << iter << " vertex " << i);
      CHECK(out[i].w > 0.0f);
      CHECK(inside_all(out[i], guard, 1e-4f * std::max(1.0f, std::abs(out[i].w))));
    }
  }
  CHECK(clipped > 1000);
  CHECK(max_n >= 6);
}
