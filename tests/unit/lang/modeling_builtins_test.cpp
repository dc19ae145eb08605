// The modeling builtins from scene text: torus, bezier_curve/bezier_spline, bezier_patch, the
// tea set, sweep and the deformations; their values, volumes and errors.
#include "lang_test_util.h"
#include "test_meshes.h"

#include "r3d/csg/evaluate.h"
#include "r3d/geometry/mesh.h"

#include <catch2/catch.hpp>

using namespace r3d;
using r3d::test::echo_of;
using r3d::test::error_of;
using r3d::test::parts_of;
using r3d::test::signed_volume;

namespace {

double volume_of(const std::string& src) {
  double v = 0;
  for (const auto& p : parts_of(src)) v += signed_volume(p.mesh);
  return v;
}

}  // namespace

TEST_CASE("modeling builtins: bezier_curve() and bezier_spline() return point lists", "[lang][modeling]") {
  CHECK(echo_of("echo(bezier_curve([[0,0],[1,2],[3,2],[4,0]], 2));") == "ECHO: [[0, 0], [2, 1.5], [4, 0]]\n");
  CHECK(echo_of("echo(bezier_curve([[0,0,0],[2,2,2]], steps=4)[1]);") == "ECHO: [0.5, 0.5, 0.5]\n");
  CHECK(echo_of("echo(len(bezier_curve([[0,0],[1,1],[2,0]])));") == "ECHO: 17\n");  // steps = 16
  CHECK(echo_of("echo(len(bezier_spline([[0,0],[1,1],[2,1],[3,0],[4,-1],[5,-1],[6,0]], 4, continuity=2)));") ==
        "ECHO: 9\n");
  // C1: the handle after the join mirrors the average of both; the join stays.
  CHECK(echo_of("echo(bezier_spline([[0,0],[1,1],[2,1],[3,0],[4,3],[5,1],[6,0]], 1, continuity=1));") ==
        "ECHO: [[0, 0], [3, 0], [6, 0]]\n");
  // A profile for polygon() and a path for sweep().
  CHECK(volume_of("linear_extrude(1) polygon(concat([[0,0]], bezier_curve([[4,0],[4,4],[0,4]], 32)));") ==
        Approx(8 + 16 / 3.0).epsilon(1e-3));  // triangle + 2/3 of the parabola's triangle
}

TEST_CASE("modeling builtins: torus() is OpenSCAD's rotate_extrude of a circle", "[lang][modeling]") {
  const double t = volume_of("torus(5, 1.5, $fn=24);");
  const double r = volume_of("rotate_extrude($fn=24) translate([5, 0]) circle(1.5);");
  CHECK(t == Approx(r).epsilon(1e-12));
  CHECK(volume_of("torus(r1=5, r2=1.5, $fa=1, $fs=0.05);") == Approx(2 * kPi * kPi * 5 * 1.5 * 1.5).epsilon(1e-3));
  CHECK(error_of("torus(1, 2);").find("test.scad:1:1: error: torus(): needs 0 < r2 < r1") == 0);
}

TEST_CASE("modeling builtins: sweep() of a square along a line is linear_extrude's prism", "[lang][modeling]") {
  CHECK(volume_of("sweep([[0,0],[2,0],[2,1],[0,1]], [[0,0,0],[0,0,1],[0,0,3]]);") ==
        Approx(volume_of("linear_extrude(3) square([2, 1]);")).epsilon(1e-12));
  CHECK(volume_of("sweep(circle_pts(), bezier_curve([[0,0,0],[0,0,5],[5,0,5],[5,0,10]], 24));\n"
                  "function circle_pts() = [for (a = [0:30:359]) [cos(a), sin(a)]];") > 0);
  CHECK(error_of("sweep([[0,0],[1,0]], [[0,0,0],[0,0,1]]);").find("sweep(): profile needs at least three points") != std::string::npos);
  CHECK(error_of("sweep([[0,0],[1,0],[0,1]], [[0,0,0],[0,0,0]]);").find("two distinct points") != std::string::npos);
}

TEST_CASE("modeling builtins: deformations keep volume, colours and report bad axes", "[lang][modeling]") {
  CHECK(volume_of("twist(90) cube(2, center=true);") == Approx(8).epsilon(0.01));
  CHECK(volume_of("twist(45, axis=\"x\", slices=20) cube([4, 1, 1], center=true);") == Approx(4).epsilon(0.01));
  CHECK(volume_of("taper(0.5) translate([0,0,1]) cube(2, center=true);") == Approx(8 * (0.5 + 0.25 / 3)).epsilon(1e-6));
  CHECK(volume_of("bend(90) translate([-0.5,-0.5,0]) cube([1, 1, 10]);") == Approx(10).epsilon(2e-3));
  // A boolean below is evaluated first; the result is one deformed closed leaf, coloured from
  // outside (colours inside are dropped).
  const auto parts = parts_of("color(\"red\") twist(30) difference() { cube(4, center=true); color(\"blue\") sphere(1.5); }");
  REQUIRE(parts.size() == 1);
  CHECK(parts[0].material.color == glm::vec4(1, 0, 0, 1));
  CHECK(analyze_topology(parts[0].mesh).closed);
  CHECK(signed_volume(parts[0].mesh) ==
        Approx(volume_of("difference() { cube(4, center=true); sphere(1.5); }")).epsilon(0.01));
  CHECK(error_of("twist(10, axis=\"w\") cube();").find("twist(): axis must be \"x\", \"y\" or \"z\"") != std::string::npos);
  CHECK(error_of("taper(0) cube();").find("taper(): scale must be positive") != std::string::npos);
  {
    Diagnostics d;
    r3d::test::eval_scad("bend(360) translate([-1, 0, 0]) cube([3, 1, 6]);", {}, &d);  // R = 6 / 2 pi < 2
    REQUIRE(d.all().size() == 1);
    CHECK(d.all()[0].message.find("bend(): the children reach the bend's centre line (x = 0.95") == 0);
  }
  CHECK(error_of("bend(400) cube();").find("bend(): angle must be within") != std::string::npos);
  CHECK(error_of("twist(10, slices=10000) cube(100);").find("more than 4000000 triangles; ask for fewer slices") !=
        std::string::npos);
  CHECK(error_of("twist(10) square(1);").find("twist() deforms 3D children only") != std::string::npos);
}

TEST_CASE("modeling builtins: bezier_patch() and the tea set are smooth open surfaces", "[lang][modeling]") {
  const auto p = parts_of("bezier_patch([[[0,0,0],[1,0,1],[2,0,0]], [[0,1,1],[1,1,2],[2,1,1]]], steps=[3, 5]);");
  REQUIRE(p.size() == 1);
  CHECK(p[0].mesh.has_normals());
  CHECK(p[0].mesh.positions.size() == 4 * 6);
  CHECK(error_of("bezier_patch([[[0,0,0],[1,0,0]], [[0,1,0]]]);").find("every row needs the same number") != std::string::npos);
  CHECK(error_of("bezier_patch([[0,0,0],[1,0,0]]);").find("bezier_patch(): points[0][0] = 0 is not") != std::string::npos);
  for (const char* piece : {"teapot", "teacup", "teaspoon"}) {
    const auto t = parts_of(std::string(piece) + "(size=2, steps=4);");
    REQUIRE(t.size() == 1);
    CHECK(t[0].mesh.has_normals());
    CHECK(!analyze_topology(t[0].mesh).closed);  // drawn two-sided (Scene::add)
  }
  CHECK(error_of("teapot(size=-1);").find("teapot(): size must be positive") != std::string::npos);
  CHECK(error_of("x = bezier_curve([[0,0]]);").find("bezier_curve(): needs at least two control points") != std::string::npos);
  CHECK(error_of("x = bezier_spline([[0,0],[1,1]], continuity=1);").find("3*k+1 points, not 2") != std::string::npos);
}

TEST_CASE("modeling builtins: their work counts against EvalOptions::max_steps", "[lang][modeling]") {
  lang::EvalOptions options;
  options.max_steps = 1'000'000;
  // de Casteljau on 1000 points for 1001 parameters is 10^9 steps of work.
  CHECK(error_of("x = bezier_curve([for (i = [0:999]) [i, 0]], 1000);", options).find("stopped after 1000000 steps") !=
        std::string::npos);
  CHECK(error_of("bezier_patch([for (i = [0:19]) [for (j = [0:19]) [i, j, 0]]], steps = 200);", options)
            .find("stopped after") != std::string::npos);
  // Ordinary uses stay well inside such a budget.
  CHECK(error_of("teapot(); x = bezier_curve([[0,0],[1,1],[2,0]], 32); twist(90) cube(1);", options) == "");
  // A deformation's refinement counts each triangle it makes: twist(810) turns a 12-triangle box
  // into tens of thousands (a 20000-step budget once let it run for seconds).
  options.max_steps = 20'000;
  CHECK(error_of("twist(810) cube([4, 4, 10]);", options).find("stopped after 20000 steps") != std::string::npos);
  CHECK(error_of("twist(90) cube([4, 4, 10]);", options) == "");
}
