// The CSG trees, appearances, cameras and lights that scene files produce; include/use.
#include "lang_test_util.h"
#include "test_util.h"

#include "r3d/image/color.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

using namespace r3d;
using r3d::test::error_of;
using r3d::test::eval_scad;
using r3d::test::write_file;

namespace {

csg::NodePtr root_of(const std::string& src) { return eval_scad(src).root; }

// World position of a leaf's first vertex (the transforms folded).
vec3 first_vertex(const csg::NodePtr& leaf, const mat4& parent = mat4(1.0)) {
  return vec3(parent * leaf->transform * vec4(leaf->mesh->positions.front(), 1.0));
}


}  // namespace

TEST_CASE("geometry: primitives become leaves tessellated by $fn/$fa/$fs", "[lang][geometry]") {
  auto n = root_of("sphere(r = 1, $fn = 8);");
  REQUIRE(n->op == csg::Op::leaf);
  CHECK(n->name == "sphere");
  CHECK(n->mesh->positions.size() == 32);  // 4 rings of 8 (OpenSCAD)
  CHECK(n->loc.str() == "test.scad:1:1");
  n = root_of("$fn = 6; cylinder(h = 2, r = 1);");
  CHECK(n->mesh->positions.size() == 12);
  n = root_of("cylinder(h = 2, d = 20);");  // $fa/$fs: r = 10 gives 30 fragments
  CHECK(n->mesh->positions.size() == 60);
  n = root_of("module m() sphere(1); m($fn = 5);");
  CHECK(n->mesh->positions.size() == 15);
  n = root_of("cube([1, 2, 3], center = true);");
  CHECK(n->mesh->bounds().min == vec3(-0.5, -1, -1.5));
  n = root_of("cube(2);");
  CHECK(n->mesh->bounds().max == vec3(2, 2, 2));
  n = root_of("cube(1, center = 1);");  // OpenSCAD: only a bool centres
  CHECK(n->mesh->bounds().min == vec3(0, 0, 0));
  n = root_of("polyhedron(points = [[0,0,0],[1,0,0],[0,1,0],[0,0,1]], faces = [[0,1,2],[0,3,1],[0,2,3],[1,3,2]]);");
  CHECK(n->mesh->triangles.size() == 4);
}

TEST_CASE("geometry: cylinder argument rules", "[lang][geometry]") {
  Diagnostics d;
  auto n = eval_scad("cylinder(10, 5, $fn = 4);", {}, &d).root;  // h, r1 (r2 stays 1)
  auto b = n->mesh->bounds();
  CHECK(b.max.z == 10);
  CHECK(b.max.x == Approx(5));
  n = eval_scad("cylinder(h = 1, r = 2, d = 8, $fn = 4);", {}, &d).root;
  CHECK(n->mesh->bounds().max.x == Approx(4));
  REQUIRE(d.count() == 1);
  CHECK(d.all()[0].message == "Ignoring radius variable 'r' as diameter 'd' is defined too.");
}

TEST_CASE("geometry: transforms fold into node matrices", "[lang][geometry]") {
  auto n = root_of("translate([1, 2, 3]) cube(1);");
  CHECK(first_vertex(n) == vec3(1, 2, 3));
  n = root_of("translate([1, 2]) cube(1);");
  CHECK(first_vertex(n) == vec3(1, 2, 0));
  // rotate([x, y, z]) = Rz * Ry * Rx, exact at right angles.
  const vec4 origin(0, 0, 0, 1);
  n = root_of("rotate([90, 0, 0]) translate([0, 1, 0]) cube(0.5);");
  CHECK(vec3(n->transform * origin) == vec3(0, 0, 1));
  n = root_of("rotate([0, 90, 90]) translate([1, 0, 0]) cube(0.5);");
  CHECK(vec3(n->transform * origin) == vec3(0, 0, -1));
  n = root_of("rotate(90) translate([1, 0, 0]) cube(0.5);");
  CHECK(vec3(n->transform * origin) == vec3(0, 1, 0));
  n = root_of("rotate(a = 180, v = [1, 1, 0]) translate([1, 0, 0]) cube(0.5);");
  vec3 p = vec3(n->transform * origin);
  CHECK(p.x == Approx(0).margin(1e-12));
  CHECK(p.y == Approx(1));
  n = root_of("mirror([1, 0, 0]) translate([2, 0, 0]) cube(1);");
  CHECK(vec3(n->transform * origin) == vec3(-2, 0, 0));
  n = root_of("scale([2, 3]) cube(1);");
  CHECK(vec3(n->transform * vec4(1, 1, 1, 1)) == vec3(2, 3, 1));
  n = root_of("scale(2) cube(1);");
  CHECK(vec3(n->transform * vec4(1, 1, 1, 1)) == vec3(2, 2, 2));
  n = root_of("multmatrix([[1, 0, 0, 5], [0, 1, 0, 6], [0, 0, 1, 7]]) cube(1);");
  CHECK(vec3(n->transform * vec4(0, 0, 0, 1)) == vec3(5, 6, 7));
  n = root_of("resize([4, 0, 0], auto = true) cube([2, 1, 1]);");
  CHECK(vec3(n->transform * vec4(2, 1, 1, 1)) == vec3(4, 2, 2));
  n = root_of("resize([4, 6, 8]) translate([1, 1, 1]) cube([2, 1, 1]);");
  CHECK(vec3(n->transform * vec4(2, 1, 1, 1)) == vec3(6, 12, 16));
}

TEST_CASE("geometry: booleans, groups and modifiers", "[lang][geometry]") {
  auto n = root_of("difference() { cube(2); sphere(1); cylinder(); }");
  REQUIRE(n->op == csg::Op::difference);
  REQUIRE(n->children.size() == 3);
  CHECK(n->children[0]->name == "cube");
  n = root_of("union() { cube(); if (false) sphere(); }");  // one child: the child itself
  CHECK(n->op == csg::Op::leaf);
  n = root_of("difference() { echo(\"x\"); sphere(); cube(); }");  // echo makes no geometry
  REQUIRE(n->op == csg::Op::difference);
  CHECK(n->children[0]->name == "sphere");
  n = root_of("intersection_for (i = [0, 1]) translate([i, 0, 0]) cube(2);");
  REQUIRE(n->op == csg::Op::intersection);
  CHECK(n->children.size() == 2);
  n = root_of("for (i = [0:2]) translate([i, 0, 0]) cube();");
  REQUIRE(n->op == csg::Op::group);
  CHECK(n->children.size() == 3);
  n = root_of("cube(); *sphere(); %cylinder(); #translate([5, 0, 0]) cube();");
  REQUIRE(n->op == csg::Op::group);
  CHECK(n->children.size() == 2);  // '%' and '*' are not part of the result
  auto r = eval_scad("cube(); %sphere(); translate([3, 0, 0]) !cylinder(); echo(\"still\");");
  CHECK(r.root->name == "cylinder");  // '!' makes that subtree the result
  CHECK(r.background.size() == 1);
  CHECK(r.echo.size() == 1);
  n = root_of("echo(\"nothing\");");
  CHECK(n->op == csg::Op::group);
  CHECK(n->children.empty());
}

TEST_CASE("geometry: color() and material() set the appearance", "[lang][geometry]") {
  auto n = root_of("color(\"red\") cube();");
  REQUIRE(n->material);
  CHECK(n->material->color == glm::vec4(1, 0, 0, 1));
  n = root_of("color([1, 0.5, 0], 0.25) cube();");
  CHECK(n->material->color.g == Approx(srgb_to_linear(0.5f)));  // OpenSCAD colours are sRGB
  CHECK(n->material->color.a == 0.25f);
  n = root_of("color(\"#f00\") cube();");
  CHECK(n->material->color == glm::vec4(1, 0, 0, 1));
  n = root_of("material(specular = 0.9, shininess = 8, shading = \"flat\") color(\"blue\") cube();");
  REQUIRE(n->material);
  CHECK(n->material->color == glm::vec4(0, 0, 1, 1));  // colour only: the material stays
  CHECK(n->material->specular == 0.9f);
  CHECK(n->material->shininess == 8.0f);
  CHECK(n->material->lighting == Lighting::flat);
  n = root_of("color(\"lime\") material(diffuse = 0.2) cube();");
  CHECK(n->material->color == glm::vec4(0, 1, 0, 1));
  CHECK(n->material->diffuse == 0.2f);
  CHECK(error_of("material(shading = \"shiny\") cube();").find("shading must be") != std::string::npos);
}

TEST_CASE("geometry: camera() and light() statements", "[lang][geometry]") {
  auto r = eval_scad("camera(eye = [10, -10, 5], center = [0, 0, 1], fov = 30, projection = \"parallel\");\n"
                     "light(direction = [1, 1, 1], color = [1, 1, 1], intensity = 0.5, shadows = false);\n"
                     "light(position = [0, 0, 10]);\ncube();");
  REQUIRE(r.camera);
  CHECK(r.camera->eye == vec3(10, -10, 5));
  CHECK(r.camera->center == vec3(0, 0, 1));
  CHECK(r.camera->fov == 30);
  CHECK(r.camera->projection == Projection::parallel);
  REQUIRE(r.lights.size() == 2);
  CHECK(r.lights[0].kind == Light::Kind::directional);
  CHECK(r.lights[0].intensity == 0.5);
  CHECK_FALSE(r.lights[0].shadows);
  CHECK(r.lights[1].kind == Light::Kind::point);
  CHECK(r.lights[1].position == vec3(0, 0, 10));
  CHECK(r.root->name == "cube");
  CHECK(error_of("light();") == "test.scad:1:1: error: light() needs direction=[x, y, z] or position=[x, y, z]");
  CHECK(error_of("camera(eye = [1, 2]);").empty());  // a 2-vector is [x, y, 0] as elsewhere
}

TEST_CASE("geometry: include and use with OpenSCAD's search rules", "[lang][geometry]") {
  r3d::test::TempDir dir;
  std::filesystem::create_directories(dir.path() / "lib");
  std::filesystem::create_directories(dir.path() / "sys");
  write_file(dir.file("lib/shapes.scad"), "size = 3;\nmodule box() cube(size);\nfunction twice(x) = 2 * x;\necho(\"lib top\");\n");
  write_file(dir.file("sys/extra.scad"), "include <../lib/shapes.scad>\nmodule pin() cylinder(h = size);\n");
  write_file(dir.file("main.scad"),
        "use <lib/shapes.scad>\ninclude <extra.scad>\necho(twice(size));\nbox();\npin();\n");
  lang::EvalOptions o;
  o.library_paths = {dir.file("sys")};
  o.use_openscadpath = false;
  Diagnostics d;
  auto r = lang::evaluate_file(dir.file("main.scad"), o, d);
  // use: modules and functions only (its echo does not run); include: everything.
  CHECK(r.echo == std::vector<std::string>{"ECHO: \"lib top\"", "ECHO: 6"});
  REQUIRE(r.root->op == csg::Op::group);
  CHECK(r.root->children.size() == 2);  // box() and pin(); echo makes no geometry
  // use does not import variables.
  write_file(dir.file("bad.scad"), "use <lib/shapes.scad>\necho(size);\n");
  try {
    lang::evaluate_file(dir.file("bad.scad"), o, d);
    FAIL("no error");
  } catch (const EvalError& e) {
    CHECK(e.message() == "unknown variable 'size'");
  }
  write_file(dir.file("missing.scad"), "include <nowhere.scad>\n");
  CHECK_THROWS_AS(lang::evaluate_file(dir.file("missing.scad"), o, d), IoError);
  write_file(dir.file("cycle.scad"), "include <cycle.scad>\n");
  CHECK_THROWS_WITH(lang::evaluate_file(dir.file("cycle.scad"), o, d), Catch::Contains("include cycle"));
  CHECK_THROWS_AS(lang::evaluate_file(dir.file("does-not-exist.scad"), o, d), IoError);
}

TEST_CASE("geometry: 2D coordinates past the clipping grid's range are a located error", "[lang][geometry]") {
  // Clipper works on a 1/65536 grid of 64-bit integers; a larger coordinate once reached an
  // undefined float-to-integer conversion (found by fuzz_eval).
  const std::string clip = error_of("linear_extrude(1) intersection() { square(6); rotate(30) square(6e55); }\n");
  CHECK_THAT(clip, Catch::Contains("test.scad:1:19") && Catch::Contains("too large for polygon clipping"));
  const std::string big = error_of("linear_extrude(1) difference() { square(6); square(1e14); }\n");
  CHECK_THAT(big, Catch::Contains("test.scad:1:") && Catch::Contains("too large"));
  CHECK_THAT(error_of("linear_extrude(1) offset(1) square(1e300);\n"), Catch::Contains("test.scad:1:") && Catch::Contains("too large"));
  CHECK_THAT(error_of("linear_extrude(1) minkowski() { square(1); square(1e300); }\n"),
             Catch::Contains("test.scad:1:") && Catch::Contains("too large"));
  CHECK_THAT(error_of("linear_extrude(1) polygon([[0, 0], [1e300, 0], [0, 1]]);\n"),
             Catch::Contains("test.scad:1:") && Catch::Contains("too large"));
  CHECK(error_of("linear_extrude(1) difference() { square(6); square(1e13); }\n").empty());  // within range
}

TEST_CASE("geometry: an offset past the clipping grid's range is a located error", "[lang][geometry]") {
  CHECK_THAT(error_of("linear_extrude(1) offset(delta = 1e300) square(1);\n"),
             Catch::Contains("test.scad:1:19") && Catch::Contains("too large for offset()"));
  CHECK(error_of("linear_extrude(1) offset(delta = 1e6) square(1);\n").empty());
}
