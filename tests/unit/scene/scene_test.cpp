// Cameras, materials and scenes: the plain data and its few functions.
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

TEST_CASE("parse_shading and shading_name are inverses", "[scene]") {
  for (Shading s : {Shading::flat, Shading::gouraud, Shading::phong, Shading::wireframe, Shading::hidden_line}) {
    const auto back = parse_shading(shading_name(s));
    REQUIRE(back);
    CHECK(*back == s);
  }
  CHECK(parse_shading("hidden_line") == Shading::hidden_line);
  CHECK_FALSE(parse_shading("Phong"));
  CHECK_FALSE(parse_shading(""));
}
