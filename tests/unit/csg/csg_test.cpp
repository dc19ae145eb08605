// CSG evaluation: exact volumes of booleans of solids whose answers are known by hand,
// materials carried per face, input checks, the Nef fallback.
#include "r3d/csg/evaluate.h"
#include "r3d/csg/extrude.h"
#include "r3d/csg/cgal/exact_mesh.h"
#include "r3d/modeling/primitives.h"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cmath>
#include <iostream>
#include <map>

#include "test_meshes.h"

using namespace r3d;
using r3d::test::signed_volume;
using namespace r3d::csg;

namespace {

double volume(const std::vector<Part>& parts) {
  double v = 0;
  for (const auto& p : parts) v += signed_volume(p.mesh);
  return v;
}

std::vector<Part> run(const NodePtr& root, bool force_nef = false) {
  Diagnostics d;
  EvaluateOptions o;
  o.force_nef = force_nef;
  return evaluate(root, d, o);
}

// An axis-aligned box [lo, hi] as a translated cube leaf.
NodePtr box(const vec3& lo, const vec3& hi, const std::string& name = "cube") {
  return transformed(leaf(make_cube(hi - lo, false), {}, name), glm::translate(mat4(1.0), lo));
}

NodePtr sphere(double r, int fn, const vec3& at = vec3(0)) {
  return transformed(leaf(make_sphere(r, {double(fn), 12, 2}), {}, "sphere"), glm::translate(mat4(1.0), at));
}

Material colored(float r, float g, float b) {
  Material m;
  m.color = {r, g, b, 1.0f};
  return m;
}

}  // namespace

TEST_CASE("csg tree helpers", "[csg]") {
  auto l = leaf(make_cube({1, 1, 1}, false), {"a.scad", 2, 3}, "cube");
  CHECK(l->op == Op::leaf);
  CHECK(l->mesh->triangle_count() == 12);
  CHECK(l->loc.line == 2);
  const mat4 t = glm::translate(mat4(1.0), vec3(1, 2, 3));
  auto moved = transformed(l, t);
  CHECK(moved->transform == t);
  CHECK(l->transform == mat4(1.0));  // nodes are immutable
  CHECK(moved->mesh == l->mesh);     // and share their mesh
  auto twice = transformed(moved, t);
  CHECK(vec3(twice->transform[3]) == vec3(2, 4, 6));
  auto red = with_material(l, colored(1, 0, 0));
  auto still_red = with_material(red, colored(0, 0, 1));  // inner wins
  CHECK(still_red->material->color == glm::vec4(1, 0, 0, 1));
  auto u = make(Op::union_op, {l, red}, {"a.scad", 5, 1}, "union");
  CHECK(u->children.size() == 2);
  CHECK(u->name == "union");
}

TEST_CASE("booleans of overlapping cubes have exact volumes", "[csg]") {
  auto a = box(vec3(0), vec3(2));
  auto b = box(vec3(1), vec3(3));
  for (bool nef : {false, true}) {
    INFO("force_nef " << nef);
    CHECK(volume(run(make(Op::union_op, {a, b}), nef)) == Approx(15.0).epsilon(1e-12));
    CHECK(volume(run(make(Op::difference, {a, b}), nef)) == Approx(7.0).epsilon(1e-12));
    CHECK(volume(run(make(Op::intersection, {a, b}), nef)) == Approx(1.0).epsilon(1e-12));
    // n-ary: a minus two cubes; intersection of three.
    auto c = box(vec3(-1, -1, 1.5), vec3(3, 3, 3));
    CHECK(volume(run(make(Op::difference, {a, b, c}), nef)) == Approx(7 - 1.5).epsilon(1e-12));
    CHECK(volume(run(make(Op::intersection, {a, b, c}), nef)) == Approx(0.5).epsilon(1e-12));
  }
  // A group is a union for geometry.
  CHECK(volume(run(make(Op::group, {a, b}))) == Approx(15.0).epsilon(1e-12));
}

TEST_CASE("far-apart solids are not merged and need no boolean", "[csg]") {
  auto a = box(vec3(0), vec3(1));
  auto b = box(vec3(5), vec3(6));
  auto parts = run(make(Op::union_op, {a, b}));
  REQUIRE(parts.size() == 1);  // one material
  CHECK(parts[0].mesh.triangle_count() == 24);
  CHECK(volume(parts) == Approx(2.0).epsilon(1e-15));
  // Differences with far-away solids leave the input untouched (same triangles).
  auto d = run(make(Op::difference, {a, b}));
  CHECK(d[0].mesh.triangle_count() == 12);
  CHECK(run(make(Op::intersection, {a, b})).empty());
  // An open surface on its own (no boolean) passes through.
  Mesh open = make_cube({1, 1, 1}, false);
  open.triangles.pop_back();
  CHECK(run(leaf(open))[0].mesh.triangle_count() == 11);
}

TEST_CASE("transforms fold into leaves, mirrors keep solids outward", "[csg]") {
  auto a = box(vec3(0), vec3(2));
  const mat4 mirror = glm::scale(mat4(1.0), vec3(-1, 1, 1));
  auto m = transformed(make(Op::union_op, {a}), mirror);
  auto parts = run(m);
  CHECK(volume(parts) == Approx(8.0));
  CHECK(parts[0].mesh.bounds().min.x == -2.0);
  // Mirrored operands in a boolean: [-2,0]x[0,2]^2 union [-1,1]x[0,2]^2.
  auto u = make(Op::union_op, {transformed(a, mirror), box(vec3(-1, 0, 0), vec3(1, 2, 2))});
  CHECK(volume(run(u)) == Approx(12.0).epsilon(1e-12));
  // Scale on a group applies to all children.
  auto s = transformed(make(Op::difference, {a, box(vec3(1), vec3(3))}), glm::scale(mat4(1.0), vec3(2)));
  CHECK(volume(run(s)) == Approx(7.0 * 8).epsilon(1e-12));
}

TEST_CASE("chained booleans stay exact", "[csg]") {
  auto A = box(vec3(0), vec3(2));
  auto B = box(vec3(1), vec3(3));
  auto C = box(vec3(0.5), vec3(1.5));
  auto D = box(vec3(0), vec3(1.5));
  // ((A u B) - C) n D = D - C = 1.5^3 - 1.
  auto chain = make(Op::intersection, {make(Op::difference, {make(Op::union_op, {A, B}), C}), D});
  CHECK(volume(run(chain)) == Approx(2.375).epsilon(1e-12));
  CHECK(volume(run(chain, true)) == Approx(2.375).epsilon(1e-12));

  // With a rotated cutter every new vertex is irrational; X n R and X - R still add up to X
  // to rounding because nothing is rounded before the end.
  const mat4 rot = glm::rotate(mat4(1.0), 0.5, vec3(1, 2, 3));
  auto R = transformed(leaf(make_cube({1.7, 1.3, 1.1}, true)), glm::translate(mat4(1.0), vec3(1.2, 1.1, 1.3)) * rot);
  auto X = make(Op::difference, {make(Op::union_op, {A, B}), sphere(0.8, 12, vec3(2, 2, 0.3))});
  const double vx = volume(run(X));
  const double vi = volume(run(make(Op::intersection, {X, R})));
  const double vd = volume(run(make(Op::difference, {X, R})));
  CHECK(vi > 0.5);
  CHECK(vd > 0.5);
  CHECK(vi + vd == Approx(vx).epsilon(1e-12));
  CHECK(vi <= 1.7 * 1.3 * 1.1 + 1e-12);
  CHECK(vi > 0.5 * 1.7 * 1.3 * 1.1);  // R lies mostly inside X
}

TEST_CASE("sphere booleans: union of two equal spheres vs the polyhedra", "[csg]") {
  const Mesh s = make_sphere(1, {24, 12, 2});
  const double vs = signed_volume(s);
  // Far apart: exactly twice; overlapping: less than twice, more than once.
  CHECK(volume(run(make(Op::union_op, {sphere(1, 24), sphere(1, 24, vec3(3, 0, 0))}))) == Approx(2 * vs).epsilon(1e-14));
  const double u = volume(run(make(Op::union_op, {sphere(1, 24), sphere(1, 24, vec3(1, 0, 0))})));
  const double i = volume(run(make(Op::intersection, {sphere(1, 24), sphere(1, 24, vec3(1, 0, 0))})));
  CHECK(u + i == Approx(2 * vs).epsilon(1e-12));  // inclusion-exclusion
  CHECK(i > 0.1 * vs);
  CHECK(i < 0.5 * vs);
  // The Nef path agrees.
  const double un = volume(run(make(Op::union_op, {sphere(1, 24), sphere(1, 24, vec3(1, 0, 0))}), true));
  CHECK(un == Approx(u).epsilon(1e-12));
}

TEST_CASE("materials: innermost wins, faces keep their input's material", "[csg]") {
  const Material red = colored(1, 0, 0), blue = colored(0, 0, 1), green = colored(0, 1, 0);
  auto cube = with_material(leaf(make_cube({2, 2, 2}, true), {"m.scad", 1, 1}, "cube"), red);
  auto ball = with_material(leaf(make_sphere(1.2, {16, 12, 2}), {"m.scad", 2, 1}, "sphere"), blue);

  auto diff = run(make(Op::difference, {cube, ball}));
  REQUIRE(diff.size() == 2);
  std::map<float, const Part*> by_red;
  for (const auto& p : diff) by_red[p.material.color.r] = &p;
  REQUIRE(by_red.count(1.0f));
  REQUIRE(by_red.count(0.0f));
  const Part& r = *by_red[1.0f];
  const Part& b = *by_red[0.0f];
  CHECK(r.material.color == red.color);
  CHECK(b.material.color == blue.color);
  // Red faces lie on the cube's surface, blue faces inside the ball, facing its centre (the
  // cavity walls are the sphere's faces reversed).
  for (const auto& p : r.mesh.positions) CHECK(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}) == Approx(1.0));
  for (std::size_t t = 0; t < b.mesh.triangle_count(); ++t) {
    const auto& tri = b.mesh.triangles[t];
    const vec3 c = (b.mesh.positions[tri.x] + b.mesh.positions[tri.y] + b.mesh.positions[tri.z]) / 3.0;
    CHECK(glm::length(c) <= 1.2);
    CHECK(glm::length(c) > 1.0);
    CHECK(glm::dot(b.mesh.face_normal(t), c) < 0);
  }
  // Volumes: (cube - ball) + (cube n ball) = cube.
  auto inter = run(make(Op::intersection, {cube, ball}));
  CHECK(volume(diff) + volume(inter) == Approx(8.0).epsilon(1e-12));
  CHECK(inter.size() == 2);
  // The Nef path attributes materials geometrically; same split of areas.
  auto diff_nef = run(make(Op::difference, {cube, ball}), true);
  REQUIRE(diff_nef.size() == 2);
  for (const auto& p : diff_nef)
    for (const auto& q : diff)
      if (p.material.color == q.material.color) CHECK(std::abs(signed_volume(p.mesh) - signed_volume(q.mesh)) < 1e-9);

  // A material on a group applies to children without their own; inner ones win.
  auto plain = box(vec3(5), vec3(6));
  auto g = with_material(make(Op::group, {cube, plain}, {"m.scad", 3, 1}, "color"), green);
  auto parts = run(g);
  REQUIRE(parts.size() == 2);
  int greens = 0, reds = 0;
  for (const auto& p : parts) {
    if (p.material.color == green.color) {
      ++greens;
      CHECK(p.loc.line == 3);
      CHECK(signed_volume(p.mesh) == Approx(1.0));
    }
    if (p.material.color == red.color) ++reds;
  }
  CHECK(greens == 1);
  CHECK(reds == 1);
  // Default material when nobody sets one.
  auto d = run(box(vec3(0), vec3(1)));
  REQUIRE(d.size() == 1);
  CHECK(d[0].material.color == Material{}.color);
}

TEST_CASE("invalid solids in booleans are GeometryErrors with the node's location", "[csg]") {
  // Two tetrahedra piercing each other in one mesh: closed, manifold, self-intersecting.
  Mesh bad;
  auto add_tet = [&](const vec3& o) {
    const auto base = static_cast<std::uint32_t>(bad.positions.size());
    for (const vec3& p : {vec3(0, 0, 0), vec3(2, 0, 0), vec3(0, 2, 0), vec3(0, 0, 2)}) bad.positions.push_back(o + p);
    for (const uvec3& t : {uvec3(0, 2, 1), uvec3(0, 1, 3), uvec3(0, 3, 2), uvec3(1, 2, 3)}) bad.triangles.push_back(t + uvec3(base));
  };
  add_tet(vec3(0));
  add_tet(vec3(0.5));
  auto cube = box(vec3(-1), vec3(1));
  auto poly = leaf(bad, {"bad.scad", 7, 3}, "polyhedron");
  try {
    run(make(Op::union_op, {cube, poly}, {"bad.scad", 6, 1}, "union"));
    FAIL("no error");
  } catch (const GeometryError& e) {
    CHECK(e.loc().file == "bad.scad");
    CHECK(e.loc().line == 7);
    CHECK(e.loc().column == 3);
    CHECK(e.message().find("polyhedron") != std::string::npos);
    CHECK(e.message().find("intersects itself") != std::string::npos);
  }
  // In a plain group the same mesh is drawn as it is, with a warning.
  Diagnostics d;
  auto parts = evaluate(make(Op::group, {cube, poly}), d);
  CHECK(d.count() == 1);
  CHECK(d.all()[0].loc.line == 7);
  std::size_t tris = 0;
  for (const auto& p : parts) tris += p.mesh.triangle_count();
  CHECK(tris == 12 + 8);

  // An open surface overlapping a solid in a group: drawn as it is, with a note.
  Mesh patch = make_cube({1, 1, 1}, false);
  patch.triangles.resize(10);
  Diagnostics dn;
  auto drawn = evaluate(make(Op::group, {cube, leaf(patch, {"p.scad", 4, 2}, "bezier_patch")}), dn);
  REQUIRE(dn.count() == 1);
  CHECK(dn.all()[0].severity == Diagnostic::Severity::note);
  CHECK(dn.all()[0].loc.line == 4);
  REQUIRE(drawn.size() == 1);
  CHECK(drawn[0].mesh.triangle_count() == 12 + 10);

  // An open mesh (one triangle missing).
  Mesh open = make_cube({1, 1, 1}, false);
  open.triangles.pop_back();
  try {
    run(make(Op::difference, {cube, leaf(open, {"open.scad", 3, 9}, "import")}));
    FAIL("no error");
  } catch (const GeometryError& e) {
    CHECK(e.loc().line == 3);
    CHECK(e.message().find("not closed") != std::string::npos);
  }
  // A degenerate triangle.
  Mesh flat = make_cube({1, 1, 1}, false);
  flat.positions.push_back(vec3(2, 0, 0));
  flat.positions.push_back(vec3(3, 0, 0));
  flat.triangles.push_back({0, 8, 9});
  CHECK_THROWS_AS(run(make(Op::union_op, {cube, leaf(flat)})), GeometryError);
}

TEST_CASE("inside-out input is reoriented with a warning", "[csg]") {
  Mesh inv = make_cube({2, 2, 2}, false);
  for (auto& t : inv.triangles) std::swap(t.y, t.z);
  Diagnostics d;
  auto parts = evaluate(make(Op::difference, {leaf(inv, {"i.scad", 1, 1}, "polyhedron"), box(vec3(1), vec3(3))}), d);
  CHECK(volume(parts) == Approx(7.0).epsilon(1e-12));
  REQUIRE(d.count() == 1);
  CHECK(d.all()[0].message.find("inside out") != std::string::npos);
}

TEST_CASE("non-manifold results fall back to Nef polyhedra", "[csg]") {
  // Two cubes sharing only an edge: their union is not a 2-manifold.
  const Mesh a = make_cube({1, 1, 1}, false);
  Mesh b = make_cube({1, 1, 1}, false);
  b.transform(glm::translate(mat4(1.0), vec3(1, 1, 0)));
  auto ea = cgal::from_mesh(a, 0, {}).solid;
  auto eb = cgal::from_mesh(b, 1, {}).solid;
  cgal::BooleanInfo info;
  auto u = cgal::boolean(ea, eb, cgal::BoolOp::union_op, false, {}, &info);
  CHECK(info.corefine_refused);
  CHECK(info.used_nef);
  CHECK(u.non_manifold());
  CHECK(cgal::volume(u) == Approx(2.0).epsilon(1e-14));
  auto rounded = cgal::to_meshes(u);
  REQUIRE(rounded.parts.size() == 2);  // materials 0 and 1 kept
  CHECK(rounded.self_intersections == 0);
  for (const auto& p : rounded.parts) CHECK(signed_volume(p.mesh) == Approx(1.0).epsilon(1e-14));

  // Chained on the non-manifold solid (Nef again): cut a slab off the top.
  auto slab = cgal::from_mesh(make_cube({3, 3, 0.5}, false), 2, {}).solid;
  auto cut = cgal::boolean(u, slab, cgal::BoolOp::difference, false, {}, &info);
  CHECK(info.used_nef);
  CHECK(cgal::volume(cut) == Approx(1.0).epsilon(1e-14));
  // ... and a manifold result returns to corefinement next time.
  auto bridge = cgal::from_mesh(make_cube({1, 1, 1}, false), 0, {}).solid;
  Mesh bm = make_cube({1, 1, 1}, false);
  bm.transform(glm::translate(mat4(1.0), vec3(1, 0, 0)));
  auto joined = cgal::boolean(u, cgal::from_mesh(bm, 0, {}).solid, cgal::BoolOp::union_op, false, {}, &info);
  CHECK(!joined.non_manifold());
  CHECK(cgal::volume(joined) == Approx(3.0).epsilon(1e-14));
  auto again = cgal::boolean(joined, bridge, cgal::BoolOp::difference, false, {}, &info);
  CHECK(!info.used_nef);
  CHECK(cgal::volume(again) == Approx(2.0).epsilon(1e-14));

  // A solid with a cavity (from corefinement) entering the Nef path keeps its cavity.
  Mesh inner = make_cube({1, 1, 1}, true);
  inner.transform(glm::translate(mat4(1.0), vec3(1)));
  auto hollow = cgal::boolean(cgal::from_mesh(make_cube({2, 2, 2}, false), 0, {}).solid,
                             cgal::from_mesh(inner, 0, {}).solid, cgal::BoolOp::difference, false, {}, &info);
  CHECK(!info.used_nef);
  CHECK(cgal::volume(hollow) == Approx(7.0).epsilon(1e-14));
  Mesh corner = make_cube({1, 1, 1}, false);
  corner.transform(glm::translate(mat4(1.0), vec3(2, 2, 0)));
  auto hc = cgal::boolean(hollow, cgal::from_mesh(corner, 0, {}).solid, cgal::BoolOp::union_op, false, {}, &info);
  CHECK(info.used_nef);
  CHECK(cgal::volume(hc) == Approx(8.0).epsilon(1e-14));
  auto hcut = cgal::boolean(hollow, cgal::from_mesh(make_cube({1.5, 1.5, 1.5}, false), 0, {}).solid,
                           cgal::BoolOp::intersection, true, {}, &info);
  CHECK(cgal::volume(hcut) == Approx(1.5 * 1.5 * 1.5 - 1).epsilon(1e-14));

  // Through evaluate: the same union, and its rounded output.
  auto parts = run(make(Op::union_op, {box(vec3(0), vec3(1)), box(vec3(1, 1, 0), vec3(2, 2, 1))}));
  CHECK(volume(parts) == Approx(2.0).epsilon(1e-14));
}

TEST_CASE("touching solids: regularized results", "[csg]") {
  auto a = box(vec3(0), vec3(1));
  auto b = box(vec3(1, 0, 0), vec3(2, 1, 1));
  for (bool nef : {false, true}) {
    INFO("force_nef " << nef);
    // Sharing a face: the intersection has no volume, so the regularized result is empty.
    CHECK(volume(run(make(Op::intersection, {a, b}), nef)) == Approx(0.0).margin(1e-15));
    CHECK(volume(run(make(Op::union_op, {a, b}), nef)) == Approx(2.0).epsilon(1e-14));
    CHECK(volume(run(make(Op::difference, {a, b}), nef)) == Approx(1.0).epsilon(1e-14));
  }
}

// A corner of one solid on a face of the other, inside the face. In the Nef polyhedron that
// face has the corner as an isolated vertex (a shalfloop facet cycle): CGAL's own conversion
// to triangles crashed on it (found by fuzz_csg). Corefinement's result has two vertices
// there, and the merge of coplanar faces took the face's away. Both paths must now keep the
// corner as a vertex of the face, so the solids meet at a shared vertex, not inside a
// triangle (which the rounding check counted as 6 intersections).
// An edge lying inside a face is a facet cycle of two in the Nef polyhedron, and was dropped
// the same way.
TEST_CASE("a corner or an edge touching the inside of a face, Nef path and corefinement", "[csg]") {
  // A tetrahedron with its apex at (1, 1, 1), the middle of the unit box's top face.
  Mesh apex_down;
  apex_down.positions = {{1, 1, 1}, {0, 0, 2}, {1, 2, 2}, {2, 0, 2}};
  apex_down.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {1, 3, 2}};
  const double tetra = 2.0 / 3.0;  // base area 2, height 1
  const auto cube = cgal::from_mesh(make_cube({2, 2, 1}, false), 0, {}).solid;
  const auto outside = cgal::from_mesh(apex_down, 0, {}).solid;
  // The same tetrahedron inside the box, its apex on the face x = 0.
  Mesh apex_left;
  apex_left.positions = {{0, 1, 0.5}, {1, 0.5, 0.25}, {1, 1.5, 0.25}, {1, 1, 0.75}};
  apex_left.triangles = {{0, 2, 1}, {0, 3, 2}, {0, 1, 3}, {1, 2, 3}};
  const auto inside = cgal::from_mesh(apex_left, 0, {}).solid;
  const double small = cgal::volume(inside);
  REQUIRE(small > 0);
  // A wedge standing on its edge (0.5, 1, 1)-(1.5, 1, 1) on the top face: a prism of section 0.5.
  Mesh wedge;
  wedge.positions = {{0.5, 1, 1}, {1.5, 1, 1}, {0.5, 0.5, 2}, {0.5, 1.5, 2}, {1.5, 0.5, 2}, {1.5, 1.5, 2}};
  wedge.triangles = {{0, 2, 3}, {1, 5, 4}, {0, 1, 4}, {0, 4, 2}, {0, 3, 5}, {0, 5, 1}, {2, 4, 5}, {2, 5, 3}};
  const auto on_edge = cgal::from_mesh(wedge, 0, {}).solid;
  struct Case {
    const char* what;
    cgal::ExactMesh result;
    double volume;
  };
  const Case cases[] = {
      {"union, apex on the top face", cgal::boolean(cube, outside, cgal::BoolOp::union_op, true, {}), 4 + tetra},
      {"difference, apex on the face x = 0", cgal::boolean(cube, inside, cgal::BoolOp::difference, true, {}), 4 - small},
      {"union, a wedge's edge on the top face", cgal::boolean(cube, on_edge, cgal::BoolOp::union_op, true, {}), 4.5},
      {"corefinement: union", cgal::boolean(cube, outside, cgal::BoolOp::union_op, false, {}), 4 + tetra},
      {"corefinement: the wedge", cgal::boolean(cube, on_edge, cgal::BoolOp::union_op, false, {}), 4.5},
      {"corefinement: difference", cgal::boolean(cube, inside, cgal::BoolOp::difference, false, {}), 4 - small},
  };
  for (const auto& c : cases) {
    INFO(c.what);
    CHECK(cgal::volume(c.result) == Approx(c.volume).epsilon(1e-14));
    const auto rounded = cgal::to_meshes(c.result);
    REQUIRE(rounded.parts.size() == 1);
    CHECK(closed_surface(rounded.parts[0].mesh));  // edges may have four triangles: balanced, not paired
    CHECK(rounded.self_intersections == 0);
  }
}

// Two prisms whose ridges cross at one point, (0, 0, 1): both paths split each ridge there,
// a vertex of the boolean's own that lies on a straight edge between two planes, so the merge
// of coplanar faces may take it away. It must keep both (the same exact point) or the other
// ridge would touch an edge inside it instead of meeting it at a vertex.
TEST_CASE("two ridges crossing at a point: the crossing stays a vertex of both", "[csg]") {
  Mesh ridge_x;  // along x, ridge up at y = 0, z = 1
  ridge_x.positions = {{-1, -1, 0}, {-1, 1, 0}, {-1, 0, 1}, {1, -1, 0}, {1, 1, 0}, {1, 0, 1}};
  ridge_x.triangles = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  Mesh ridge_y = ridge_x;  // along y, upside down on top: ridge down at x = 0, z = 1
  ridge_y.transform(glm::translate(mat4(1.0), vec3(0, 0, 2)) * glm::rotate(mat4(1.0), kPi / 2, vec3(0, 0, 1)) *
                    glm::scale(mat4(1.0), vec3(1, 1, -1)));
  for (auto& t : ridge_y.triangles) std::swap(t[1], t[2]);  // the mirror turned it inside out
  for (auto& p : ridge_y.positions) p = glm::round(p);      // the turn's rounding (cos 90 degrees)
  const auto a = cgal::from_mesh(ridge_x, 0, {}).solid;
  const auto b = cgal::from_mesh(ridge_y, 0, {}).solid;
  REQUIRE(cgal::volume(a) == Approx(2.0));
  REQUIRE(cgal::volume(b) == Approx(2.0));
  for (bool force_nef : {false, true}) {
    INFO((force_nef ? "Nef" : "corefinement"));
    const auto joined = cgal::boolean(a, b, cgal::BoolOp::union_op, force_nef, {});
    CHECK(cgal::volume(joined) == Approx(4.0).epsilon(1e-14));
    const auto rounded = cgal::to_meshes(joined);
    REQUIRE(rounded.parts.size() == 1);
    CHECK(closed_surface(rounded.parts[0].mesh));
    CHECK(rounded.self_intersections == 0);
    int at_crossing = 0;
    for (const auto& p : rounded.parts[0].mesh.positions) at_crossing += p == vec3(0, 0, 1);
    CHECK(at_crossing >= 1);
  }
}

// OpenSCAD's issue 802: a polyhedron whose unused points (21 copies of [0, 0, 0]) became
// vertices without a face. CGAL's volume_connected_components, inside orient_to_bound_a_volume,
// reads the face of every vertex's halfedge and crashed on them (SIGSEGV in a release build).
TEST_CASE("a polyhedron's unused points are ignored", "[csg]") {
  Mesh m = make_cube({1, 1, 1}, false);
  m.positions.push_back(vec3(5, 5, 5));  // no triangle uses it
  m.positions.push_back(vec3(0, 0, 0));  // nor this second copy of a corner
  const auto r = cgal::from_mesh(m, 0, {});
  CHECK(!r.reoriented);
  CHECK(cgal::volume(r.solid) == 1.0);
  const auto parts = run(make(Op::union_op, {leaf(m, {}, "polyhedron"), box(vec3(0.5), vec3(1.5))}));
  CHECK(volume(parts) == Approx(2 - 0.125).epsilon(1e-14));
}

namespace {

Mesh moved(Mesh m, const vec3& by) {
  m.transform(glm::translate(mat4(1.0), by));
  return m;
}

Mesh joined(Mesh a, const Mesh& b) {
  a.append(b);
  return a;
}

std::string from_mesh_error(const Mesh& m) {
  try {
    cgal::from_mesh(m, 0, {"polyhedron", {}});
  } catch (const GeometryError& e) {
    return e.message();
  }
  return "no error";
}

}  // namespace

// OpenSCAD's issue 591: one mesh whose closed shells touch at an edge or a vertex (two squares
// extruded to one edge, tangent circles, cubes meeting at a corner) is no 2-manifold, but it
// bounds a solid: the Nef polyhedron of its shells, as a boolean's non-manifold result.
TEST_CASE("closed shells touching at an edge or a vertex in one mesh bound a solid", "[csg]") {
  const Mesh cube = make_cube({1, 1, 1}, false);
  const Mesh cutter = make_cube({1, 1, 1}, false);
  for (const vec3& offset : {vec3(1, 1, 0), vec3(1, 1, 1)}) {  // sharing an edge, a corner
    INFO("second cube at " << offset.x << " " << offset.y << " " << offset.z);
    const Mesh m = joined(cube, moved(cube, offset));
    auto r = cgal::from_mesh(m, 3, {});
    CHECK(!r.reoriented);
    CHECK(r.solid.non_manifold());
    CHECK(cgal::volume(r.solid) == 2.0);
    Mesh inside_out = m;
    for (auto& t : inside_out.triangles) std::swap(t.y, t.z);
    const auto flipped = cgal::from_mesh(inside_out, 3, {});
    CHECK(flipped.reoriented);
    CHECK(cgal::volume(flipped.solid) == 2.0);
    // A boolean with it (the Nef path), rounded to a closed surface of the input's material.
    const auto cut = cgal::boolean(r.solid, cgal::from_mesh(moved(cutter, vec3(0.5)), 3, {}).solid,
                                  cgal::BoolOp::difference, false, {});
    CHECK(cgal::volume(cut) == 1.75);
    const auto rounded = cgal::to_meshes(cut);
    CHECK(rounded.self_intersections == 0);
    REQUIRE(rounded.parts.size() == 1);
    CHECK(rounded.parts[0].material == 3);
    CHECK(closed_surface(rounded.parts[0].mesh, welded_ids(rounded.parts[0].mesh)));
  }
  // Nested shells alternate: a hollow cube (its cavity wound inward) with a cube on its edge.
  Mesh cavity = moved(cube, vec3(0.5));
  for (auto& t : cavity.triangles) std::swap(t.y, t.z);
  const Mesh big = make_cube({2, 2, 2}, false);
  const auto hollow = cgal::from_mesh(joined(joined(big, cavity), moved(big, vec3(2, 2, 0))), 0, {});
  CHECK(!hollow.reoriented);
  CHECK(cgal::volume(hollow.solid) == 8.0 - 1.0 + 8.0);

  // Issue 591's extrusion: two squares scaled to one edge at the top, then cut.
  Polygon2d squares;
  squares.outlines = {{{0.5, -0.5}, {1.5, -0.5}, {1.5, 0.5}, {0.5, 0.5}},
                      {{-1.5, -0.5}, {-0.5, -0.5}, {-0.5, 0.5}, {-1.5, 0.5}}};
  squares.sanitized = true;
  LinearExtrude wedge;
  wedge.height = 3;
  wedge.scale_x = 0;
  const auto parts = run(make(Op::difference, {leaf(linear_extrude(squares, wedge), {}, "linear_extrude"),
                                               box(vec3(-1, -1, 1.5), vec3(1, 1, 3.5))}));
  CHECK(volume(parts) == Approx(2.25).epsilon(1e-14));
  // Left alone, it is exported as it is.
  CHECK(volume(run(leaf(linear_extrude(squares, wedge)))) == Approx(3.0).epsilon(1e-14));
}

TEST_CASE("touching shells that are no solid are GeometryErrors", "[csg]") {
  const Mesh cube = make_cube({1, 1, 1}, false);
  const Mesh pair = joined(cube, moved(cube, vec3(1, 1, 0)));
  // A third cube crossing the first.
  CHECK_THAT(from_mesh_error(joined(pair, moved(cube, vec3(0.5)))), Catch::Contains("intersects itself"));
  // A triangle repeated: three triangles at each of its edges.
  Mesh repeated = cube;
  repeated.triangles.push_back(repeated.triangles.front());
  CHECK_THAT(from_mesh_error(repeated), Catch::Contains("repeated triangle"));
  // Open.
  Mesh open = pair;
  open.triangles.pop_back();
  CHECK_THAT(from_mesh_error(open), Catch::Contains("not closed (3 edges"));
  // One shell meeting itself: a square with a triangular hole that shares one of its corners.
  Polygon2d pinched;
  pinched.outlines = {{{0, 0}, {3, 0}, {3, 3}, {0, 3}, {0, 1.5}}, {{0, 1.5}, {1, 2}, {1, 1}}};
  pinched.sanitized = true;
  CHECK_THAT(from_mesh_error(linear_extrude(pinched, LinearExtrude{})), Catch::Contains("meets itself"));
}

TEST_CASE("self-intersection count of a double mesh", "[csg]") {
  CHECK(cgal::count_self_intersections(make_cube({1, 1, 1}, false)) == 0);
  CHECK(cgal::count_self_intersections(make_sphere(1, {16, 12, 2})) == 0);
  Mesh two = make_cube({1, 1, 1}, false);
  Mesh other = make_cube({1, 1, 1}, false);
  other.transform(glm::translate(mat4(1.0), vec3(0.5)));
  two.append(other);
  CHECK(cgal::count_self_intersections(two) > 0);
  // Two cubes sharing an edge (welded vertices) touch but do not cross.
  Mesh edge = make_cube({1, 1, 1}, false);
  Mesh e2 = make_cube({1, 1, 1}, false);
  e2.transform(glm::translate(mat4(1.0), vec3(1, 1, 0)));
  edge.append(e2);
  CHECK(cgal::count_self_intersections(edge) == 0);
}

TEST_CASE("benchmark: union of two $fn=100 spheres", "[.benchmark]") {
  auto a = sphere(1, 100);
  auto b = sphere(1, 100, vec3(0.5, 0.3, 0.2));
  for (bool nef : {false, true}) {
    const auto t0 = std::chrono::steady_clock::now();
    auto parts = run(make(Op::union_op, {a, b}), nef);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::size_t tris = 0;
    for (const auto& p : parts) tris += p.mesh.triangle_count();
    std::cout << (nef ? "nef         " : "corefinement") << ": " << s << " s, " << tris << " triangles, volume "
              << volume(parts) << "\n";
  }
}
