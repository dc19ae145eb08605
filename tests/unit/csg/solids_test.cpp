// Convex hulls, the convexity test and Minkowski sums, against answers known by hand.
#include "r3d/csg/solids.h"
#include "r3d/modeling/primitives.h"

#include <catch2/catch.hpp>

#include <algorithm>

#include "test_meshes.h"

using namespace r3d;
using r3d::test::signed_volume;

namespace {

Mesh box_mesh(vec3 lo, vec3 hi) {
  Mesh m = make_cube(hi - lo, false);
  for (auto& p : m.positions) p += lo;
  return m;
}

Mesh l_shape() {  // two boxes sharing a face: 10x2x2 plus 2x6x2 = 64
  Mesh m;
  m.positions = {{0, 0, 0}, {10, 0, 0}, {10, 2, 0}, {2, 2, 0}, {2, 8, 0}, {0, 8, 0},
                 {0, 0, 2}, {10, 0, 2}, {10, 2, 2}, {2, 2, 2}, {2, 8, 2}, {0, 8, 2}};
  // Bottom and top as fans from the inner corner, walls as quads (two triangles each).
  auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    m.triangles.push_back({a, b, c});
    m.triangles.push_back({a, c, d});
  };
  quad(3, 2, 1, 0);  // bottom, facing -z
  quad(3, 0, 5, 4);
  quad(9, 6, 7, 8);  // top, facing +z
  quad(9, 10, 11, 6);
  for (std::uint32_t i = 0; i < 6; ++i) quad(i, (i + 1) % 6, (i + 1) % 6 + 6, i + 6);
  return m;
}

}  // namespace

TEST_CASE("solids: the convex hull of points is closed, outward and exact", "[csg][solids]") {
  std::vector<vec3> pts;
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 2 : 0, i & 2 ? 3 : 0, i & 4 ? 4 : 0);
  pts.emplace_back(1, 1, 1);  // inside: not a hull vertex
  pts.emplace_back(1, 1.5, 6);  // a roof point: adds a pyramid of volume 2*3*2/3 = 4
  const Mesh h = csg::convex_hull(pts);
  CHECK(h.positions.size() == 9);
  CHECK(signed_volume(h) == Approx(24 + 4).epsilon(1e-12));
  CHECK(csg::is_convex(h));
  // Fewer than four points, or all in a plane: no volume, no mesh.
  CHECK(csg::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}).triangles.empty());
  CHECK(csg::convex_hull({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {2, 3, 0}}).triangles.empty());
}

TEST_CASE("solids: the hull of the same points is the same mesh, whatever their order", "[csg][solids]") {
  // Two spheres apart: the band between them is parallelograms (four coplanar points each),
  // which CGAL splits into triangles differently as its path changes. Points on the cube's
  // edges and faces are not extreme and must not become vertices.
  std::vector<vec3> pts;
  Resolution res;
  res.fn = 16;
  for (const vec3 centre : {vec3(0, 0, 0), vec3(10, 4, 3)})
    for (const vec3& p : make_sphere(2, res).positions) pts.push_back(p + centre);
  for (int i = 0; i <= 4; ++i) pts.emplace_back(-3 + i * 0.5, -3, -3);  // on an edge of a box
  for (int i = 0; i < 8; ++i) pts.emplace_back(i & 1 ? 1 : -3, i & 2 ? 1 : -3, i & 4 ? 1 : -3);
  pts.emplace_back(-1, -1, -3);  // in a face of that box
  const Mesh first = csg::convex_hull(pts);
  CHECK(csg::is_convex(first));
  for (const auto& p : first.positions) CHECK(!(p.y == -3 && p.z == -3 && p.x > -3 && p.x < 1));
  CHECK(std::find(first.positions.begin(), first.positions.end(), vec3(-1, -1, -3)) == first.positions.end());
  std::uint64_t state = 12345;  // a fixed shuffle (std::shuffle's order is the library's)
  for (int round = 0; round < 5; ++round) {
    for (std::size_t i = pts.size() - 1; i > 0; --i) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      std::swap(pts[i], pts[(state >> 33) % (i + 1)]);
    }
    const Mesh again = csg::convex_hull(pts);
    CHECK(again.positions == first.positions);
    REQUIRE(again.triangles.size() == first.triangles.size());
    for (std::size_t i = 0; i < first.triangles.size(); ++i) CHECK(again.triangles[i] == first.triangles[i]);
  }
}

TEST_CASE("solids: 2D convex hull", "[csg][solids]") {
  const Outline2d o = csg::convex_hull_2d({{0, 0}, {4, 0}, {4, 3}, {0, 3}, {2, 1}, {2, 5}});
  CHECK(o.size() == 5);
  CHECK(signed_area(o) == Approx(12 + 4));  // counter-clockwise: positive
  CHECK(csg::convex_hull_2d({{0, 0}, {1, 1}, {2, 2}}).empty());
}

TEST_CASE("solids: convexity test", "[csg][solids]") {
  CHECK(csg::is_convex(make_cube(vec3(1, 2, 3), true)));
  CHECK(csg::is_convex(make_sphere(2, {12, 0, 0})));
  CHECK_FALSE(csg::is_convex(l_shape()));
  Mesh two = box_mesh(vec3(0), vec3(1));
  two.append(box_mesh(vec3(3), vec3(4)));
  CHECK_FALSE(csg::is_convex(two));  // two pieces
  Mesh inside_out = make_cube(vec3(1), false);
  for (auto& t : inside_out.triangles) std::swap(t.y, t.z);
  CHECK_FALSE(csg::is_convex(inside_out));
}

TEST_CASE("solids: Minkowski sums of convex and non-convex solids", "[csg][solids]") {
  SourceLoc loc{"test.scad", 1, 1};
  // Box + box: a box with the sizes added.
  Mesh s = csg::minkowski({box_mesh(vec3(0), vec3(2, 3, 4)), box_mesh(vec3(-1), vec3(1))}, loc, "minkowski");
  CHECK(signed_volume(s) == Approx(4 * 5 * 6).epsilon(1e-12));
  CHECK(s.bounds().min == vec3(-1));
  // The L (non-convex, Nef path) with a 2x2x2 cube centred at the origin: each arm grows by
  // one on every side; by hand: 12x4x4 + 4x6x4 (the second arm beyond the first) = 192 + 96.
  Mesh l = csg::minkowski({l_shape(), box_mesh(vec3(-1), vec3(1))}, loc, "minkowski");
  CHECK(signed_volume(l) == Approx(12 * 4 * 4 + 4 * 6 * 4).epsilon(1e-12));
  // Non-convex on either side gives the same solid.
  Mesh r = csg::minkowski({box_mesh(vec3(-1), vec3(1)), l_shape()}, loc, "minkowski");
  CHECK(signed_volume(r) == Approx(signed_volume(l)).epsilon(1e-12));
  // An open operand is refused, naming the operation.
  Mesh open = box_mesh(vec3(0), vec3(1));
  open.triangles.pop_back();
  try {
    csg::minkowski({l_shape(), open}, loc, "minkowski");
    FAIL("no error");
  } catch (const GeometryError& e) {
    CHECK(std::string(e.what()).find("minkowski operand 2") != std::string::npos);
    CHECK(e.loc().line == 1);
  }
}
