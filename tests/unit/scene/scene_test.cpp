// Cameras, materials and scenes: the plain data and its few functions.
#include "r3d/core/error.h"
#include "r3d/scene/scene.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace r3d;
using namespace r3d::test;

TEST_CASE("view_matrix puts the eye at the origin looking down -z", "[scene]") {
  Camera cam;
  cam.eye = {3, -4, 5};
  cam.center = {3, 6, 5};
  cam.up = {0, 0, 1};
  const mat4 v = view_matrix(cam);
  const vec4 e = v * vec4(cam.eye, 1), c = v * vec4(cam.center, 1);
  CHECK(glm::length(vec3(e)) < 1e-12);
  CHECK(c.x == Approx(0).margin(1e-12));
  CHECK(c.y == Approx(0).margin(1e-12));
  CHECK(c.z == Approx(-10));
  // World up appears as view +y, world +x (to the right looking along +y) as view +x.
  CHECK((v * vec4(0, 0, 1, 0)).y == Approx(1));
  CHECK((v * vec4(1, 0, 0, 0)).x == Approx(1));
  // An up vector along the view direction is replaced by a usable one.
  cam.center = {3, -4, 0};
  const mat4 down = view_matrix(cam);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) CHECK(std::isfinite(down[i][j]));
  CHECK((down * vec4(3, -4, 0, 1)).z == Approx(-5));
}

TEST_CASE("projection_matrix maps the near plane to depth 0 and the far plane to 1", "[scene]") {
  for (Projection p : {Projection::perspective, Projection::parallel}) {
    Camera cam;
    cam.projection = p;
    cam.eye = {0, 0, 10};
    cam.center = {0, 0, 0};
    cam.fov = 60;
    const mat4 m = projection_matrix(cam, 2.0, 2.0, 50.0);
    const vec4 n = m * vec4(0, 0, -2, 1), f = m * vec4(0, 0, -50, 1);
    CHECK(n.z / n.w == Approx(0).margin(1e-12));
    CHECK(f.z / f.w == Approx(1));
    // The top edge of the view at the centre's distance lands on NDC y = 1, the right on x = 1.
    const double half = cam.height_at_center() / 2;
    const vec4 top = m * vec4(0, half, -10, 1), right = m * vec4(half * 2.0, 0, -10, 1);
    CHECK(top.y / top.w == Approx(1));
    CHECK(right.x / right.w == Approx(1));
  }
}

TEST_CASE("Camera::height_at_center", "[scene]") {
  Camera cam;
  cam.eye = {0, 0, 10};
  cam.center = {0, 0, 0};
  cam.fov = 90;
  CHECK(cam.height_at_center() == Approx(20));
  cam.projection = Projection::parallel;
  CHECK(cam.height_at_center() == Approx(20));  // view_height 0: as the perspective one
  cam.view_height = 3;
  CHECK(cam.height_at_center() == 3);
}

TEST_CASE("Scene::add draws closed meshes one-sided and open ones two-sided", "[scene]") {
  Scene s;
  s.add(make_cube(1.0), {}, "cube");
  s.add(make_quad(1.0), {}, "quad");
  Mesh broken = make_cube(1.0);
  std::swap(broken.triangles[0].y, broken.triangles[0].z);  // one face turned inside out
  s.add(broken);
  CHECK_FALSE(s.objects[0].two_sided);
  CHECK(s.objects[1].two_sided);
  CHECK(s.objects[2].two_sided);
  CHECK(s.objects[0].name == "cube");
  const Bounds b = s.bounds();
  CHECK(b.min == vec3(-1));
  CHECK(b.max == vec3(1));
  CHECK(Scene{}.bounds().empty());
}

TEST_CASE("a shading name is a lighting model for surfaces or a draw mode for lines", "[scene]") {
  using S = ShadingChoice;
  CHECK(parse_shading("flat", "shading") == S{Lighting::flat, DrawMode::surface});
  CHECK(parse_shading("gouraud", "shading") == S{Lighting::gouraud, DrawMode::surface});
  CHECK(parse_shading("phong", "shading") == S{Lighting::phong, DrawMode::surface});
  CHECK(parse_shading("wireframe", "shading") == S{std::nullopt, DrawMode::wireframe});
  CHECK(parse_shading("hidden-line", "shading") == S{std::nullopt, DrawMode::hidden_line});
  CHECK(parse_shading("hidden_line", "shading") == S{std::nullopt, DrawMode::hidden_line});
  for (const char* bad : {"Phong", "", "toon"}) {
    INFO(bad);
    try {
      parse_shading(bad, "--shading");
      FAIL("no error");
    } catch (const UsageError& e) {
      CHECK(e.message() == "--shading: expected 'flat', 'gouraud', 'phong', 'wireframe' or 'hidden-line', got '" +
                               std::string(bad) + "'");
    }
  }
  // material(shading=) takes the lighting models alone.
  CHECK(parse_lighting("gouraud") == Lighting::gouraud);
  CHECK_FALSE(parse_lighting("wireframe"));
  CHECK_FALSE(parse_lighting("Phong"));
}

TEST_CASE("shading_name gives back the name a material's shading was set from", "[scene]") {
  for (const char* name : {"flat", "gouraud", "phong", "wireframe", "hidden-line"}) {
    Material m;
    set_shading(m, parse_shading(name, "shading"));
    CHECK(std::string(shading_name(m)) == name);
  }
  // A line drawing leaves the lighting model as it was: it comes back with the surfaces.
  Material m;
  set_shading(m, parse_shading("flat", "shading"));
  set_shading(m, parse_shading("wireframe", "shading"));
  CHECK(m.lighting == Lighting::flat);
  CHECK(m.draw == DrawMode::wireframe);
  CHECK_FALSE(smooth_shaded(m));
}

TEST_CASE("parse_projection takes the names and aliases every edge shares, and names the two", "[scene]") {
  CHECK(parse_projection("perspective", "p") == Projection::perspective);
  CHECK(parse_projection("p", "p") == Projection::perspective);
  for (const char* name : {"parallel", "o", "ortho", "orthogonal"})
    CHECK(parse_projection(name, "p") == Projection::parallel);
  CHECK(std::string(projection_name(Projection::parallel)) == "parallel");
  CHECK(std::string(projection_name(Projection::perspective)) == "perspective");
  CHECK_THROWS_WITH(parse_projection("fisheye", "--projection"),
                    "--projection: expected 'perspective' or 'parallel', got 'fisheye'");
}
