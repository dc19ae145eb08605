// The meshes csg::evaluate returns are clean: closed, oriented 2-manifolds (each edge in
// exactly two triangles, once each way) without zero-area triangles, with as few triangles as
// the solid's faces need (OpenSCAD's counts where they are known); and projection(cut = true)
// of boolean results is sliced exactly.
#include "r3d/csg/evaluate.h"
#include "r3d/csg/evaluate_2d.h"
#include "r3d/csg/cgal/exact_mesh.h"
#include "r3d/csg/projection.h"
#include "r3d/lang/interpreter.h"
#include "r3d/modeling/primitives.h"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <array>
#include <cmath>
#include <map>
#include <random>
#include <string>

#include "test_meshes.h"

using namespace r3d;
using namespace r3d::csg;
using r3d::test::signed_volume;

namespace {

struct Evaluated {
  std::vector<Part> parts;
  Mesh all;
};

Evaluated evaluate_scad(const std::string& src) {
  Evaluated e;
  Diagnostics d;
  auto r = lang::evaluate_source(src, "test.scad", {}, d);
  e.parts = evaluate(r.root, d);
  for (const auto& p : e.parts) e.all.append(p.mesh);
  return e;
}

struct Topology {
  std::size_t vertices = 0;        // distinct positions
  std::size_t degenerate = 0;      // triangles with zero area (exactly, in doubles)
  std::size_t bad_edges = 0;       // edges not used exactly once in each direction
};

// By welded positions, so that parts of different materials count as one surface.
Topology topology(const Mesh& m) {
  std::map<std::array<double, 3>, std::size_t> weld;
  std::vector<std::size_t> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const vec3& p = m.positions[i];
    id[i] = weld.emplace(std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0}, weld.size()).first->second;
  }
  Topology t;
  t.vertices = weld.size();
  std::map<std::pair<std::size_t, std::size_t>, int> directed;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& tri = m.triangles[f];
    const vec3 a = m.positions[tri.x], b = m.positions[tri.y], c = m.positions[tri.z];
    if (glm::cross(b - a, c - a) == vec3(0)) ++t.degenerate;
    const std::size_t v[3] = {id[tri.x], id[tri.y], id[tri.z]};
    for (int k = 0; k < 3; ++k) ++directed[{v[k], v[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : directed) {
    auto back = directed.find({e.second, e.first});
    if (n != 1 || back == directed.end() || back->second != 1) ++t.bad_edges;
  }
  return t;
}

void check_clean(const Mesh& m) {
  const Topology t = topology(m);
  CHECK(t.degenerate == 0);
  CHECK(t.bad_edges == 0);
  CHECK(cgal::count_self_intersections(m) == 0);
}

double area(const Polygon2d& p) {
  double a = 0;
  for (const auto& o : p.outlines) a += signed_area(o);
  return a;
}

// OpenSCAD's example021 solid: a $fa = 30 sphere minus three cones along the axes.
const char* kThing = R"(
module thing() {
  $fa = 30;
  difference() {
    sphere(r = 25);
    cylinder(h = 62.5, r1 = 12.5, r2 = 6.25, center = true);
    rotate(90, [1, 0, 0]) cylinder(h = 62.5, r1 = 12.5, r2 = 6.25, center = true);
    rotate(90, [0, 1, 0]) cylinder(h = 62.5, r1 = 12.5, r2 = 6.25, center = true);
  }
}
)";

}  // namespace

TEST_CASE("clean meshes: eight stacked cubes are one box of 12 triangles", "[csg][clean]") {
  // Corefinement alone left 68 triangles: every shared face's corners stayed on the sides.
  const Evaluated e = evaluate_scad("union() for (i = [0:7]) translate([0, 0, i]) cube(1);");
  REQUIRE(e.parts.size() == 1);
  CHECK(e.all.triangle_count() == 12);
  CHECK(topology(e.all).vertices == 8);
  check_clean(e.all);
  CHECK(signed_volume(e.all) == Approx(8).epsilon(1e-15));
}

TEST_CASE("clean meshes: rotated stacked boxes have OpenSCAD's triangle count", "[csg][clean]") {
  // OpenSCAD 2021.01 exports 228 triangles (116 vertices); corefinement alone gave 284.
  const Evaluated e =
      evaluate_scad("union() for (i = [0:7]) translate([i * 0.1, 0, i]) rotate([0, 0, i * 10]) cube([2, 1.5, 1]);");
  CHECK(e.all.triangle_count() == 228);
  CHECK(topology(e.all).vertices == 116);
  check_clean(e.all);
}

TEST_CASE("clean meshes: a difference with coplanar faces", "[csg][clean]") {
  // A pocket open at the top face (coplanar with it) and a hole through: 24 corners, genus 1,
  // so 2 * 24 + 4 - 4 = 48 triangles (OpenSCAD's count; 64 before).
  for (bool nef : {false, true}) {
    INFO("force_nef " << nef);
    Diagnostics d;
    auto r = lang::evaluate_source(
        "difference() { cube(10); translate([2, 2, 5]) cube([3, 3, 5]); translate([6, 6, -1]) cube([2, 2, 12]); }",
        "test.scad", {}, d);
    EvaluateOptions o;
    o.force_nef = nef;
    Mesh all;
    for (const auto& p : evaluate(r.root, d, o)) all.append(p.mesh);
    CHECK(all.triangle_count() == 48);
    check_clean(all);
    CHECK(signed_volume(all) == Approx(915).epsilon(1e-15));
  }
}

TEST_CASE("clean meshes: coplanar faces of different materials stay apart", "[csg][clean]") {
  const Evaluated e = evaluate_scad("union() { color(\"red\") cube(1); color(\"blue\") translate([1, 0, 0]) cube(1); }");
  REQUIRE(e.parts.size() == 2);
  for (const auto& p : e.parts) {
    // Five unit squares each (the shared face is gone), none crossing x = 1.
    CHECK(p.mesh.triangle_count() == 10);
    const bool red = p.material.color.r > 0.5f;
    for (const auto& v : p.mesh.positions) CHECK((red ? v.x <= 1.0 : v.x >= 1.0));
  }
  check_clean(e.all);
  CHECK(signed_volume(e.all) == Approx(2).epsilon(1e-15));
}

TEST_CASE("clean meshes: rounding features finer than doubles", "[csg][clean]") {
  // The exact result has vertices closer than doubles resolve where the cones and the sphere
  // meet: rounded as they were, 32 triangles had zero area (and OpenMesh refused faces).
  // OpenSCAD's STL has 432 triangles.
  const Evaluated e = evaluate_scad(std::string(kThing) + "thing();");
  CHECK(e.all.triangle_count() == 432);
  check_clean(e.all);
  // Rotated (every vertex irrational): 52 zero-area triangles before.
  const Evaluated r = evaluate_scad(std::string(kThing) + "rotate(30, [1, 1, 0]) thing();");
  const Topology t = topology(r.all);
  CHECK(t.degenerate == 0);
  CHECK(t.bad_edges == 0);
}

// The exact volume of `a op b`, each a scene evaluated to its one world-space leaf mesh.
double exact_volume(const std::string& a, const std::string& b, cgal::BoolOp op) {
  auto solid = [](const std::string& src) {
    const Evaluated e = evaluate_scad(src);
    REQUIRE(e.parts.size() == 1);
    return cgal::from_mesh(e.all, 0, {}).solid;
  };
  return cgal::volume(cgal::boolean(solid(a), solid(b), op, false, {}));
}

TEST_CASE("clean meshes: booleans of rotated cubes round without a warning", "[csg][clean]") {
  // The old design's own example: the rotated cube's edges pass within an ulp of the other
  // cube's edges, so the exact result has slivers 1e-16 wide; rounded as they were they left
  // 24 zero-area triangles and crossing ones ("54 intersecting or degenerate triangles").
  const std::string cube = "cube(4, center = true);";
  const std::pair<const char*, cgal::BoolOp> ops[] = {{"difference", cgal::BoolOp::difference},
                                                       {"intersection", cgal::BoolOp::intersection},
                                                       {"union", cgal::BoolOp::union_op}};
  for (const char* angles : {"[30, 30, 0]", "[45, 45, 0]", "[30, 0, 30]", "[0, 45, 45]", "[10, 20, 30]", "[60, 60, 60]"})
    for (const auto& [name, op] : ops) {
      const std::string rotated = std::string("rotate(") + angles + ") " + cube;
      INFO(name << " with the cube rotated by " << angles);
      Diagnostics d;
      auto r = lang::evaluate_source(std::string(name) + "() { " + cube + " " + rotated + " }", "test.scad", {}, d);
      Mesh all;
      for (const auto& p : evaluate(r.root, d)) all.append(p.mesh);
      CHECK(d.warnings() == 0);
      check_clean(all);
      CHECK(signed_volume(all) == Approx(exact_volume(cube, rotated, op)).epsilon(1e-12));
    }
}

TEST_CASE("clean meshes: booleans of a cube and the cube turned at random", "[csg][clean]") {
  // Angles in steps of 15 degrees put the turned cube's edges and corners within an ulp of the
  // other's (the degenerate cases rounding has to repair); a few turns are arbitrary. Each
  // result must come out without a warning, pass CGAL's own checks (closed, outward, no
  // self-intersection: from_mesh), have no zero-area or crossing triangle, and
  // enclose the volume of the exact Nef polyhedron's boolean.
  std::mt19937 random(19);
  std::uniform_int_distribution<int> step(0, 23);
  std::uniform_real_distribution<double> any(0, 360);
  const std::string cube = "cube(4, center = true);";
  const std::pair<const char*, cgal::BoolOp> ops[] = {{"difference", cgal::BoolOp::difference},
                                                       {"intersection", cgal::BoolOp::intersection},
                                                       {"union", cgal::BoolOp::union_op}};
  const char* offsets[] = {"[0, 0, 0]", "[1, 0, 0]", "[0.5, 0.5, 0.5]"};
  for (int turn = 0; turn < 40; ++turn) {
    std::array<double, 3> a;
    for (double& x : a) x = turn % 8 == 7 ? any(random) : 15.0 * step(random);
    const std::string rotated = "translate(" + std::string(offsets[turn % 3]) + ") rotate([" + std::to_string(a[0]) +
                                ", " + std::to_string(a[1]) + ", " + std::to_string(a[2]) + "]) " + cube;
    for (const auto& [name, op] : ops) {
      INFO(name << "() { " << cube << " " << rotated << " }");
      Diagnostics d;
      auto r = lang::evaluate_source(std::string(name) + "() { " + cube + " " + rotated + " }", "test.scad", {}, d);
      Mesh all;
      for (const auto& p : evaluate(r.root, d)) all.append(p.mesh);
      CHECK(d.warnings() == 0);
      const auto nef = [&](const std::string& src) { return cgal::from_mesh(evaluate_scad(src).all, 0, {}).solid; };
      const double expected = cgal::volume(cgal::boolean(nef(cube), nef(rotated), op, true, {}));
      if (expected == 0) {
        CHECK(all.triangles.empty());
        continue;
      }
      // Every edge once each way, no zero-area or crossing triangle. Where rounding put two
      // exact vertices on one point, the surface may touch itself there (a pinch: one vertex
      // per fan, at that point), which CGAL's check accepts as a solid too.
      check_clean(all);
      cgal::FromMeshResult checked;
      REQUIRE_NOTHROW(checked = cgal::from_mesh(all, 0, {}));
      CHECK_FALSE(checked.reoriented);
      CHECK(signed_volume(all) == Approx(expected).epsilon(1e-12));
    }
  }
}

TEST_CASE("clean meshes: unions of many parts and plates with many holes, the same at any thread count", "[csg][clean]") {
  // A grid of touching cubes is united by a tree of booleans over boxes, and a plate loses its
  // holes in one boolean (evaluate.cpp); the halves run in parallel. The bytes must not
  // depend on the thread count, and the solids must be what they are.
  const double pi = 3.14159265358979323846;
  const double hole = 0.5 * 16 * std::sin(2 * pi / 16);  // a $fn = 16 circle of radius 1
  const std::pair<const char*, double> scenes[] = {
      {"union() for (i = [0:4], j = [0:4], k = [0:1]) translate([i, j, k]) cube(1);", 50.0},
      {"difference() { cube([24, 24, 2]); for (i = [0:5], j = [0:5]) translate([2 + 4 * i, 2 + 4 * j, -1]) "
       "cylinder(r = 1, h = 4, $fn = 16); translate([-1, 11.5, 1]) cube([26, 1, 2]); }",
       24.0 * 24 * 2 - 36 * hole * 2 - 24},
      {"union() { cube([10, 10, 1]); for (i = [0:8]) translate([i + 0.5, 5, 0]) rotate([0, 0, 20 * i]) "
       "cylinder(r = 0.7, h = 3, $fn = 12); }", 0.0},
  };
  for (const auto& [src, volume] : scenes) {
    INFO(src);
    auto evaluated = [&, &src = src](const EvaluateOptions& o, Diagnostics& d) {
      Mesh all;
      for (const auto& p : evaluate(lang::evaluate_source(src, "test.scad", {}, d).root, d, o)) all.append(p.mesh);
      return all;
    };
    std::vector<Mesh> by_threads;
    for (unsigned threads : {1u, 2u, 3u}) {
      Diagnostics d;
      EvaluateOptions o;
      o.threads = threads;
      by_threads.push_back(evaluated(o, d));
      CHECK(d.warnings() == 0);
    }
    const Mesh& m = by_threads[0];
    check_clean(m);
    if (volume > 0) CHECK(signed_volume(m) == Approx(volume).epsilon(1e-12));
    // The oracle: every boolean by Nef_polyhedron_3 instead of corefinement.
    Diagnostics d;
    EvaluateOptions nef;
    nef.force_nef = true;
    CHECK(signed_volume(m) == Approx(signed_volume(evaluated(nef, d))).epsilon(1e-12));
    for (std::size_t t = 1; t < by_threads.size(); ++t) {
      CHECK(by_threads[t].positions == m.positions);
      CHECK(by_threads[t].triangles == m.triangles);
    }
  }
}

TEST_CASE("projection(cut = true) of a boolean result is sliced exactly", "[csg][clean]") {
  // example021's section at z = 5 of the rotated solid: 844.4975 in OpenSCAD (its STL rounded
  // to 6 digits); slicing the rounded mesh lost 26 of it where straight pieces were walked off.
  Diagnostics d;
  auto r = lang::evaluate_source(std::string(kThing) + "projection(cut = true) translate([0, 0, 5]) rotate(30, [1, 1, 0]) thing();",
                                 "test.scad", {}, d);
  REQUIRE(r.root);
  const Polygon2d section = evaluate_2d(r.root, d);
  CHECK(area(section) == Approx(844.4975).epsilon(2e-6));
  // A section along faces of the solid: the cube's own bottom face at z = 0.
  auto flat = lang::evaluate_source("projection(cut = true) difference() { cube(4); translate([1, 1, 1]) cube(2); }",
                                    "test.scad", {}, d);
  CHECK(area(evaluate_2d(flat.root, d)) == Approx(16).epsilon(1e-12));
  auto hollow = lang::evaluate_source(
      "projection(cut = true) translate([0, 0, -2]) difference() { cube([10, 10, 4]); translate([3, 3, -1]) cube([4, 4, 6]); }",
      "test.scad", {}, d);
  CHECK(area(evaluate_2d(hollow.root, d)) == Approx(84).epsilon(1e-12));
}

TEST_CASE("exact and double sections: the same loops, where two squares touch at a corner too", "[csg][clean]") {
  // Two cubes sharing the vertical edge x = y = 2, across z = 0: in one double mesh (sliced as
  // it is) and as an exact solid (sliced exactly). Both chain through the shared point.
  Mesh m = make_cube(vec3(2), false);
  m.transform(glm::translate(mat4(1.0), vec3(0, 0, -1)));
  Mesh other = m;
  other.transform(glm::translate(mat4(1.0), vec3(2, 2, 0)));
  m.append(other);
  const CutPieces rounded = cut_pieces(m);
  const CutPieces exact = cgal::cut_z0(cgal::from_mesh(m, 0, {}).solid);
  for (const CutPieces* c : {&rounded, &exact}) {
    CHECK(c->flat.empty());
    std::map<std::pair<double, double>, int> corners;
    double a = 0;
    for (const auto& o : c->loops) {
      a += signed_area(o);
      for (const vec2& p : o) ++corners[{p.x, p.y}];
    }
    CHECK(a == -8.0);  // clockwise around material
    // Eight corners, the shared one visited by both squares; no point on a straight piece.
    CHECK(corners.size() == 7);
    CHECK(corners[{2.0, 2.0}] == 2);
  }
}

namespace {

// The exact volume of the union of the scenes (each evaluated to its one leaf mesh), by Nef.
double exact_union_volume(const std::vector<std::string>& scenes) {
  cgal::ExactMesh all;
  for (const auto& src : scenes) {
    const Evaluated e = evaluate_scad(src);
    REQUIRE(e.parts.size() == 1);
    all = cgal::boolean(all, cgal::from_mesh(e.all, 0, {}).solid, cgal::BoolOp::union_op, true, {});
  }
  return cgal::volume(all);
}

// BOSL2's examples/fractal_tree.scad at depth 1, flattened: a trunk, two branches at 30
// degrees, and two thin teardrop leaves (d = 3150, 0.67 thick) that cross each other, the
// branches and the trunk at shallow angles and meet at two edges.
const char* kTree = R"(
module leaf(r = 1575, n = 24) {
  ring = concat([[0, r * sqrt(2)]], [for (i = [0:n]) let(a = 45 - i * 270 / n) [r * cos(a), r * sin(a)]]);
  m = len(ring);
  polyhedron(points = concat([for (p = ring) [p[0], -0.5, p[1] + r]], [for (p = ring) [p[0], 0.5, p[1] + r]]),
             faces = concat([[for (i = [0:m - 1]) i]], [[for (i = [m - 1:-1:0]) i + m]],
                            [for (i = [0:m - 1]) [i, i + m, (i + 1) % m + m, (i + 1) % m]]));
}
module branch()
  rotate([0, 30, 0]) translate([0, 0, 525]) {
    cylinder(h = 1050, r1 = 105, r2 = 73.5, center = true, $fa = 12, $fs = 2);
    translate([0, 0, 525]) scale([1, 0.67, 1]) rotate([0, 0, 90]) leaf();
  }
translate([0, 0, 750]) cylinder(h = 1500, r1 = 150, r2 = 105, center = true, $fa = 12, $fs = 2);
translate([0, 0, 1500]) rotate([0, 0, 90]) { branch(); rotate([0, 0, 180]) branch(); }
)";

}  // namespace

TEST_CASE("clean meshes: three prisms meeting almost in one point round without a warning", "[csg][clean]") {
  // A stub and two branches tilted +-30 degrees about a line through its top face (BOSL2's
  // fractal tree): their edges cross almost in one point, which leaves exact sliver gaps 1e-17
  // wide, pinched where they end. Corefinement refuses such a result and the Nef result is not
  // a 2-manifold; rounded, it left 6 ($fn = 8) and 136 ($fn = 30) crossing or degenerate
  // triangles, unrepaired ("warning: ... left 6 intersecting or degenerate triangles").
  for (int fn : {8, 30}) {
    const std::string prism = "cylinder(h = 1, r = 1, $fn = " + std::to_string(fn) + ");";
    const std::string stub = "translate([0, 0, 9]) " + prism;
    const std::string left = "translate([0, 0, 10]) rotate([0, 30, 0]) " + prism;
    const std::string right = "translate([0, 0, 10]) rotate([0, 0, 180]) rotate([0, 30, 0]) " + prism;
    INFO("$fn = " << fn);
    Diagnostics d;
    auto r = lang::evaluate_source(stub + left + right, "test.scad", {}, d);
    Mesh all;
    for (const auto& p : evaluate(r.root, d)) all.append(p.mesh);
    CHECK(d.warnings() == 0);
    check_clean(all);
    REQUIRE_NOTHROW(cgal::from_mesh(all, 0, {}));
    CHECK(signed_volume(all) == Approx(exact_union_volume({stub, left, right})).epsilon(1e-12));
  }
}

TEST_CASE("clean meshes: a result that needs repair and whose solids touch along an edge", "[csg][clean]") {
  // Two boxes meeting at an edge (4 triangles on it) in the same solid as the three prisms:
  // the repair splits the edge in two, one copy for each box, by the triangles' order around
  // it. It used to take the edge's triangles in any order and leave the surface open.
  const std::string prisms =
      "$fn = 8; translate([0, 0, 9]) cylinder(h = 1, r = 1);"
      "translate([0, 0, 10]) for (a = [0, 180]) rotate([0, 0, a]) rotate([0, 30, 0]) cylinder(h = 1, r = 1);";
  const std::string boxes = "translate([0, -0.25, 8.5]) cube([2, 0.5, 1]); translate([2, 0.25, 8.5]) cube(1);";
  Diagnostics d;
  auto r = lang::evaluate_source(prisms + boxes, "test.scad", {}, d);
  Mesh all;
  for (const auto& p : evaluate(r.root, d)) all.append(p.mesh);
  CHECK(d.warnings() == 0);
  const Topology t = topology(all);
  CHECK(t.degenerate == 0);
  CHECK(t.bad_edges == 2);  // the edge where the boxes meet, twice each way (counted per direction)
  CHECK(cgal::count_self_intersections(all) == 0);
  REQUIRE_NOTHROW(cgal::from_mesh(all, 0, {}));  // touching solids: accepted as such
  CHECK(signed_volume(all) == Approx(exact_union_volume({prisms, boxes})).epsilon(1e-12));
}

TEST_CASE("clean meshes: BOSL2's fractal tree at depth 1 rounds without a warning", "[csg][clean]") {
  // It left 14 crossing or degenerate triangles (62 from OpenSCAD's .csg dump of it).
  Diagnostics d;
  auto r = lang::evaluate_source(kTree, "test.scad", {}, d);
  Mesh all;
  for (const auto& p : evaluate(r.root, d)) all.append(p.mesh);
  CHECK(d.warnings() == 0);
  const Topology t = topology(all);
  CHECK(t.degenerate == 0);
  CHECK(t.bad_edges == 4);  // the two edges where the leaves meet, counted per direction
  CHECK(cgal::count_self_intersections(all) == 0);
  REQUIRE_NOTHROW(cgal::from_mesh(all, 0, {}));
}
