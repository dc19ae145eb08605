// Choosing the view: OpenSCAD camera values, named views, fitting, default light.
#include "r3d/core/error.h"
#include "r3d/render/view.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace r3d;
using namespace r3d::test;

namespace {

void check_vec(const vec3& got, const vec3& want, double eps = 1e-9) {
  INFO("got (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x << ", " << want.y
               << ", " << want.z << ")");
  CHECK(glm::length(got - want) < eps);
}

vec3 to_eye(const Camera& c) { return glm::normalize(c.eye - c.center); }

// Where OpenSCAD's $vpr = [rx, ry = 0, rz] puts the eye: tilted rx from straight above,
// then turned rz about z (rx = 90, rz = 0 is the front view, from -y).
vec3 openscad_to_eye(double rx, double rz) {
  const double a = radians(rx), b = radians(rz);
  return {std::sin(b) * std::sin(a), -std::cos(b) * std::sin(a), std::cos(a)};
}

}  // namespace

TEST_CASE("camera_from_values: 6 values are eye and centre", "[view]") {
  const auto cam = camera_from_values({1, 2, 3, 4, 5, 6});
  REQUIRE(cam);
  check_vec(cam->eye, {1, 2, 3});
  check_vec(cam->center, {4, 5, 6});
  CHECK_FALSE(camera_from_values({1, 2, 3, 1, 2, 3}));  // eye on the centre
  CHECK_FALSE(camera_from_values({1, 2, 3, 4, 5}));
  CHECK_FALSE(camera_from_values({1, 2, 3, 4, 5, 6, 7, 8}));
  CHECK_FALSE(camera_from_values({1, 2, NAN, 4, 5, 6}));
  CHECK_FALSE(camera_from_values({1, 2, INFINITY, 4, 5, 6}));
}

TEST_CASE("camera_from_values: 9 values are eye, centre and up", "[view]") {
  const auto cam = camera_from_values({2.2, 1.4, -3.2, 0, 0.05, 0, 0, 1, 0});
  REQUIRE(cam);
  check_vec(cam->eye, {2.2, 1.4, -3.2});
  check_vec(cam->center, {0, 0.05, 0});
  check_vec(cam->up, {0, 1, 0});
  CHECK_FALSE(camera_from_values({1, 2, 3, 4, 5, 6, 0, 0, 0}));  // no up direction
  CHECK(camera_from_values({1, 2, 3, 4, 5, 6})->up == vec3(0, 0, 1));  // Z-up by default
}

TEST_CASE("camera_from_values: OpenSCAD's default $vpr = [55, 0, 25] looks from +x, -y, +z",
          "[view]") {
  const auto cam = camera_from_values({1, 2, 3, 55, 0, 25, 10});
  REQUIRE(cam);
  check_vec(cam->center, {1, 2, 3});
  const vec3 d = cam->eye - cam->center;
  CHECK(glm::length(d) == Approx(10.0));
  CHECK(d.x > 0);
  CHECK(d.y < 0);
  CHECK(d.z > 0);
  check_vec(to_eye(*cam), openscad_to_eye(55, 25));
  // Up is perpendicular to the view and leans towards +z: the horizon stays level.
  CHECK(glm::dot(cam->up, to_eye(*cam)) == Approx(0.0).margin(1e-12));
  CHECK(cam->up.z > 0);
  CHECK(glm::cross(cam->up, to_eye(*cam)).z == Approx(0.0).margin(1e-12));
  CHECK_FALSE(camera_from_values({0, 0, 0, 55, 0, 25, 0}));   // distance must be positive
  CHECK_FALSE(camera_from_values({0, 0, 0, 55, 0, 25, -1}));
}

TEST_CASE("camera_from_values: OpenSCAD's rotations for the named views", "[view]") {
  // $vpr of OpenSCAD's View menu, and where each one puts the eye.
  struct Case { NamedView view; double rx, ry, rz; };
  const Case cases[] = {{NamedView::top, 0, 0, 0},     {NamedView::bottom, 180, 0, 0}, {NamedView::front, 90, 0, 0},
                        {NamedView::back, 90, 0, 180}, {NamedView::left, 90, 0, 270},  {NamedView::right, 90, 0, 90}};
  for (const auto& c : cases) {
    INFO(int(c.view));
    const auto cam = camera_from_values({0, 0, 0, c.rx, c.ry, c.rz, 5});
    const ViewDirection named = named_view_direction(c.view);
    REQUIRE(cam);
    check_vec(to_eye(*cam), named.to_eye, 1e-12);
    check_vec(glm::normalize(cam->up), named.up, 1e-12);
  }
  // ry rolls the view about the line of sight.
  const auto rolled = camera_from_values({0, 0, 0, 90, 30, 0, 5});
  REQUIRE(rolled);
  check_vec(to_eye(*rolled), {0, -1, 0});
  check_vec(rolled->up, {std::sin(radians(30)), 0, std::cos(radians(30))});
}

TEST_CASE("named_view_direction gives unit directions with a perpendicular up", "[view]") {
  for (const char* name : {"iso", "front", "back", "left", "right", "top", "bottom"}) {
    INFO(name);
    const ViewDirection v = named_view_direction(parse_named_view(name, "view"));
    CHECK(glm::length(v.to_eye) == Approx(1.0));
    CHECK(glm::length(v.up) == Approx(1.0));
    // Up is usable: far from the line of sight (view_matrix makes it perpendicular).
    CHECK(glm::length(glm::cross(v.to_eye, v.up)) > 0.5);
  }
  for (NamedView view : {NamedView::front, NamedView::back, NamedView::left, NamedView::right, NamedView::top,
                         NamedView::bottom})
    CHECK(glm::dot(named_view_direction(view).to_eye, named_view_direction(view).up) == 0.0);
  check_vec(named_view_direction(NamedView::iso).to_eye, glm::normalize(vec3(1, -1, 1)));
  check_vec(named_view_direction(NamedView::front).to_eye, {0, -1, 0});
  check_vec(named_view_direction(NamedView::top).to_eye, {0, 0, 1});
  check_vec(named_view_direction(NamedView::right).to_eye, {1, 0, 0});
}

TEST_CASE("parse_named_view reads the view names and lists them for any other", "[view]") {
  CHECK(parse_named_view("iso", "--view") == NamedView::iso);
  CHECK(parse_named_view("bottom", "--view") == NamedView::bottom);
  for (const char* bad : {"diagonal", "", "Top"}) {
    INFO(bad);
    try {
      parse_named_view(bad, "--view");
      FAIL("no error");
    } catch (const UsageError& e) {
      CHECK(e.message() == "--view: unknown view '" + std::string(bad) +
                               "' (expected 'iso', 'front', 'back', 'left', 'right', 'top' or 'bottom')");
    }
  }
}

TEST_CASE("resolve_camera fits the scene's bounding sphere in the view", "[view]") {
  Scene scene;
  scene.add(make_uv_sphere(2.0, 24, 12, {5, -3, 2}));
  const Bounds b = scene.bounds();
  const double r = b.radius();
  for (double aspect : {2.0, 1.0, 0.5}) {
    INFO("aspect " << aspect);
    const Camera cam = resolve_camera(scene, {}, aspect);
    check_vec(cam.center, b.center());
    // The default direction is OpenSCAD's.
    check_vec(to_eye(cam), openscad_to_eye(55, 25), 1e-9);
    // The sphere touches the tighter of the two half angles.
    const double half_v = radians(cam.fov) / 2, half_h = std::atan(std::tan(half_v) * aspect);
    CHECK(std::asin(r / cam.distance()) == Approx(std::min(half_v, half_h)).epsilon(1e-9));
    // Every corner of the bounds lands inside the clip volume.
    const mat4 vp = projection_matrix(cam, aspect, cam.near_plane, cam.far_plane) * view_matrix(cam);
    for (int i = 0; i < 8; ++i) {
      const vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z);
      const vec4 p = vp * vec4(c, 1);
      CHECK(p.w > 0);
      CHECK(p.z >= 0);
      CHECK(p.z <= p.w);
    }
  }
}

TEST_CASE("resolve_camera in parallel projection fits the bounding sphere too", "[view]") {
  Scene scene;
  scene.add(make_cube(1.5, {1, 2, 3}));
  const double r = scene.bounds().radius();
  for (double aspect : {1.6, 0.625}) {
    INFO("aspect " << aspect);
    ViewOptions vo;
    vo.projection = Projection::parallel;
    const Camera cam = resolve_camera(scene, vo, aspect);
    CHECK(cam.projection == Projection::parallel);
    // Visible height and width both at least the sphere's diameter, one of them exactly.
    const double vh = cam.height_at_center(), vw = vh * aspect;
    CHECK(std::min(vh, vw) == Approx(2 * r));
  }
}

TEST_CASE("resolve_camera honours the scene camera and the options that override it", "[view]") {
  Scene scene;
  scene.add(make_cube(1.0));
  Camera own;
  own.eye = {0, -20, 0};
  own.center = {0, 0, 0};
  own.fov = 30;
  scene.camera = own;
  Camera cam = resolve_camera(scene, {}, 1.0);
  check_vec(cam.eye, own.eye);
  CHECK(cam.fov == 30);
  // Clip planes around the cube: nearest corner at 19, farthest at 21.
  CHECK(cam.near_plane <= 19.0);
  CHECK(cam.near_plane > 18.0);
  CHECK(cam.far_plane >= 21.0);
  CHECK(cam.far_plane < 22.0);

  ViewOptions vo;
  vo.fov = 60;
  vo.named_view = NamedView::top;
  cam = resolve_camera(scene, vo, 1.0);
  check_vec(to_eye(cam), {0, 0, 1});
  CHECK(cam.fov == 60);
  CHECK(std::asin(scene.bounds().radius() / cam.distance()) == Approx(radians(30)));

  Camera given;
  given.eye = {7, 7, 7};
  given.center = {1, 1, 1};
  vo = {};
  vo.camera = given;
  cam = resolve_camera(scene, vo, 1.0);
  check_vec(cam.eye, given.eye);
  check_vec(cam.center, given.center);
  vo.autocenter = true;
  cam = resolve_camera(scene, vo, 1.0);
  check_vec(cam.center, {0, 0, 0});
  check_vec(cam.eye, {6, 6, 6});  // moved with the centre
}

TEST_CASE("resolve_lights: the scene's lights, else one over the viewer's left shoulder", "[view]") {
  Scene scene;
  scene.add(make_cube(1.0));
  Camera cam;
  cam.eye = {0, -10, 0};
  cam.center = {0, 0, 0};
  cam.up = {0, 0, 1};
  const auto def = resolve_lights(scene, cam);
  REQUIRE(def.size() == 1);
  CHECK(def[0].kind == Light::Kind::directional);
  // Viewer's right is +x, up +z, back -y: the light comes from -x, +z, -y, equally.
  check_vec(glm::normalize(def[0].direction), glm::normalize(vec3(-1, -1, 1)));
  Light mine;
  mine.direction = {1, 0, 0};
  scene.lights = {mine, mine};
  CHECK(resolve_lights(scene, cam).size() == 2);
}
