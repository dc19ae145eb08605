// Calibration of rendered pixel values against the lighting formula
// I = Ka*C + sum Ip*(Kd*C*(N.L) + Ks*(N.H)^n) on a flat square filling the view.
#include "r3d/render/renderer.h"

#include "render/render_util.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace r3d;
using namespace r3d::test;

namespace {

// A square facing +z, larger than the view, lit by `lights`.
Scene lit_quad(const Material& m, std::vector<Light> lights) {
  Scene s;
  s.add(make_quad(10.0), m);
  s.lights = std::move(lights);
  return s;
}

}  // namespace

TEST_CASE("a quad lit at 60 degrees has exactly the Lambert value cos 60", "[render][lighting]") {
  const Scene scene = lit_quad(lambert_white(), {directional_light(tilted_from_z(60))});
  for (Lighting lighting : {Lighting::flat, Lighting::gouraud, Lighting::phong}) {
    INFO("lighting " << lighting_name(lighting));
    RenderOptions opt = options_for(camera_down_z(5, Projection::parallel, 1.0), 32, 24);
    opt.lighting = lighting;
    const RenderResult r = render(scene, opt);
    REQUIRE(r.color.width() == 32);
    REQUIRE(r.color.height() == 24);
    REQUIRE(r.color.channels() == 4);
    for (int y = 0; y < 24; ++y)
      for (int x = 0; x < 32; ++x) {
        for (int c = 0; c < 3; ++c) REQUIRE(std::abs(r.color.at(x, y, c) - 0.5f) < 1e-5f);
        REQUIRE(r.color.at(x, y, 3) == 1.0f);
      }
  }
}

TEST_CASE("ambient and specular terms match the formula (parallel view)", "[render][lighting]") {
  Material m;
  m.color = {0.8f, 0.5f, 0.25f, 1};
  m.ambient = 0.2f;
  m.diffuse = 0.6f;
  m.specular = 0.5f;
  m.shininess = 10;
  Light light = directional_light(tilted_from_z(60));
  light.color = {1, 0.5, 0.25};
  light.intensity = 1.5;
  const Scene scene = lit_quad(m, {light});
  const RenderResult r = render(scene, options_for(camera_down_z(5, Projection::parallel, 1.0), 16, 16));
  // V = +z everywhere (parallel), L at 60 degrees: N.L = cos 60, N.H = cos 30.
  const double spec = m.specular * std::pow(std::cos(radians(30)), m.shininess);
  for (int c = 0; c < 3; ++c) {
    const double ip = light.color[c] * light.intensity;
    const double want = m.ambient * m.color[c] + ip * (m.diffuse * m.color[c] * 0.5 + spec);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) REQUIRE(std::abs(r.color.at(x, y, c) - want) < 1e-5);
  }
  // Only ambient when the light is behind the surface.
  const Scene behind = lit_quad(m, {directional_light(tilted_from_z(100))});
  const RenderResult rb = render(behind, options_for(camera_down_z(5, Projection::parallel, 1.0), 8, 8));
  for (int c = 0; c < 3; ++c) CHECK(rb.color.at(4, 4, c) == Approx(m.ambient * m.color[c]).margin(1e-6));
}

TEST_CASE("specular follows the per-pixel view vector under perspective", "[render][lighting]") {
  Material m;
  m.color = {0.9f, 0.6f, 0.3f, 1};
  m.ambient = 0.1f;
  m.diffuse = 0.6f;
  m.specular = 0.5f;
  m.shininess = 20;
  const vec3 l = tilted_from_z(60);
  const Scene scene = lit_quad(m, {directional_light(l)});
  const int w = 41, h = 31;
  const double dist = 5, fov = 40;
  const RenderResult r = render(scene, options_for(camera_down_z(dist, Projection::perspective, fov), w, h));
  const double t = std::tan(radians(fov) / 2), aspect = double(w) / h;
  double spread = 0;  // how much the specular term varies: the check must be able to fail
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      // The ray through the pixel centre hits z = 0 at p.
      const double nx = (x + 0.5) / w * 2 - 1, ny = 1 - (y + 0.5) / h * 2;
      const vec3 p(dist * nx * t * aspect, dist * ny * t, 0);
      const vec3 v = glm::normalize(vec3(0, 0, dist) - p);
      const double ndoth = glm::normalize(l + v).z;
      const double spec = m.specular * std::pow(ndoth, m.shininess);
      spread = std::max(spread, std::abs(spec - m.specular * std::pow(std::cos(radians(30)), m.shininess)));
      for (int c = 0; c < 3; ++c) {
        const double want = m.ambient * m.color[c] + m.diffuse * m.color[c] * 0.5 + spec;
        INFO("pixel " << x << ", " << y << " channel " << c);
        REQUIRE(std::abs(r.color.at(x, y, c) - want) < 5e-5);
      }
    }
  CHECK(spread > 0.05);
}

TEST_CASE("the default light comes over the viewer's left shoulder", "[render][lighting]") {
  // No lights in the scene: L = normalize(-right + up + back); facing the camera N.L = 1/sqrt 3.
  const Scene scene = lit_quad(lambert_white(), {});
  const RenderResult r = render(scene, options_for(camera_down_z(5, Projection::parallel, 1.0), 8, 8));
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(3, 3, c) == Approx(1 / std::sqrt(3.0)).margin(1e-5));
}

TEST_CASE("a two-sided surface seen from behind is lit on the side facing the viewer",
          "[render][lighting]") {
  // The quad faces +z; the camera and the light are below it.
  Scene scene = lit_quad(lambert_white(), {directional_light({0, std::sin(radians(60)), -std::cos(radians(60))})});
  REQUIRE(scene.objects[0].two_sided);
  Camera cam = camera_down_z(-5, Projection::parallel, 1.0);
  const RenderResult r = render(scene, options_for(cam, 8, 8));
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(4, 4, c) == Approx(0.5).margin(1e-5));
}

TEST_CASE("alpha: colours are premultiplied and composited over the background", "[render][lighting]") {
  Material m = lambert_white();
  m.color = {0.2f, 0.4f, 0.6f, 0.25f};
  const Scene scene = lit_quad(m, {directional_light({0, 0, 1})});
  RenderOptions opt = options_for(camera_down_z(5, Projection::parallel, 1.0), 8, 8);
  opt.background = {0.5f, 0.5f, 0.5f, 1.0f};
  RenderResult r = render(scene, opt);
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(2, 5, c) == Approx(m.color[c] * 0.25 + 0.5 * 0.75).margin(1e-6));
  CHECK(r.color.at(2, 5, 3) == Approx(1.0f));
  opt.transparent = true;
  r = render(scene, opt);
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(2, 5, c) == Approx(m.color[c] * 0.25).margin(1e-6));
  CHECK(r.color.at(2, 5, 3) == Approx(0.25f));
}

TEST_CASE("background pixels hold the premultiplied background, or zero when transparent",
          "[render][lighting]") {
  Scene scene;
  scene.add(make_quad(0.3), lambert_white());  // pixels 8.5 .. 11.5, in the middle
  RenderOptions opt = options_for(camera_down_z(5, Projection::parallel, 4.0), 20, 20);
  opt.background = {0.1f, 0.2f, 0.3f, 0.5f};
  RenderResult r = render(scene, opt);
  CHECK(r.color.at(0, 0, 0) == Approx(0.05f));
  CHECK(r.color.at(0, 0, 1) == Approx(0.1f));
  CHECK(r.color.at(0, 0, 2) == Approx(0.15f));
  CHECK(r.color.at(0, 0, 3) == Approx(0.5f));
  opt.transparent = true;
  r = render(scene, opt);
  for (int c = 0; c < 4; ++c) CHECK(r.color.at(19, 0, c) == 0.0f);
  CHECK(r.color.at(10, 10, 3) == 1.0f);
}
