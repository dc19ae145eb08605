// 2D geometry and extrusions: areas of 2D booleans and offsets, triangulations that cover
// exactly their shape, closed extrusions with known volumes, and OpenSCAD 2021.01's slice and
// fragment counts (the numbers in the checks were measured with `openscad -o x.off`).
#include "r3d/csg/evaluate.h"
#include "r3d/csg/evaluate_2d.h"
#include "r3d/csg/extrude.h"
#include "r3d/csg/offset_2d.h"
#include "r3d/csg/projection.h"
#include "r3d/csg/triangulate_2d.h"
#include "r3d/modeling/primitives.h"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <map>

#include "lang/lang_test_util.h"
#include "test_meshes.h"

using namespace r3d;
using namespace r3d::csg;
using r3d::test::signed_volume;

namespace {

double area(const Polygon2d& p) {
  double a = 0;
  for (const auto& o : p.outlines) a += signed_area(o);
  return a;
}

double area(const Triangulation2d& t) {
  double a = 0;
  for (const auto& tri : t.triangles) a += signed_area({t.points[tri[0]], t.points[tri[1]], t.points[tri[2]]});
  return a;
}

// Every directed edge has its reverse (closed and consistently oriented, even where the
// surface touches itself at a point).
bool edges_paired(const Mesh& m) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> e;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) ++e[{t[k], t[(k + 1) % 3]}];
  for (const auto& [k, n] : e) {
    auto it = e.find({k.second, k.first});
    if (it == e.end() || it->second != n) return false;
  }
  return !e.empty();
}

Polygon2d rect(double x0, double y0, double x1, double y1) {
  Polygon2d p;
  p.outlines.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  p.sanitized = true;
  return p;
}

Polygon2d circle(double r, int n) {
  Polygon2d p;
  p.outlines.push_back(circle_outline(r, n));
  p.sanitized = true;
  return p;
}

Polygon2d eval2d(const NodePtr& n) {
  Diagnostics d;
  return evaluate_2d(n, d);
}

// The 2D result of a scene's top level.
Polygon2d eval_source(const std::string& src, Diagnostics* diag = nullptr) {
  Diagnostics local;
  Diagnostics& d = diag ? *diag : local;
  auto r = lang::evaluate_source(src, "test.scad", {}, d);
  return evaluate_2d(r.root, d);
}

Mesh solid_of(const std::string& src) {
  Diagnostics d;
  auto r = lang::evaluate_source(src, "test.scad", {}, d);
  Mesh m;
  for (const auto& p : evaluate(r.root, d)) m.append(p.mesh);
  return m;
}

}  // namespace

TEST_CASE("evaluate_2d: union, difference and intersection areas", "[twod]") {
  auto a = leaf2d(rect(0, 0, 2, 2)), b = leaf2d(rect(1, 1, 3, 3));
  CHECK(area(eval2d(make(Op::union_op, {a, b}))) == Approx(7).epsilon(1e-12));
  CHECK(area(eval2d(make(Op::difference, {a, b}))) == Approx(3).epsilon(1e-12));
  CHECK(area(eval2d(make(Op::intersection, {a, b}))) == Approx(1).epsilon(1e-12));
  // A hole: the result has a clockwise outline.
  const Polygon2d ring = eval2d(make(Op::difference, {leaf2d(rect(0, 0, 10, 10)), leaf2d(rect(2, 2, 8, 8))}));
  REQUIRE(ring.outlines.size() == 2);
  CHECK(ring.sanitized);
  CHECK(area(ring) == Approx(64).epsilon(1e-12));
  // Intersections chain pairwise: three rectangles meet in [2, 3] x [1, 3].
  auto c = leaf2d(rect(2, -5, 9, 9));
  CHECK(area(eval2d(make(Op::intersection, {leaf2d(rect(0, 0, 3, 3)), b, c}))) == Approx(2).epsilon(1e-12));
}

TEST_CASE("evaluate_2d: transforms use the xy part, mirrors keep material counter-clockwise", "[twod]") {
  const double a0 = area(circle(2, 30));
  auto c = leaf2d(circle(2, 30));
  const mat4 m = glm::translate(mat4(1.0), vec3(5, -3, 7)) * glm::rotate(mat4(1.0), 0.7, vec3(0, 0, 1)) *
                 glm::scale(mat4(1.0), vec3(3, 0.5, 9));
  CHECK(area(eval2d(transformed(c, m))) == Approx(a0 * 1.5).epsilon(1e-12));
  const Polygon2d mirrored = eval2d(transformed(c, glm::scale(mat4(1.0), vec3(-1, 1, 1))));
  CHECK(area(mirrored) == Approx(a0).epsilon(1e-12));
  // A lone child is not snapped to Clipper's grid: the circle keeps its exact vertices.
  CHECK(eval2d(c).outlines[0][1] == circle(2, 30).outlines[0][1]);
  // A boolean snaps to 1/65536, truncating toward zero (OpenSCAD 2021.01).
  const Polygon2d u = eval2d(make(Op::union_op, {leaf2d(rect(0, 0, 0.3, 0.3)), leaf2d(rect(5, 5, 6, 6))}));
  bool found = false;
  for (const auto& o : u.outlines)
    for (const vec2& v : o) found = found || v.x == 19660.0 / 65536.0;
  CHECK(found);
}

TEST_CASE("polygon(): even-odd fill, paths and holes", "[twod]") {
  // A pentagram: the centre pentagon is covered twice, so even-odd leaves it empty.
  const double R = 10, r = R * std::cos(kPi * 0.4) / std::cos(kPi * 0.2);
  const double tips = 5 * R * r * std::sin(kPi / 5) - 2.5 * r * r * std::sin(2 * kPi / 5);
  const Polygon2d star = eval_source("polygon([for (i = [0:4]) 10 * [cos(90 + 144 * i), sin(90 + 144 * i)]]);");
  CHECK(area(star) == Approx(tips).epsilon(1e-5));
  CHECK(area(triangulate(star)) == Approx(area(star)).epsilon(1e-12));
  const Mesh prism = linear_extrude(star, LinearExtrude{});
  // The tips touch at points (non-manifold there, as OpenSCAD's), but every edge is closed.
  CHECK(edges_paired(prism));
  CHECK(signed_volume(prism) == Approx(area(star)).epsilon(1e-12));
  const Polygon2d holed = eval_source(
      "polygon([[0,0],[10,0],[10,10],[0,10],[2,2],[8,2],[8,8],[2,8]], [[0,1,2,3],[4,5,6,7]]);");
  CHECK(area(holed) == Approx(64).epsilon(1e-12));
  Diagnostics d;
  eval_source("polygon([[0,0],[1,0],[0,1]], [[0,1,7]]);", &d);
  REQUIRE(d.all().size() == 1);
  CHECK(d.all()[0].message.find("out of bounds") != std::string::npos);
}

TEST_CASE("triangulation covers the shape exactly, holes excluded", "[twod]") {
  const Polygon2d shape = eval2d(make(Op::difference, {leaf2d(circle(10, 40)), leaf2d(rect(-3, -3, 3, 3)),
                                                       leaf2d(rect(5, -1, 7, 1))}));
  const Triangulation2d t = triangulate(shape);
  CHECK(area(t) == Approx(area(shape)).epsilon(1e-12));
  for (const auto& tri : t.triangles)
    CHECK(signed_area({t.points[tri[0]], t.points[tri[1]], t.points[tri[2]]}) > 0);
  // Outline vertices come first, in order.
  CHECK(t.points[0] == shape.outlines[0][0]);
  // An outline of no area (its points on one line): no triangles. The triangulation has no
  // faces then, and marking them read a null face (UBSan, found by fuzz_eval).
  Polygon2d flat;
  flat.outlines = {{{0, 0}, {1, 1}, {2, 2}, {3, 3}}};
  CHECK(triangulate(flat).triangles.empty());
}

TEST_CASE("linear_extrude: closed solids with the expected volumes", "[twod]") {
  LinearExtrude p;
  p.height = 4;
  Mesh m = linear_extrude(rect(0, 0, 2, 3), p);
  CHECK(analyze_topology(m).closed);
  CHECK(signed_volume(m) == Approx(24).epsilon(1e-12));
  // A hole and center = true.
  p.center = true;
  m = linear_extrude(eval2d(make(Op::difference, {leaf2d(rect(0, 0, 10, 10)), leaf2d(rect(2, 2, 8, 8))})), p);
  CHECK(analyze_topology(m).closed);
  CHECK(signed_volume(m) == Approx(256).epsilon(1e-12));
  CHECK(m.bounds().min.z == -2);
  // scale = 0: a pyramid (one apex vertex).
  p = LinearExtrude{};
  p.height = 3;
  p.scale_x = p.scale_y = 0;
  m = linear_extrude(rect(-1, -1, 1, 1), p);
  CHECK(analyze_topology(m).closed);
  CHECK(signed_volume(m) == Approx(4.0).epsilon(1e-12));
  // Uniform scale: a frustum, 1 slice.
  p.scale_x = p.scale_y = 2;
  CHECK(linear_extrude_slices(rect(-1, -1, 1, 1), p) == 1);
  CHECK(signed_volume(linear_extrude(rect(-1, -1, 1, 1), p)) == Approx(3.0 / 3 * (4 + 16 + 8)).epsilon(1e-12));
  // Twist: closed, outward, and its volume near area * height (the ruled sides bulge in).
  p = LinearExtrude{};
  p.height = 10;
  p.twist = 120;
  m = linear_extrude(rect(-2, -2, 2, 2), p);
  CHECK(analyze_topology(m).closed);
  // Every section of the smooth twisted prism is the square turned, so its volume is area *
  // height; the shorter-diagonal split bulges out a little and approaches it as the slices
  // get thinner (error ~ 1 / slices).
  const double coarse = signed_volume(m) - 160;
  p.slices = 400;
  const double fine = signed_volume(linear_extrude(rect(-2, -2, 2, 2), p)) - 160;
  CHECK(coarse > 0);
  CHECK(fine > 0);
  CHECK(fine < coarse / 40);
  p.slices = 0;
  m = linear_extrude(rect(-2, -2, 2, 2), p);
  // Positive twist turns clockwise seen from +z: the top's first corner went from angle 225
  // degrees to 105.
  const Bounds b = m.bounds();
  CHECK(b.max.z == 10);
}

TEST_CASE("linear_extrude: OpenSCAD 2021.01's slice counts", "[twod]") {
  const Polygon2d unit = rect(0, 0, 1, 1);
  auto slices = [&](double h, double twist, double sx, double sy, const Polygon2d& s = Polygon2d{}) {
    LinearExtrude p;
    p.height = h;
    p.twist = twist;
    p.scale_x = sx;
    p.scale_y = sy;
    return linear_extrude_slices(s.empty() ? unit : s, p);
  };
  // Measured: number of z levels - 1 in OpenSCAD's output.
  CHECK(slices(10, 90, 1, 1) == 6);
  CHECK(slices(100, 90, 1, 1) == 8);
  CHECK(slices(1, 90, 1, 1) == 2);
  CHECK(slices(10, 360, 1, 1) == 7);
  CHECK(slices(100, 360, 1, 1) == 30);
  CHECK(slices(10, 1000, 1, 1) == 14);
  CHECK(slices(10, 360, 3, 3) == 6);
  CHECK(slices(1, 360, 0.3, 0.3) == 3);
  CHECK(slices(10, 720, 1.5, 1.5) == 9);
  CHECK(slices(10, 360, 3, 1) == 7);
  CHECK(slices(10, 0, 2, 1) == 6);
  CHECK(slices(10, 0, 3, 2, rect(0, 0, 10, 10)) == 13);
  CHECK(slices(100, 0, 5, 1, rect(0, 0, 10, 1)) == 54);
  CHECK(slices(10, 0, 2, 2) == 1);
  LinearExtrude p;
  p.twist = 90;
  p.height = 10;
  p.resolution.fn = 20;
  CHECK(linear_extrude_slices(unit, p) == 5);
}

TEST_CASE("rotate_extrude: fragments, closed solids, volumes", "[twod]") {
  const Polygon2d sq = rect(5, 0, 6, 1);
  const Resolution res;
  CHECK(rotate_extrude_fragments(sq, 360, res) == 19);
  CHECK(rotate_extrude_fragments(sq, 90, res) == 4);
  CHECK(rotate_extrude_fragments(sq, 1, res) == 1);
  CHECK(rotate_extrude_fragments(rect(-5, 0, -4, 1), 360, res) == 16);
  // A revolved rectangle with n sides: n/2 sin(2 pi/n) (R2^2 - R1^2) h.
  Mesh m = rotate_extrude(sq, 360, res);
  CHECK(analyze_topology(m).closed);
  CHECK(signed_volume(m) == Approx(19 / 2.0 * std::sin(2 * kPi / 19) * (36 - 25)).epsilon(1e-12));
  for (double angle : {120.0, -75.0}) {
    m = rotate_extrude(sq, angle, res);
    CHECK(analyze_topology(m).closed);
    const int n = rotate_extrude_fragments(sq, angle, res);
    CHECK(signed_volume(m) == Approx(n / 2.0 * std::sin(std::fabs(angle) / n * kPi / 180) * 11).epsilon(1e-12));
  }
  // Touching the axis: the points on it are shared, still closed.
  m = rotate_extrude(rect(0, 0, 2, 3), 360, res);
  CHECK(analyze_topology(m).closed);
  double lo, hi;
  CHECK(crosses_axis(rect(-1, 0, 1, 1), lo, hi));
  CHECK_FALSE(crosses_axis(sq, lo, hi));
}

TEST_CASE("offset: round, miter and chamfer areas", "[twod]") {
  Resolution res;
  res.fn = 64;
  const Polygon2d sq = rect(0, 0, 10, 10);
  CHECK(area(offset_2d(sq, 1, OffsetJoin::miter, res, {})) == Approx(144).epsilon(1e-9));
  CHECK(area(offset_2d(sq, -1, OffsetJoin::miter, res, {})) == Approx(64).epsilon(1e-9));
  const double rounded = area(offset_2d(sq, 1, OffsetJoin::round, res, {}));
  CHECK(rounded > 140 + 0.99 * kPi);
  CHECK(rounded < 140 + kPi);
  const double chamfered = area(offset_2d(sq, 1, OffsetJoin::square, res, {}));
  // Square joins cut each corner 1 from the corner point: (sqrt(2) - 1)^2 off each of the four.
  CHECK(chamfered == Approx(144 - 4 * (std::sqrt(2.0) - 1) * (std::sqrt(2.0) - 1)).epsilon(1e-7));
  CHECK(chamfered > rounded);
  // Shrinking past the middle leaves nothing.
  CHECK(offset_2d(sq, -6, OffsetJoin::round, res, {}).empty());
}

TEST_CASE("projection: shadows and sections", "[twod]") {
  const Mesh cube = make_cube(vec3(2), true);
  CHECK(area(project_shadow(cube, {})) == Approx(4).epsilon(1e-12));
  CHECK(area(project_cut(cube, {})) == Approx(4).epsilon(1e-12));
  // Standing on z = 0: the bottom face is the section (as CGAL's cut gives).
  CHECK(area(project_cut(make_cube(vec3(2), false), {})) == Approx(4).epsilon(1e-12));
  Mesh above = make_cube(vec3(2), false);
  above.transform(glm::translate(mat4(1.0), vec3(0, 0, 1)));
  CHECK(project_cut(above, {}).empty());
  // A hollow section keeps its hole.
  const Mesh hollow = solid_of("translate([0,0,-2]) difference(){ cube([10,10,4]); translate([3,3,-1]) cube([4,4,6]); }");
  CHECK(area(project_cut(hollow, {})) == Approx(84).epsilon(1e-12));
}

TEST_CASE("2D in the language: mixed dimensions and a flat top level", "[twod]") {
  Diagnostics d;
  auto r = lang::evaluate_source("cube(2); square(5);", "test.scad", {}, d);
  auto parts = evaluate(r.root, d);
  REQUIRE(parts.size() == 1);
  CHECK(signed_volume(parts[0].mesh) == Approx(8));
  bool warned = false;
  for (const auto& w : d.all()) warned = warned || w.message == "Ignoring 2D child object for 3D operation";
  CHECK(warned);
  // A 2D top level is a flat, two-sided part at z = 0.
  Diagnostics d2;
  auto r2 = lang::evaluate_source("square(5); translate([10,0]) circle(1);", "test.scad", {}, d2);
  auto flat = evaluate(r2.root, d2);
  REQUIRE(flat.size() == 1);
  CHECK(flat[0].mesh.bounds().size().z == 0);
  double up = 0;
  for (std::size_t t = 0; t < flat[0].mesh.triangles.size(); ++t) {
    const auto& tri = flat[0].mesh.triangles[t];
    const vec3 n = glm::cross(flat[0].mesh.positions[tri.y] - flat[0].mesh.positions[tri.x],
                              flat[0].mesh.positions[tri.z] - flat[0].mesh.positions[tri.x]);
    up += n.z > 0 ? n.z / 2 : 0;
  }
  // Two children: a union, so Clipper's grid (1/65536) moves the circle's points a little.
  CHECK(up == Approx(25 + 5 / 2.0 * std::sin(2 * kPi / 5)).epsilon(1e-5));
  // rotate_extrude across the axis: OpenSCAD's error, nothing made.
  Diagnostics d3;
  auto r3 = lang::evaluate_source("rotate_extrude() square(2, center=true);", "test.scad", {}, d3);
  CHECK(evaluate(r3.root, d3).empty());
  REQUIRE(d3.count() >= 1);
  CHECK(d3.all()[0].message.find("same X coordinate sign (range is -1.00 -> 1.00)") != std::string::npos);
}

TEST_CASE("polygon(): equal paths cancel in pairs before clipping (issue 14 item 4)", "[twod]") {
  // 1024 copies of one 314-point circle took Clipper 42 s and 6 GB; each pair cancels under
  // the even-odd rule, whatever the copy's first point and direction.
  auto copies = [](int n) {
    std::string paths;
    for (int k = 0; k < n; ++k) {
      const int first = (37 * k) % 314;
      std::string path;
      for (int i = 0; i < 314; ++i) {
        const int j = k % 2 ? (first + 314 - i) % 314 : (first + i) % 314;  // odd copies reversed
        path += (i ? "," : "") + std::to_string(j);
      }
      paths += (k ? ",[" : "[") + path + "]";
    }
    return "polygon([for (a = [0:313]) 10 * [cos(a * 360 / 314), sin(a * 360 / 314)]], [" + paths + "]);";
  };
  const double one = area(eval_source(copies(1)));
  CHECK(one == Approx(kPi * 100).epsilon(1e-3));
  const auto t0 = std::chrono::steady_clock::now();
  CHECK(area(eval_source(copies(1024))) == 0);
  CHECK(area(eval_source(copies(1025))) == Approx(one).epsilon(1e-12));
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(5));
}
