// Height grids to meshes: closed solids with exact volumes, smooth normals, open surfaces.
#include "r3d/modeling/height_solid.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace r3d;

namespace {

// z = 2 + 0.5 x - 0.25 y sampled on C x R points over [0, 4] x [0, 3] (row 0 at y = 3).
HeightGrid plane(int C, int R) {
  HeightGrid g;
  g.columns = C;
  g.rows = R;
  for (int i = 0; i < R; ++i)
    for (int j = 0; j < C; ++j) {
      const double x = 4.0 * j / (C - 1), y = 3.0 - 3.0 * i / (R - 1);
      g.z.push_back(2 + 0.5 * x - 0.25 * y);
    }
  return g;
}

}  // namespace

TEST_CASE("Height solid: a closed, outward solid with the exact volume of a plane", "[modeling][terrain]") {
  const HeightGrid g = plane(9, 7);
  HeightSolidOptions o;
  o.x0 = 0, o.x1 = 4, o.y0 = 0, o.y1 = 3, o.bottom = 0;
  const Mesh m = height_solid(g, o);
  const MeshTopology t = analyze_topology(r3d::welded(m));
  CHECK(t.closed);
  CHECK(t.boundary_edges == 0);
  // Mean height over the rectangle: 2 + 0.5 * 2 - 0.25 * 1.5 = 2.625; area 12.
  CHECK(r3d::test::signed_volume(m) == Approx(12 * 2.625).epsilon(1e-12));
  // Surface: 2 (C-1)(R-1); walls: 2 per boundary segment; bottom: one per boundary segment.
  const std::size_t ring = 2 * (8 + 6);
  CHECK(m.triangle_count() == 2 * 8 * 6 + 2 * ring + ring);
  const Bounds b = m.bounds();
  CHECK(b.min == vec3(0, 0, 0));
  CHECK(b.max.x == 4);
  CHECK(b.max.y == 3);
  CHECK(b.max.z == Approx(4.0));  // at (4, 0)
  // Surface normals are the plane's, everywhere (central and one-sided differences agree).
  REQUIRE(m.has_normals());
  const vec3 n = glm::normalize(vec3(-0.5, 0.25, 1));
  std::size_t surface = 0;
  for (std::size_t v = 0; v < g.z.size(); ++v) {
    CHECK(glm::distance(m.normals[v], n) < 1e-12);
    ++surface;
  }
  CHECK(surface == 63);
}

TEST_CASE("Height solid: open surfaces leave cells without data out", "[modeling][terrain]") {
  HeightGrid g = plane(4, 4);
  HeightSolidOptions o;
  o.closed = false;
  CHECK(height_solid(g, o).triangle_count() == 2 * 3 * 3);
  g.z[5] = std::numeric_limits<double>::quiet_NaN();  // row 1, column 1: four cells touch it
  const Mesh m = height_solid(g, o);
  CHECK(m.triangle_count() == 2 * (9 - 4));
  CHECK(m.vertex_count() == 12);  // points of no remaining cell (and the one without data) are no vertices
  for (const auto& p : m.positions) CHECK(std::isfinite(p.z));
}

TEST_CASE("Height solid: each cell is split along its flatter diagonal", "[modeling][terrain]") {
  // One cell with corners 0 (a, NW), 0 (b, NE), 0 (d, SW), 1 (c, SE): a-c differs by 1, b-d by
  // 0, so the split is b-d and no triangle holds both a and c.
  HeightGrid g;
  g.columns = g.rows = 2;
  g.z = {0, 0, 0, 1};
  HeightSolidOptions o;
  o.closed = false;
  const Mesh m = height_solid(g, o);
  REQUIRE(m.triangle_count() == 2);
  for (const auto& t : m.triangles) {
    int high = 0, low_nw = 0;
    for (int k = 0; k < 3; ++k) {
      const vec3 p = m.positions[t[k]];
      high += p.z == 1;
      low_nw += p.x == 0 && p.y == 1;
    }
    CHECK(high + low_nw <= 1);
  }
}
