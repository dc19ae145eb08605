// Transparency: see-through objects (alpha < 1) composited per sample in depth order with
// POV-Ray's transmit formula C = a*(ambient + diffuse) + specular + (1 - a)*behind, the same
// bytes for any submission order, thread count, scan-line mode; shadows through them.
#include "r3d/render/renderer.h"

#include "r3d/shading/shadow_map.h"

#include "render/render_util.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace r3d;
using namespace r3d::test;

namespace {

Material lambert(const glm::vec4& color) {
  Material m = lambert_white();
  m.color = color;
  return m;
}

// Looking down -z at squares facing +z, lit straight from +z (N.L = 1), no shadows.
RenderOptions top_view(int size = 8) {
  RenderOptions opt = options_for(camera_down_z(10, Projection::parallel, 1.0), size, size);
  opt.shadows = false;
  opt.background = {0, 0, 0, 1};
  return opt;
}

// Overlapping see-through spheres and a cube before an opaque sphere and a floor: many
// layers per sample, crossing one another.
std::vector<std::pair<Mesh, Material>> layered_parts() {
  std::vector<std::pair<Mesh, Material>> parts;
  Material floor = lambert({0.7f, 0.7f, 0.65f, 1});
  parts.emplace_back(make_quad(4.0, -1.2), floor);
  Material red;
  red.color = {0.85f, 0.1f, 0.1f, 1};
  parts.emplace_back(make_uv_sphere(0.8, 48, 32, {0.5, 0.6, -0.2}), red);
  Material blue;
  blue.color = {0.2f, 0.4f, 0.9f, 0.4f};
  blue.lighting = Lighting::flat;
  parts.emplace_back(make_cube(0.9, {-0.3, -0.4, 0.4}), blue);
  Material green;
  green.color = {0.2f, 0.8f, 0.3f, 0.35f};
  parts.emplace_back(make_uv_sphere(1.1, 40, 24, {0.3, -0.1, 0.3}), green);
  Material orange;
  orange.color = {0.95f, 0.5f, 0.1f, 0.6f};
  orange.lighting = Lighting::gouraud;
  parts.emplace_back(make_uv_sphere(0.5, 32, 16, {-0.5, 0.3, 1.0}), orange);
  return parts;
}

Scene scene_of(const std::vector<std::pair<Mesh, Material>>& parts, const std::vector<int>& order) {
  Scene s;
  for (int i : order) s.add(parts[i].first, parts[i].second);
  Light l;
  l.direction = {-1, -2, 3};
  s.lights = {l};
  return s;
}

RenderOptions layered_options(int aa) {
  Camera cam;
  cam.eye = {3, -6, 4};
  cam.center = {0, 0, 0};
  cam.up = {0, 0, 1};
  cam.fov = 40;
  RenderOptions opt = options_for(cam, 96, 72);
  opt.aa = aa;
  return opt;
}

}  // namespace

TEST_CASE("a see-through square shows what is behind it with POV-Ray's transmit weights", "[render][transparency]") {
  Scene scene;
  const glm::vec4 front(0.8f, 0.4f, 0.2f, 0.4f), back(0.2f, 0.5f, 0.7f, 1.0f);
  scene.add(make_quad(10.0, 0.0), lambert(back));
  scene.add(make_quad(10.0, 1.0), lambert(front));
  scene.lights = {directional_light({0, 0, 1})};
  const RenderResult r = render(scene, top_view());
  // (1 - t) * Kd * C + t * behind, t = 1 - alpha: diffuse (and ambient) weighted by alpha.
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(4, 4, c) == Approx(0.4 * front[c] + 0.6 * back[c]).margin(1e-6));
  CHECK(r.color.at(4, 4, 3) == 1.0f);
}

TEST_CASE("highlights on a see-through surface are not weighted by its alpha (as in POV-Ray)", "[render][transparency]") {
  Scene scene;
  scene.add(make_quad(10.0, 0.0), lambert({0.2f, 0.5f, 0.7f, 1}));
  Material glossy;
  glossy.color = {0.8f, 0.4f, 0.2f, 0.4f};
  glossy.ambient = 0;
  glossy.diffuse = 0;
  glossy.specular = 0.5f;
  glossy.shininess = 1;
  scene.add(make_quad(10.0, 1.0), glossy);
  // N.L = 0.5, the eye straight above: N.H = cos 30 degrees.
  scene.lights = {directional_light(tilted_from_z(60))};
  const RenderResult r = render(scene, top_view());
  const double spec = 0.5 * std::cos(radians(30.0));
  for (int c = 0; c < 3; ++c) CHECK(r.color.at(4, 4, c) == Approx(spec + 0.6 * 0.5 * std::vector<double>{0.2, 0.5, 0.7}[c]).margin(1e-6));
}

TEST_CASE("layers composite front to back whatever their order, over a transparent background to alpha 1 - prod(1 - a)",
          "[render][transparency]") {
  Scene scene;
  const glm::vec4 a(1, 0, 0, 0.5f), b(0, 1, 0, 0.25f), c(0, 0, 1, 0.8f);
  scene.add(make_quad(10.0, 1.0), lambert(b));  // middle, added first
  scene.add(make_quad(10.0, 2.0), lambert(a));  // front
  scene.add(make_quad(10.0, 0.0), lambert(c));  // back
  scene.lights = {directional_light({0, 0, 1})};
  RenderOptions opt = top_view();
  opt.transparent = true;
  const RenderResult r = render(scene, opt);
  // a over b over c, premultiplied.
  const glm::vec4 pa(glm::vec3(a) * a.a, a.a), pb(glm::vec3(b) * b.a, b.a), pc(glm::vec3(c) * c.a, c.a);
  const glm::vec4 want = pa + (1 - a.a) * (pb + (1 - b.a) * pc);
  for (int k = 0; k < 4; ++k) CHECK(r.color.at(3, 5, k) == Approx(want[k]).margin(1e-6));
  CHECK(r.color.at(3, 5, 3) == Approx(1 - 0.5 * 0.75 * 0.2).margin(1e-6));
}

TEST_CASE("a closed see-through object shows both its faces", "[render][transparency]") {
  Scene scene;
  scene.add(make_quad(10.0, -2.0), lambert({1, 1, 1, 1}));
  scene.add(make_cube(1.0), lambert({0.5f, 0.5f, 0.5f, 0.5f}));
  REQUIRE_FALSE(scene.objects[1].two_sided);
  scene.lights = {directional_light({0, 0, 1})};
  const RenderResult r = render(scene, top_view(16));
  // Top face lit (N.L = 1); the bottom face seen from inside faces the viewer and the light
  // (the normal turned towards the eye), so it is lit too.
  const double layer = 0.5 * 0.5;
  CHECK(r.color.at(8, 8, 0) == Approx(layer + 0.5 * (layer + 0.5 * 1.0)).margin(1e-6));
}

TEST_CASE("transparency gives the same bytes for any submission order, thread count, scan-line mode and AA",
          "[render][transparency][determinism]") {
  const auto parts = layered_parts();
  for (int aa : {1, 2}) {
    INFO("aa " << aa);
    RenderOptions opt = layered_options(aa);
    opt.want_depth = opt.want_id = true;
    const RenderResult ref = render(scene_of(parts, {0, 1, 2, 3, 4}), opt);
    // The see-through parts really are in front of and behind one another.
    REQUIRE(covered_pixels(ref.color) > 0);
    for (const auto& order : std::vector<std::vector<int>>{{4, 3, 2, 1, 0}, {2, 0, 4, 1, 3}, {3, 4, 0, 2, 1}}) {
      const RenderResult other = render(scene_of(parts, order), opt);
      CHECK(same_bytes(ref.color, other.color));
      CHECK(same_bytes(ref.depth, other.depth));
    }
    // Triangles of each mesh in reverse.
    auto reversed = parts;
    for (auto& [mesh, material] : reversed) std::reverse(mesh.triangles.begin(), mesh.triangles.end());
    CHECK(same_bytes(ref.color, render(scene_of(reversed, {0, 1, 2, 3, 4}), opt).color));
    const Scene scene = scene_of(parts, {0, 1, 2, 3, 4});
    for (unsigned threads : {2u, 3u, 7u}) {
      opt.threads = threads;
      for (bool scanline : {false, true}) {
        opt.scanline = scanline;
        const RenderResult r = render(scene, opt);
        CHECK(same_bytes(ref.color, r.color));
        CHECK(same_bytes(ref.depth, r.depth));
        CHECK(same_bytes(ref.id, r.id));
      }
    }
  }
}

TEST_CASE("scan-line rows of a transparent scene are the full frame's rows", "[render][transparency][determinism]") {
  const Scene scene = scene_of(layered_parts(), {0, 1, 2, 3, 4});
  RenderOptions opt = layered_options(1);
  opt.threads = 2;
  const RenderResult full = render(scene, opt);
  Image assembled(opt.width, opt.height, 4);
  render_rows(scene, opt, [&](int first, int rows, const RenderResult& block) {
    std::memcpy(assembled.pixel(0, first), block.color.data(), sizeof(float) * 4 * std::size_t(opt.width) * rows);
  });
  CHECK(same_bytes(full.color, assembled));
}

TEST_CASE("AOVs of a see-through surface are its own, the nearest surface's", "[render][transparency]") {
  Scene scene;
  scene.add(make_quad(10.0, 0.0), lambert({1, 1, 1, 1}));
  scene.add(make_quad(0.2, 1.0), lambert({1, 0, 0, 0.3f}));
  RenderOptions opt = top_view(16);
  opt.want_id = opt.want_depth = true;
  const RenderResult r = render(scene, opt);
  CHECK(r.id.at(8, 8, 0) == 2.0f);
  CHECK(r.depth.at(8, 8, 0) == Approx(9.0f));
  CHECK(r.id.at(0, 0, 0) == 1.0f);
  CHECK(r.depth.at(0, 0, 0) == Approx(10.0f));
}

TEST_CASE("a see-through caster lets its transmittance through the shadow map, layer by layer", "[shading][shadows][transparency]") {
  const Mesh ground = make_quad(5.0, 0.0), glass = make_quad(1.0, 2.0), glass2 = make_quad(0.5, 3.0);
  const std::vector<const Mesh*> casters{&ground, &glass, &glass2};
  Bounds bounds;
  for (const Mesh* m : casters) bounds.add(m->bounds());
  const auto map = ShadowMap::build(true, {0, 0, 1}, {}, casters, bounds, 1024, 2, {0.0f, 0.6f, 0.5f});
  const glm::vec3 up(0, 0, 1);
  CHECK(map->visibility({3, 3, 0}, up) == 1.0f);           // nothing above
  CHECK(map->visibility({0.8f, 0.8f, 0}, up) == 0.6f);     // under one layer
  CHECK(map->visibility({0.2f, 0.2f, 0}, up) == 0.6f * 0.5f);  // under two
  CHECK(map->visibility({0.2f, 0.2f, 2.5f}, up) == 0.5f);  // between them
  CHECK(map->visibility({0.2f, 0.2f, 2.0f}, up) == 0.5f);  // on the lower layer: not its own shadow
  // Fully clear casts nothing; the opaque default is unchanged.
  const auto clear = ShadowMap::build(true, {0, 0, 1}, {}, casters, bounds, 1024, 2, {0.0f, 1.0f, 1.0f});
  CHECK(clear->visibility({0.2f, 0.2f, 0}, up) == 1.0f);
  const auto opaque = ShadowMap::build(true, {0, 0, 1}, {}, casters, bounds, 1024, 2);
  CHECK(opaque->visibility({0.2f, 0.2f, 0}, up) == 0.0f);
}

TEST_CASE("a see-through object's shadow in a render is the light times its transmittance", "[render][transparency][shadows]") {
  Scene scene;
  scene.add(make_quad(10.0, 0.0), lambert({1, 1, 1, 1}));
  // The glass square, lit along (1, 0, 1): its shadow is moved by -1 in x, clear of it in view.
  scene.add(make_quad(0.25, 1.0), lambert({1, 1, 1, 0.4f}));
  Light l;
  l.direction = {1, 0, 1};
  scene.lights = {l};
  RenderOptions opt = options_for(camera_down_z(10, Projection::parallel, 4.0), 64, 64);
  opt.shadows = true;
  const RenderResult r = render(scene, opt);
  const double lit = std::cos(radians(45.0));
  // World (-1, 0) is pixel (16, 32); (1.5, 1.5) is far from the shadow.
  CHECK(r.color.at(16, 32, 0) == Approx(0.6 * lit).margin(1e-5));
  CHECK(r.color.at(56, 8, 0) == Approx(lit).margin(1e-5));
}
