// Textures in the ray tracer: the same look-ups as the rasterizer (place and footprint, with
// samplers whose colour says where they looked and how far the footprint reached), and the
// footprint carried through a mirror by the ray differentials.
#include "r3d/render/renderer.h"

#include "render/render_util.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

using namespace r3d;
using namespace r3d::test;

namespace {

// Colour = where the look-up was, (s, t) wrapped into [0, 1), or its footprint:
// (|ds/dx|, |dt/dy|, |dt/dx| + |ds/dy|).
class ProbeTexture final : public TextureSampler {
 public:
  explicit ProbeTexture(bool footprint) : footprint_(footprint) {}
  void sample(const TextureLookups& q, TextureWrap, TextureFilter, float* rgb) const noexcept override {
    for (std::size_t i = 0; i < q.count; ++i) {
      float* c = rgb + 3 * i;
      if (footprint_) {
        c[0] = std::abs(q.dsdx[i]);
        c[1] = std::abs(q.dtdy[i]);
        c[2] = std::abs(q.dtdx[i]) + std::abs(q.dsdy[i]);
      } else {
        c[0] = q.s[i] - std::floor(q.s[i]);
        c[1] = q.t[i] - std::floor(q.t[i]);
        c[2] = 0.0f;
      }
    }
  }

 private:
  bool footprint_;
};

// Ambient 1 and nothing else: a pixel's colour is the surface colour C.
Material emissive_texture(TextureMapping mapping, bool footprint, vec3 scale = vec3(1)) {
  auto t = std::make_shared<Texture>();
  t->image = std::make_shared<ProbeTexture>(footprint);
  t->mapping = mapping;
  t->scale = scale;
  Material m;
  m.color = {1, 1, 1, 1};
  m.ambient = 1;
  m.diffuse = 0;
  m.specular = 0;
  m.texture = std::move(t);
  return m;
}

RenderOptions traced(RenderOptions o) {
  o.renderer = RendererKind::raytrace;
  return o;
}

}  // namespace

TEST_CASE("ray traced textures: the rasterizer's places and footprints", "[raytrace][texture]") {
  for (bool footprint : {false, true}) {
    INFO((footprint ? "footprint" : "place"));
    Scene scene;
    // A floor planar-mapped (seen at a slant, so the footprint changes across the view) and a
    // ball mapped spherically (the mapping's seam faces the viewer's side).
    scene.add(make_quad(6.0, -1.0), emissive_texture(TextureMapping::planar, footprint, vec3(0.7)));
    scene.add(with_vertex_normals(make_uv_sphere(1.0, 48, 24), 30.0),
              emissive_texture(TextureMapping::spherical, footprint));
    Camera cam;
    cam.eye = {0.5, -5, 2};
    cam.center = {0, 0, -0.5};
    cam.up = {0, 0, 1};
    cam.fov = 50;
    RenderOptions opt = options_for(cam, 64, 48);
    opt.shadows = false;
    opt.want_id = true;
    const RenderResult raster = render(scene, opt);
    const RenderResult rays = render(scene, traced(opt));
    int compared = 0, differ = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        // Pixels on a silhouette may see different triangles; the rest must agree.
        if (raster.id.at(x, y, 0) != rays.id.at(x, y, 0) || raster.id.at(x, y, 0) == 0) continue;
        bool inner = true;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int xx = std::clamp(x + dx, 0, 63), yy = std::clamp(y + dy, 0, 47);
            inner = inner && raster.id.at(xx, yy, 0) == raster.id.at(x, y, 0);
          }
        if (!inner) continue;
        ++compared;
        for (int c = 0; c < 3; ++c) {
          const float a = raster.color.at(x, y, c), b = rays.color.at(x, y, c);
          // Wrapped places jump from 1 to 0 at a seam: compare the short way round.
          const float d = footprint ? std::abs(a - b) : std::abs(std::remainder(a - b, 1.0f));
          if (d > (footprint ? 1e-4f + 1e-2f * std::abs(a) : 1e-3f)) {
            UNSCOPED_INFO("pixel " << x << "," << y << " channel " << c << ": raster " << a << ", rays " << b);
            ++differ;
            break;
          }
        }
      }
    CHECK(compared > 1500);
    // A sample on an edge between two triangles of the ball may go to either (the rasterizer's
    // snapped top-left rule, Embree's floats): the other triangle's plane gives another
    // footprint. Measured: 1 pixel of 2043 (its footprint), none of their places.
    CHECK(differ <= 2);
  }
}

TEST_CASE("ray traced textures: a flat mirror keeps the footprint of the view", "[raytrace][texture]") {
  // Seen from straight above (parallel, 0.5 world units per pixel), a mirror at 45 degrees
  // (normal (0, 1, 1) / sqrt 2) sends the view along +y to a wall at y = 5 with (u, v) = (x, z):
  // one pixel right is half a unit in u, one pixel down half a unit up the wall (in v, so in t).
  Scene scene;
  Mesh mirror = make_quad(2.0);
  mirror.transform(glm::rotate(mat4(1.0), radians(-45.0), vec3(1, 0, 0)));
  Material m;
  m.color = {0, 0, 0, 1};
  m.ambient = 0;
  m.diffuse = 0;
  m.specular = 0;
  m.reflect = 1;
  scene.add(mirror, m);
  Mesh wall = make_quad(10.0);
  wall.transform(glm::translate(mat4(1.0), vec3(0, 5, 0)) * glm::rotate(mat4(1.0), radians(90.0), vec3(1, 0, 0)));
  for (const vec3& p : wall.positions) wall.uvs.emplace_back(p.x, p.z);
  scene.add(wall, emissive_texture(TextureMapping::uv, true));
  RenderOptions opt = traced(options_for(camera_down_z(10, Projection::parallel, 8.0), 16, 16));
  opt.shadows = false;
  const RenderResult r = render(scene, opt);
  int seen = 0;
  for (int y = 6; y < 10; ++y)
    for (int x = 6; x < 10; ++x) {
      INFO("pixel " << x << "," << y);
      CHECK(r.color.at(x, y, 0) == Approx(0.5f).margin(1e-3));
      CHECK(r.color.at(x, y, 1) == Approx(0.5f).margin(1e-3));
      CHECK(r.color.at(x, y, 2) == Approx(0.0f).margin(1e-3));
      ++seen;
    }
  CHECK(seen == 16);
}
