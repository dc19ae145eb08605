// terrain() and heightfield() from scene text: sizes, volumes, options and errors.
#include "lang_test_util.h"
#include "test_meshes.h"
#include "test_util.h"

#include "r3d/csg/evaluate.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace r3d;
using r3d::test::error_of;
using r3d::test::signed_volume;
using r3d::test::TempDir;

namespace {

const std::string kDem = std::string(R3D_TEST_DATA_DIR) + "/terrain/";

Mesh mesh_of(const std::string& src, Diagnostics* diag = nullptr) {
  Diagnostics local;
  Diagnostics& d = diag ? *diag : local;
  auto r = lang::evaluate_source(src, "test.scad", {}, d);
  Mesh all;
  for (const auto& p : csg::evaluate(r.root, d)) all.append(p.mesh);
  return all;
}

}  // namespace

TEST_CASE("terrain(): size is the solid's exact extent, in every format", "[lang][terrain]") {
  for (const char* f : {"volcano.asc", "volcano.csv", "volcano.png"}) {
    INFO(f);
    const Mesh m = mesh_of("terrain(file=\"" + kDem + f + "\", size=[60, 86, 20]);");
    const Bounds b = m.bounds();
    CHECK(b.min == vec3(0, 0, 0));
    CHECK(b.max == vec3(60, 86, 20));
    CHECK(analyze_topology(r3d::welded(m)).closed);
    CHECK(m.triangle_count() == 2 * 60 * 86 + 3 * 2 * (60 + 86));
    // Base 2 (a tenth of 20) under the lowest point (94 m); 18 for the 101 m of relief: the
    // volume is 60 x 86 x (2 + 18 x (mean - 94) / 101), mean height 130.19 m (within the
    // triangulation's difference from the cell means).
    const double v = signed_volume(m);
    CHECK(v > 60 * 86 * 2);
    CHECK(v < 60 * 86 * 20);
  }
  // The three formats give the same solid.
  CHECK(signed_volume(mesh_of("terrain(file=\"" + kDem + "volcano.asc\", size=[60, 86, 20]);")) ==
        Approx(signed_volume(mesh_of("terrain(file=\"" + kDem + "volcano.png\", size=[60, 86, 20]);"))).epsilon(1e-12));
}

TEST_CASE("terrain(): without size, cellsize apart and heights as written", "[lang][terrain]") {
  // volcano.asc: cellsize 10, 61 x 87 points: 600 x 860; relief 101 m plus a base of 10.1.
  const Bounds b = mesh_of("terrain(file=\"" + kDem + "volcano.asc\");").bounds();
  CHECK(b.max.x == 600);
  CHECK(b.max.y == 860);
  CHECK(b.max.z == Approx(111.1));
  const Bounds c = mesh_of("terrain(file=\"" + kDem + "volcano.asc\", base=5, center=true);").bounds();
  CHECK(c.min == vec3(-300, -430, 0));
  CHECK(c.max.z == Approx(106));
  // An open surface: the relief only, from z = 0 to the top, no walls.
  const Mesh open = mesh_of("terrain(file=\"" + kDem + "volcano.csv\", size=[6, 8.6, 1], closed=false);");
  CHECK(open.triangle_count() == 2 * 60 * 86);
  CHECK(open.bounds().min.z == 0);
  CHECK(open.bounds().max.z == 1);
}

TEST_CASE("terrain(): step keeps every n-th row and column", "[lang][terrain]") {
  // 87 x 61 points, step 4: rows 0, 4, ..., 84 (22) and columns 0, ..., 60 (16).
  const Mesh m = mesh_of("terrain(file=\"" + kDem + "volcano.csv\", step=4, closed=false);");
  CHECK(m.triangle_count() == 2 * 21 * 15);
  CHECK(m.bounds().max.x == 60);  // 15 cells of 4
  CHECK(m.bounds().max.y == 84);
  const Mesh sized = mesh_of("terrain(file=\"" + kDem + "volcano.csv\", size=[6, 8, 2], step=4);");
  CHECK(sized.bounds().max == vec3(6, 8, 2));
  CHECK(error_of("terrain(file=\"" + kDem + "volcano.csv\", step=0.5);").find("step must be a whole number") != std::string::npos);
  CHECK(error_of("terrain(file=\"" + kDem + "volcano.csv\", step=61);").find("leaves fewer than 2 rows or columns") != std::string::npos);
}

TEST_CASE("terrain(): NODATA cells: holes in an open surface, the floor of a solid", "[lang][terrain]") {
  TempDir dir;
  std::ofstream(dir.file("hole.asc")) << "ncols 3\nnrows 3\ncellsize 1\nNODATA_value -1\n5 5 5\n5 -1 5\n5 5 9\n";
  const std::string f = dir.file("hole.asc");
  CHECK(mesh_of("terrain(file=\"" + f + "\", closed=false);").triangle_count() == 0);  // every cell touches the hole
  Diagnostics d;
  const Mesh solid = mesh_of("terrain(file=\"" + f + "\");", &d);
  CHECK(analyze_topology(r3d::welded(solid)).closed);
  CHECK(d.warnings() == 1);
  // The hole is set to the lowest elevation (5), which is the base (0.4 = relief 4 / 10).
  bool found = false;
  for (const auto& p : solid.positions) found = found || (p.x == 1 && p.y == 1 && std::abs(p.z - 0.4) < 1e-12);
  CHECK(found);
}

TEST_CASE("heightfield(): z = f(x, y) of a function literal", "[lang][terrain]") {
  // A plane 3 + x + y over [-1, 1]^2: lowest 1, so the bottom is z = 0; volume 4 x 3.
  const Mesh m = mesh_of("heightfield(function(x, y) 3 + x + y, x=[-1, 1], y=[-1, 1], steps=10);");
  CHECK(analyze_topology(r3d::welded(m)).closed);
  CHECK(signed_volume(m) == Approx(12).epsilon(1e-12));
  CHECK(m.bounds().max.z == 5);
  CHECK(m.triangle_count() == 2 * 100 + 3 * 40);
  // A closure and [nx, ny] steps; a surface dipping below 0 gets a bottom a tenth of its relief under it.
  const Mesh w = mesh_of("a = 2; f = function(x, y) a * x * y; heightfield(f, x=[0, 2], y=[-1, 1], steps=[4, 2]);");
  CHECK(w.bounds().min.z == Approx(-4 - 0.8));
  CHECK(w.bounds().max.z == Approx(4));
  CHECK(w.triangle_count() == 2 * 8 + 3 * 12);
  const Mesh s = mesh_of("heightfield(function(x, y) x, closed=false, bottom=-9);");
  CHECK(s.triangle_count() == 2 * 32 * 32);
  CHECK(s.bounds().min == vec3(-1, -1, -1));
}

TEST_CASE("terrain() and heightfield(): errors", "[lang][terrain]") {
  TempDir dir;
  std::ofstream(dir.file("bad.csv")) << "1,2\n3,x\n";
  std::ofstream(dir.file("scene.scad")) << "\nterrain(file=\"bad.csv\");\n";
  Diagnostics d;
  std::string msg;
  try {
    lang::evaluate_file(dir.file("scene.scad"), {}, d);
  } catch (const Error& e) {
    msg = e.formatted();
  }
  CHECK(msg.find(dir.file("bad.csv") + ":2:3: error: 'x' is not a number") == 0);
  CHECK(msg.find("note: read by terrain() at " + dir.file("scene.scad") + ":2:1") != std::string::npos);
  CHECK(error_of("terrain(file=\"none.asc\");").find("test.scad:1:1: error: cannot open the elevation file") == 0);
  CHECK(error_of("terrain();").find("terrain() needs file") != std::string::npos);
  CHECK(error_of("terrain(file=\"" + kDem + "volcano.csv\", size=[1, 2]);").find("size must be [x, y, z]") != std::string::npos);
  CHECK(error_of("terrain(file=\"" + kDem + "volcano.csv\", size=[1, 2, 3], base=3);").find("base must be less") != std::string::npos);
  CHECK(error_of("terrain(file=\"" + kDem + "volcano.csv\", base=0);").find("needs base > 0") != std::string::npos);
  CHECK(error_of("heightfield(1);").find("heightfield() needs a function literal first") != std::string::npos);
  CHECK(error_of("heightfield(function(x, y) x > 0 ? 1 : undef, steps=2);") ==
        "test.scad:1:1: error: heightfield(): f(-1, 1) is undef, not a finite number");
  CHECK(error_of("heightfield(function(x, y) x, x=[1, 0]);").find("x must be [a, b] with a < b") != std::string::npos);
  CHECK(error_of("heightfield(function(x, y) x, steps=0.5);").find("steps must be whole numbers") != std::string::npos);
  CHECK(error_of("heightfield(function(x, y) x, bottom=-1);").find("bottom must be below the lowest value of f (-1)") !=
        std::string::npos);
}
