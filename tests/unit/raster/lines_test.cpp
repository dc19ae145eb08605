// Wireframe line segments: near/far clipping and capsule coverage.
#include "r3d/raster/lines.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

using namespace r3d;

namespace {

constexpr int kImageW = 48, kImageH = 40;

// Distance from (px, py) to the segment (x0, y0)-(x1, y1), in double precision.
double segment_distance(double px, double py, double x0, double y0, double x1, double y1) {
  const double dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((px - x0) * dx + (py - y0) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
}

// Checks the mask of one segment against the analytic distance of every sample centre.
void check_capsule(const ScreenSegment& s, float hw) {
  std::vector<std::uint16_t> mask(std::size_t(kImageW) * kImageH, 0);
  rasterize_segment(s, hw, mask.data(), kImageW, 0, kImageH);
  int marked = 0;
  for (int y = 0; y < kImageH; ++y)
    for (int x = 0; x < kImageW; ++x) {
      const double d = segment_distance(x + 0.5, y + 0.5, s.x0, s.y0, s.x1, s.y1);
      const std::uint16_t m = mask[std::size_t(y) * kImageW + x];
      INFO("sample " << x << ", " << y << " at distance " << d);
      if (d < hw - 1e-3) CHECK(m == s.tag);
      if (d > hw + 1e-3) CHECK(m == 0);
      marked += m != 0;
    }
  CHECK(marked > 0);
}

}  // namespace

TEST_CASE("rasterize_segment marks the samples within the half width (a capsule)", "[lines]") {
  check_capsule({3.2f, 4.7f, 41.9f, 33.1f, 7}, 0.5f);   // diagonal
  check_capsule({5.0f, 20.5f, 40.0f, 20.5f, 1}, 1.0f);  // horizontal through sample centres
  check_capsule({24.5f, 2.0f, 24.5f, 37.0f, 2}, 1.5f);  // vertical
  check_capsule({30.3f, 10.1f, 12.8f, 31.6f, 3}, 2.25f);
  check_capsule({20.0f, 20.0f, 20.0f, 20.0f, 4}, 3.0f);  // a point: a disc
  // Partly and wholly outside the target: clamped, never written out of bounds.
  check_capsule({-30.0f, -10.0f, 80.0f, 50.0f, 5}, 1.0f);
}

TEST_CASE("rasterize_segment is exact for segments that end far off the target", "[lines]") {
  // A segment cut at the near plane close to the eye can end millions of samples away.
  for (double far : {1e5, 1e7, 1e8, 3e9}) {
    INFO("far end " << far << " samples away");
    const float fx = float(10.3 + 0.8 * far), fy = float(20.7 + 0.6 * far);
    check_capsule({fx, fy, 10.3f, 20.7f, 1}, 1.0f);  // the far end first
    check_capsule({10.3f, 20.7f, fx, fy, 2}, 1.0f);  // and second
    check_capsule({float(-0.6 * far), 17.2f, float(0.9 * far), 33.9f, 3}, 0.5f);  // both ends far
  }
}

TEST_CASE("rasterize_segment writes only the rows of its band", "[lines]") {
  const ScreenSegment s{2.0f, 1.0f, 45.0f, 38.0f, 9};
  std::vector<std::uint16_t> whole(std::size_t(kImageW) * kImageH, 0), banded;
  rasterize_segment(s, 1.0f, whole.data(), kImageW, 0, kImageH);
  for (int y0 = 0; y0 < kImageH; y0 += 16) {
    const int y1 = std::min(kImageH, y0 + 16);
    std::vector<std::uint16_t> band(std::size_t(y1 - y0 + 2) * kImageW, 0);  // a guard row each side
    rasterize_segment(s, 1.0f, band.data() + kImageW, kImageW, y0, y1);
    for (int x = 0; x < kImageW; ++x) {
      CHECK(band[x] == 0);
      CHECK(band[std::size_t(y1 - y0 + 1) * kImageW + x] == 0);
    }
    banded.insert(banded.end(), band.begin() + kImageW, band.end() - kImageW);
  }
  CHECK(banded == whole);
}

TEST_CASE("setup_segment projects and clips at the near and far planes", "[lines]") {
  ScreenSegment s;
  // Inside: NDC (-0.5, 0.5) -> samples (12, 10); (0.5, -0.5) -> (36, 30).
  REQUIRE(setup_segment({-1, 1, 1, 2}, {0.5f, -0.5f, 0.5f, 1}, kImageW, kImageH, 3, s));
  CHECK(s.x0 == Approx(12));
  CHECK(s.y0 == Approx(10));
  CHECK(s.x1 == Approx(36));
  CHECK(s.y1 == Approx(30));
  CHECK(s.tag == 3);
  // One end behind the near plane: cut where z = 0, halfway here.
  REQUIRE(setup_segment({0, 0, 0.5f, 1}, {1, 0, -0.5f, 1}, kImageW, kImageH, 1, s));
  CHECK(s.x0 == Approx(24));
  CHECK(s.x1 == Approx((0.5 * 0.5 + 0.5) * kImageW));
  // One end beyond the far plane (z > w): cut where z = w.
  REQUIRE(setup_segment({0, 0, 0.5f, 1}, {1, 0, 1.5f, 1}, kImageW, kImageH, 1, s));
  CHECK(s.x1 == Approx((0.5 * 0.5 + 0.5) * kImageW));
  // Wholly behind or beyond: nothing.
  CHECK_FALSE(setup_segment({0, 0, -1, 1}, {1, 0, -0.5f, 1}, kImageW, kImageH, 1, s));
  CHECK_FALSE(setup_segment({0, 0, 2, 1}, {1, 0, 3, 1}, kImageW, kImageH, 1, s));
}
