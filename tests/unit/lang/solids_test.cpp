// hull(), minkowski(), surface(), import() and the DXF functions from scene text: the leaves
// they make, their volumes, and their errors.
#include "lang_test_util.h"
#include "test_meshes.h"
#include "test_util.h"

#include "r3d/csg/evaluate.h"
#include "r3d/io/image_io.h"
#include "r3d/io/mesh_io.h"
#include "r3d/modeling/primitives.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace r3d;
using r3d::test::error_of;
using r3d::test::eval_scad;
using r3d::test::write_file;
using r3d::test::signed_volume;
using r3d::test::TempDir;

namespace {


double volume_of(const std::string& src, const std::string& file = "test.scad") {
  Diagnostics d;
  auto r = lang::evaluate_source(src, file, {}, d);
  double v = 0;
  for (const auto& p : csg::evaluate(r.root, d)) v += signed_volume(p.mesh);
  return v;
}

// A minimal DXF (ENTITIES only) from (code, value) pairs.
std::string dxf(const std::vector<std::pair<int, std::string>>& entities) {
  std::string s = "  0\nSECTION\n  2\nENTITIES\n";
  for (const auto& [c, v] : entities) s += std::to_string(c) + "\n" + v + "\n";
  return s + "  0\nENDSEC\n  0\nEOF\n";
}

std::vector<std::pair<int, std::string>> line(const char* layer, double x1, double y1, double x2, double y2) {
  return {{0, "LINE"}, {8, layer}, {10, std::to_string(x1)}, {20, std::to_string(y1)}, {30, "0"},
          {11, std::to_string(x2)}, {21, std::to_string(y2)}, {31, "0"}};
}

template <class... T>
std::vector<std::pair<int, std::string>> cat(T... parts) {
  std::vector<std::pair<int, std::string>> out;
  (out.insert(out.end(), parts.begin(), parts.end()), ...);
  return out;
}

double area_of(const Polygon2d& p) {  // even-odd filled, outlines not nested here
  double a = 0;
  for (const auto& o : p.outlines) a += std::abs(signed_area(o));
  return a;
}

}  // namespace

TEST_CASE("solids: hull() of 3D children is one closed leaf", "[lang][solids]") {
  auto n = eval_scad("hull() { cube(2); translate([4, 0, 0]) cube(2); }").root;
  REQUIRE(n->op == csg::Op::leaf);
  CHECK(n->name == "hull");
  CHECK(signed_volume(*n->mesh) == Approx(6 * 2 * 2));
  // A difference child is evaluated first: the hull of what is left.
  CHECK(volume_of("hull() difference() { cube(4); cube([4, 4, 2]); }") == Approx(32));
  // Nothing to hull, or points in one plane: nothing.
  CHECK(volume_of("hull();") == 0);
  CHECK(volume_of("hull() polyhedron(points = [[0,0,0],[1,0,0],[0,1,0]], faces = [[0,1,2]]);") == 0);
}

TEST_CASE("solids: hull() and minkowski() of 2D shapes", "[lang][solids]") {
  auto n = eval_scad("hull() { square(2); translate([4, 0]) square(2); translate([0, 5]) circle(1, $fn = 4); }").root;
  REQUIRE(n);
  REQUIRE(n->shape);
  REQUIRE(n->shape->outlines.size() == 1);
  // (0,0) (6,0) (6,2) (0,6) (-1,5): by the shoelace formula 27.
  CHECK(signed_area(n->shape->outlines[0]) == Approx(27));
  // Square + square: sizes add; a square with a hole + a small square: the hole shrinks.
  n = eval_scad("minkowski() { square([4, 3]); square(1, center = true); }").root;
  REQUIRE(n->shape);
  CHECK(signed_area(n->shape->outlines.at(0)) == Approx(5 * 4));
  n = eval_scad("minkowski() { difference() { square(10); translate([3, 3]) square(4); } square(1, center = true); }").root;
  REQUIRE(n->shape);
  REQUIRE(n->shape->outlines.size() == 2);
  double area = 0;
  for (const auto& o : n->shape->outlines) area += signed_area(o);  // the hole is clockwise
  CHECK(area == Approx(11 * 11 - 3 * 3));
  // An L (non-convex) + a square: the union of the grown arms.
  n = eval_scad("minkowski() { union() { square([10, 2]); square([2, 8]); } square(2, center = true); }").root;
  area = 0;
  for (const auto& o : n->shape->outlines) area += signed_area(o);
  CHECK(area == Approx(12 * 4 + 4 * 6));
}

TEST_CASE("solids: minkowski() convex and non-convex", "[lang][solids]") {
  CHECK(volume_of("minkowski() { cube([2, 3, 4]); cube(2, center = true); }") == Approx(4 * 5 * 6));
  // An L (a union: non-convex) with a cube.
  CHECK(volume_of("minkowski() { union() { cube([10, 2, 2]); cube([2, 8, 2]); } cube(2, center = true); }") ==
        Approx(12 * 4 * 4 + 4 * 6 * 4));
  auto n = eval_scad("minkowski() cube(3);").root;  // one child: itself
  REQUIRE(n);
  CHECK(n->name == "cube");
}

TEST_CASE("solids: surface() of a .dat height map as OpenSCAD builds it", "[lang][solids]") {
  TempDir dir;
  write_file(dir.file("h.dat"), "# comment\n1 2 3\n4 5 6.5\n");
  // Measured on OpenSCAD 2021.01's STL: base at min(0, lowest - 1) = 0; each cell is four
  // triangles around the mean of its corners, so the volume is the mean-corner rule.
  const double cell1 = (1 + 2 + 4 + 5) / 4.0, cell2 = (2 + 3 + 5 + 6.5) / 4.0;
  auto n = eval_scad("surface(\"" + dir.file("h.dat") + "\");").root;
  REQUIRE(n);
  CHECK(n->mesh->bounds().min == vec3(0, 0, 0));
  CHECK(n->mesh->bounds().max == vec3(2, 1, 6.5));
  CHECK(signed_volume(*n->mesh) == Approx(cell1 + cell2));
  CHECK(analyze_topology(*n->mesh).closed);
  n = eval_scad("surface(\"" + dir.file("h.dat") + "\", center = true);").root;
  CHECK(n->mesh->bounds().min == vec3(-1, -0.5, 0));
  // Negative values lower the base to the lowest - 1.
  write_file(dir.file("n.dat"), "-3 6 7\n8 9 10\n");
  n = eval_scad("surface(\"" + dir.file("n.dat") + "\");").root;
  CHECK(n->mesh->bounds().min.z == -4);
  // Relative to the scene file; missing files and bad numbers are errors at the call.
  write_file(dir.file("main.scad"), "surface(\"h.dat\");");
  CHECK(volume_of("surface(\"h.dat\");", dir.file("main.scad")) == Approx(cell1 + cell2));
  CHECK(error_of("\n  surface(\"missing.dat\");").find("test.scad:2:3: error: cannot open the surface file") == 0);
  write_file(dir.file("bad.dat"), "1 2\n3 x\n");
  CHECK(error_of("surface(\"" + dir.file("bad.dat") + "\");").find("bad.dat:2: 'x' is not a number") !=
        std::string::npos);
}

TEST_CASE("solids: surface() of a PNG uses luminance 0..100", "[lang][solids]") {
  // A 2x2 grey 8-bit PNG (0 and 255 on the diagonals); sRGB encoding keeps 0 and 1 exact.
  TempDir dir;
  Image img(2, 2, 1, 0.0f);
  img.at(1, 0, 0) = 1.0f;  // top right white
  img.at(0, 1, 0) = 1.0f;  // bottom left white
  write_image(img, dir.file("g.png"));
  auto n = eval_scad("surface(\"" + dir.file("g.png") + "\");").root;
  REQUIRE(n);
  // Heights 0 and 100, base -1: one cell whose mean corner is 50, plus the base slab.
  CHECK(n->mesh->bounds().min.z == -1);
  CHECK(n->mesh->bounds().max.z == Approx(100));
  CHECK(signed_volume(*n->mesh) == Approx(51));
}

TEST_CASE("solids: import() of STL, OFF, OBJ and PLY meshes", "[lang][solids]") {
  TempDir dir;
  Mesh cube = make_cube(vec3(2, 3, 4), false);
  for (const char* ext : {".stl", ".off", ".obj", ".ply"}) {
    const std::string f = dir.file(std::string("c") + ext);
    write_mesh(cube, f);
    INFO(ext);
    CHECK(volume_of("import(\"" + f + "\");") == Approx(24));
    CHECK(volume_of("difference() { import(\"" + f + "\"); cube(1); }") == Approx(23));
  }
  // Relative to the importing file.
  CHECK(volume_of("import(\"c.stl\");", dir.file("main.scad")) == Approx(24));
  // OFF as OpenSCAD writes it: the counts on the header line, polygon faces.
  write_file(dir.file("t.off"), "OFF 5 5 0\n0 0 0\n2 0 0\n2 2 0\n0 2 0\n1 1 3\n4 0 3 2 1\n3 0 1 4\n3 1 2 4\n3 2 3 4\n3 3 0 4\n");
  CHECK(volume_of("import(\"" + dir.file("t.off") + "\");") == Approx(4.0));  // 2 * 2 * 3 / 3
  write_file(dir.file("bad.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  CHECK(error_of("import(\"" + dir.file("bad.off") + "\");").find("bad.off:6:7: error: bad vertex index in a face\nnote: imported at test.scad:1:1") != std::string::npos);
  write_file(dir.file("x.3mf"), "not read");
  CHECK(error_of("import(\"" + dir.file("x.3mf") + "\");").find("cannot read '.3mf' files") != std::string::npos);
  CHECK(error_of("import(\"nope.stl\");").find("test.scad:1:1: error: cannot open the imported file") == 0);
  // An open mesh: drawn with a warning, a clear error in a boolean.
  Mesh open = cube;
  open.triangles.pop_back();
  write_mesh(open, dir.file("open.stl"));
  Diagnostics d;
  auto r = eval_scad("import(\"" + dir.file("open.stl") + "\");", {}, &d);
  REQUIRE(r.root);
  CHECK(d.count() == 1);
  try {
    Diagnostics d2;
    auto r2 = eval_scad("difference() { import(\"" + dir.file("open.stl") + "\"); cube(1); }", {}, &d2);
    csg::evaluate(r2.root, d2);
    FAIL("no error");
  } catch (const GeometryError& e) {
    CHECK(e.formatted().find("test.scad:1:16") != std::string::npos);
    CHECK(std::string(e.what()).find("not closed") != std::string::npos);
  }
  // Two cubes sharing an edge, as render3d exports their union: closed though not a manifold,
  // so no warning, and booleans take it.
  Mesh pair = cube;
  const Mesh moved = make_cube(vec3(2, 3, 4), false);
  const auto base = std::uint32_t(pair.positions.size());
  for (const vec3& p : moved.positions) pair.positions.push_back(p + vec3(2, 3, 0));
  for (const uvec3& t : moved.triangles) pair.triangles.push_back(t + uvec3(base));
  write_mesh(welded(pair), dir.file("pair.stl"));
  Diagnostics d3;
  REQUIRE(eval_scad("import(\"" + dir.file("pair.stl") + "\");", {}, &d3).root);
  for (const Diagnostic& w : d3.all()) UNSCOPED_INFO(w.formatted());
  CHECK(d3.count() == 0);
  CHECK(volume_of("difference() { import(\"" + dir.file("pair.stl") + "\"); cube(1); }") == Approx(47));
}

TEST_CASE("solids: import() of DXF lines, polylines, circles and layers", "[lang][solids]") {
  TempDir dir;
  // A 10 x 10 square of four LINEs on layer "a", a closed LWPOLYLINE triangle on "b", a
  // circle on "c" with $fn = 4 (a square of diagonal 2: area 2).
  auto entities = cat(line("a", 0, 0, 10, 0), line("a", 10, 0, 10, 10), line("a", 10, 10, 0, 10),
                      line("a", 0, 10.0004, 0, 0),  // within 0.001: joined
                      std::vector<std::pair<int, std::string>>{{0, "LWPOLYLINE"}, {8, "b"}, {90, "3"}, {70, "1"},
                                                               {10, "20"}, {20, "0"}, {10, "24"}, {20, "0"},
                                                               {10, "20"}, {20, "3"}},
                      std::vector<std::pair<int, std::string>>{{0, "CIRCLE"}, {8, "c"}, {10, "30"}, {20, "0"},
                                                               {30, "0"}, {40, "1"}});
  write_file(dir.file("d.dxf"), dxf(entities));
  auto shape = [&](const std::string& args) {
    auto n = eval_scad("import(\"" + dir.file("d.dxf") + "\"" + args + ");").root;
    REQUIRE(n);
    REQUIRE(n->shape);
    return *n->shape;
  };
  CHECK(area_of(shape(", layer = \"a\"")) == Approx(100).epsilon(1e-4));
  CHECK(area_of(shape(", layer = \"b\"")) == Approx(6));
  CHECK(area_of(shape(", layer = \"c\", $fn = 4")) == Approx(2));
  CHECK(shape(", $fn = 4").outlines.size() == 3);
  // Points go to OpenSCAD's 1/1024 grid.
  CHECK(shape(", layer = \"c\", $fn = 3").outlines[0][1] == vec2(std::round((30 - 0.5) * 1024) / 1024, std::round(std::sqrt(0.75) * 1024) / 1024));
  // POLYLINE is not read (as in OpenSCAD 2021.01), with its warning.
  write_file(dir.file("p.dxf"), dxf({{0, "POLYLINE"}, {8, "0"}, {66, "1"}, {70, "1"}, {0, "VERTEX"}, {8, "0"}, {10, "0"},
                                {20, "0"}, {0, "VERTEX"}, {8, "0"}, {10, "1"}, {20, "0"}, {0, "VERTEX"}, {8, "0"},
                                {10, "0"}, {20, "1"}, {0, "SEQEND"}, {8, "0"}}));
  Diagnostics d;
  auto none = eval_scad("import(\"" + dir.file("p.dxf") + "\");", {}, &d).root;
  CHECK((!none || csg::dimension(*none) == 0));  // no shape at all
  REQUIRE(d.count() == 1);
  CHECK(d.all()[0].message.find("Unsupported DXF Entity 'POLYLINE' (1)") == 0);
  // origin is subtracted, then scale applies.
  auto s = shape(", layer = \"b\", origin = [20, 0], scale = 2");
  CHECK(area_of(s) == Approx(24));
  CHECK(s.outlines[0][0] == vec2(0, 0));
}

TEST_CASE("solids: dxf_dim() and dxf_cross() on OpenSCAD's example009.dxf", "[lang][solids]") {
  const std::string f = r3d::test::data_path("openscad-examples/Old/example009.dxf");
  // The values OpenSCAD 2021.01 echoes for these calls.
  auto echo = r3d::test::echo_of("f = \"" + f + "\"; echo(dxf_dim(file = f, name = \"bodywidth\"), "
                                 "dxf_dim(file = f, name = \"fanrot\"), dxf_cross(file = f, layer = \"fan_side_center\"));");
  CHECK(echo == "ECHO: 22, 57.5288, [0, -40]\n");
}
