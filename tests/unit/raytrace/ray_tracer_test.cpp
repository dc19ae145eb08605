// The ray tracer (RenderOptions::renderer = raytrace) on scenes with analytic answers: the
// rasterizer's lighting values, exact shadow footprints, mirror and Fresnel fractions, soft
// shadows between umbra and full light, and the same bytes whatever the thread count.
#include "r3d/render/renderer.h"

#include "render/render_util.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace r3d;
using namespace r3d::test;

namespace {

RenderOptions traced(RenderOptions o) {
  o.renderer = RendererKind::raytrace;
  return o;
}

Material emissive(const glm::vec3& c) {
  Material m;
  m.color = glm::vec4(c, 1.0f);
  m.ambient = 1;
  m.diffuse = 0;
  m.specular = 0;
  return m;
}

// A floor quad (half 4 at z = 0) with a cube of side 1 whose bottom is at z = 1, centred at
// the origin; seen from straight above (parallel, 8 world units high).
Scene floor_and_cube(Light light) {
  Scene s;
  Material floor = lambert_white();
  floor.ambient = 0.1f;
  s.add(make_quad(4.0), floor);
  s.add(make_cube(0.5, {0, 0, 1.5}), floor);
  s.lights = {light};
  return s;
}

// Pixel (x, y) of a w x h view of [-4, 4]^2 seen from above: the world point at its centre.
glm::dvec2 world_at(int x, int y, int w, int h) {
  return {((x + 0.5) / w - 0.5) * 8.0 * w / h, (0.5 - (y + 0.5) / h) * 8.0};
}

}  // namespace

TEST_CASE("ray traced: a lit quad has the rasterizer's exact Lambert value", "[raytrace]") {
  Scene scene;
  scene.add(make_quad(10.0), lambert_white());
  scene.lights = {directional_light(tilted_from_z(60))};
  for (Lighting lighting : {Lighting::flat, Lighting::gouraud, Lighting::phong}) {
    INFO("lighting " << lighting_name(lighting));
    RenderOptions opt = traced(options_for(camera_down_z(5, Projection::parallel, 1.0), 16, 12));
    opt.lighting = lighting;
    const RenderResult r = render(scene, opt);
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 16; ++x) {
        for (int c = 0; c < 3; ++c) REQUIRE(std::abs(r.color.at(x, y, c) - 0.5f) < 1e-5f);
        REQUIRE(r.color.at(x, y, 3) == 1.0f);
      }
  }
}

TEST_CASE("ray traced: perspective Phong sphere agrees with the rasterizer", "[raytrace]") {
  Scene scene;
  Material m;
  scene.add(with_vertex_normals(make_uv_sphere(1.0, 48, 24), 30.0), m);
  // Unshadowed: near the terminator a tessellated sphere shadows itself for exact shadows
  // (faceted, as in POV-Ray), not for a biased shadow map; the shadow tests are apart.
  scene.lights = {directional_light({-1, 2, 3})};
  scene.lights[0].shadows = false;
  RenderOptions opt = options_for(camera_down_z(4, Projection::perspective, 45), 64, 48);
  opt.want_id = true;
  opt.want_depth = true;
  const RenderResult raster = render(scene, opt);
  const RenderResult rays = render(scene, traced(opt));
  int compared = 0, over = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      // Silhouette pixels may be covered by one and not the other: compare the inside.
      bool inside = true;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = std::clamp(x + dx, 0, 63), yy = std::clamp(y + dy, 0, 47);
          inside &= raster.id.at(xx, yy, 0) == 1.0f && rays.id.at(xx, yy, 0) == 1.0f;
        }
      if (!inside) continue;
      ++compared;
      REQUIRE(std::abs(raster.depth.at(x, y, 0) - rays.depth.at(x, y, 0)) < 1e-4f);
      for (int c = 0; c < 3; ++c) {
        const bool bad = std::abs(raster.color.at(x, y, c) - rays.color.at(x, y, c)) > 2.0f / 255;
        over += bad;
      }
    }
  CHECK(compared > 400);
  CHECK(over == 0);
}

TEST_CASE("ray traced: hard shadows fall exactly where the light is blocked", "[raytrace]") {
  // Light from 45 degrees off +z towards +x: the cube (z 1..2) shadows the floor over x in
  // [-2.5, -0.5] (a point at height z lands z further towards -x), y in [-0.5, 0.5].
  const Scene scene = floor_and_cube(directional_light(tilted_from_z(45)));
  const int w = 80, h = 80;
  const RenderResult r = render(scene, traced(options_for(camera_down_z(10, Projection::parallel, 8.0), w, h)));
  const float lit = 0.1f + std::cos(float(kPi) / 4), dark = 0.1f;
  int shadowed = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::dvec2 p = world_at(x, y, w, h);
      if (std::abs(p.x) < 0.55 && std::abs(p.y) < 0.55) continue;  // the cube's top
      const bool in = p.x > -2.5 + 0.06 && p.x < -0.5 - 0.06 && std::abs(p.y) < 0.5 - 0.06;
      const bool out = !(p.x > -2.5 - 0.06 && p.x < -0.5 + 0.06 && std::abs(p.y) < 0.5 + 0.06);
      if (in) {
        REQUIRE(std::abs(r.color.at(x, y, 0) - dark) < 1e-5f);
        ++shadowed;
      }
      if (out) REQUIRE(std::abs(r.color.at(x, y, 0) - lit) < 1e-5f);
    }
  CHECK(shadowed > 100);
}

TEST_CASE("ray traced: an area light's penumbra lies between umbra and full light", "[raytrace]") {
  Light light;
  light.kind = Light::Kind::point;
  light.position = {0, 0, 6};
  const Scene hard = floor_and_cube(light);
  light.size = 1.5;
  light.samples = 9;
  const Scene soft = floor_and_cube(light);
  const int w = 60, h = 60;
  const RenderOptions opt = traced(options_for(camera_down_z(10, Projection::parallel, 8.0), w, h));
  RenderOptions unshadowed = opt;
  unshadowed.shadows = false;
  const RenderResult a = render(hard, opt), b = render(soft, opt), full = render(soft, unshadowed);
  int penumbra = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float ha = a.color.at(x, y, 0), sb = b.color.at(x, y, 0), lit = full.color.at(x, y, 0);
      const glm::dvec2 p = world_at(x, y, w, h);
      if (std::abs(p.x) < 0.6 && std::abs(p.y) < 0.6) continue;  // the cube's top
      // An area light lights from its centre and spreads only its visibility: between the
      // ambient alone (0.1) and the unshadowed value.
      REQUIRE(sb >= 0.1f - 1e-6f);
      REQUIRE(sb <= lit + 1e-6f);
      penumbra += sb > 0.1f + 0.01f && sb < lit - 0.01f;
      // Far from the cube both are fully lit alike.
      if (glm::length(p) > 3.0) REQUIRE(std::abs(sb - ha) < 1e-6f);
    }
  CHECK(penumbra > 50);
}

TEST_CASE("ray traced: area light rays culled by the objects' boxes change no byte", "[raytrace]") {
  // Up to 16 objects, an opaque scene: rays shown apart from every box are not traced. With
  // 16 more small cubes inside the cube (hidden, and behind its faces for every shadow ray;
  // the scene's bounds unchanged) nothing is culled, and the image must be the same,
  // penumbra included.
  Light light;
  light.kind = Light::Kind::point;
  light.position = {1, -1, 6};
  light.size = 1.5;
  light.samples = 9;
  const Scene culled = floor_and_cube(light);
  Scene traced_all = culled;
  for (int i = 0; i < 16; ++i) traced_all.add(make_cube(0.02, {-0.3 + 0.04 * i, 0, 1.5}), lambert_white());
  RenderOptions opt = traced(options_for(camera_down_z(10, Projection::perspective, 50), 64, 48));
  opt.view.camera->eye = {3, -6, 7};
  const RenderResult a = render(culled, opt), b = render(traced_all, opt);
  CHECK(a.color == b.color);
  int penumbra = 0;  // the comparison covers soft shadow, not only open floor
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      const float v = a.color.at(x, y, 0);
      penumbra += v > 0.12f && v < 0.5f;
    }
  CHECK(penumbra > 20);
}

TEST_CASE("ray traced: a mirror adds reflect times what it mirrors", "[raytrace]") {
  // A black mirror (no light of its own) facing +z, seen from straight above: it shows the
  // background, weighted by reflect.
  Scene scene;
  Material mirror = emissive({0, 0, 0});
  mirror.ambient = 0;
  mirror.reflect = 0.5f;
  scene.add(make_quad(10.0), mirror);
  RenderOptions opt = traced(options_for(camera_down_z(5, Projection::parallel, 1.0), 8, 8));
  opt.background = {0.8f, 0.4f, 0.2f, 1.0f};
  const RenderResult r = render(scene, opt);
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(3, 3, c) == Approx(0.5f * opt.background[c]).margin(1e-6));
  opt.max_depth = 0;  // no secondary rays: the mirror is black
  const RenderResult none = render(scene, opt);
  for (int c = 0; c < 3; ++c) CHECK(none.color.at(3, 3, c) == 0.0f);
}

TEST_CASE("ray traced: glass reflects Fresnel's 4 percent at normal incidence", "[raytrace]") {
  // A clear pane (alpha 0, ior 1.5, no local light) over an emissive quad, seen straight on:
  // the pixel is F * background (mirrored) + (1 - F) * what is behind, F = ((n-1)/(n+1))^2.
  Scene scene;
  Material glass = emissive({0, 0, 0});
  glass.ambient = 0;
  glass.color.a = 0;
  glass.ior = 1.5f;
  scene.add(make_quad(10.0, 0.0), glass);
  scene.add(make_quad(10.0, -1.0), emissive({0.2f, 0.6f, 0.4f}));
  RenderOptions opt = traced(options_for(camera_down_z(5, Projection::parallel, 1.0), 8, 8));
  opt.background = {1, 1, 1, 1};
  const RenderResult r = render(scene, opt);
  const float f = 0.04f;
  const glm::vec3 behind(0.2f, 0.6f, 0.4f);
  // Straight on, the refracted ray goes on undeviated to the opaque emissive quad.
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(4, 4, c) == Approx(f * 1.0f + (1 - f) * behind[c]).margin(1e-5));
}

TEST_CASE("ray traced: the same bytes for any thread count, in scan-line mode and with AA", "[raytrace]") {
  Light light;
  light.kind = Light::Kind::point;
  light.position = {1, -2, 6};
  light.size = 1;
  light.samples = 5;
  Scene scene = floor_and_cube(light);
  Material ball;
  ball.reflect = 0.4f;
  scene.add(with_vertex_normals(make_uv_sphere(0.7, 32, 16, {-2, 1, 0.8}), 30.0), ball);
  Material glass;
  glass.color.a = 0.2f;
  glass.ior = 1.45f;
  scene.add(with_vertex_normals(make_uv_sphere(0.6, 32, 16, {2, -1.5, 0.7}), 30.0), glass);
  RenderOptions opt = traced(options_for(camera_down_z(10, Projection::perspective, 50), 48, 40));
  opt.view.camera->eye = {3, -6, 7};
  opt.aa = 2;
  opt.ao_samples = 8;
  opt.want_depth = opt.want_id = opt.want_normal = true;
  const RenderResult one = render(scene, opt);
  for (unsigned threads : {2u, 3u, 7u}) {
    opt.threads = threads;
    const RenderResult r = render(scene, opt);
    CHECK(r.color == one.color);
    CHECK(r.depth == one.depth);
    CHECK(r.id == one.id);
    CHECK(r.normal == one.normal);
  }
  opt.scanline = true;
  CHECK(render(scene, opt).color == one.color);
}

TEST_CASE("ray traced: ambient occlusion darkens the floor beside the cube, not far away", "[raytrace]") {
  Light light = directional_light({0, 0, 1});
  light.shadows = false;
  Scene scene = floor_and_cube(light);
  scene.objects[1].mesh = std::make_shared<Mesh>(make_cube(0.5, {0, 0, 0.5}));  // standing on the floor
  RenderOptions opt = traced(options_for(camera_down_z(10, Projection::parallel, 8.0), 40, 40));
  opt.ao_samples = 64;
  opt.ao_distance = 1.0;
  const RenderResult r = render(scene, opt);
  const float open = 0.1f + 1.0f;  // ambient 0.1 unoccluded + the light straight down
  CHECK(r.color.at(1, 1, 0) == Approx(open).margin(1e-5));       // corner: 2.8 units away
  CHECK(r.color.at(20 + 3, 20, 0) < open - 0.01f);               // just beside the cube
  CHECK(r.color.at(20 + 3, 20, 0) > 1.0f);                       // only the ambient part
}

TEST_CASE("ray traced: out-of-range options are refused, not rendered", "[raytrace]") {
  Scene scene;
  scene.add(make_quad(1.0), lambert_white());
  RenderOptions opt = traced(options_for(camera_down_z(5, Projection::parallel, 1.0), 8, 8));
  opt.max_depth = 1000;
  CHECK_THROWS_AS(render(scene, opt), UsageError);
  opt.max_depth = 4;
  opt.ao_samples = 1 << 20;
  CHECK_THROWS_AS(render(scene, opt), UsageError);
  opt.ao_samples = 0;
  opt.draw = DrawMode::wireframe;
  CHECK_THROWS_WITH(render(scene, opt), Catch::Contains("surfaces only"));
}
