// Renderer behaviour: determinism, back-face culling, AOVs, line modes, argument checks.
#include "r3d/render/renderer.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"
#include "render/render_util.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

using namespace r3d;
using namespace r3d::test;

namespace {

// A sphere of more than one setup chunk (16384 triangles), a cube and a ground quad, in
// front of one another, with the default camera and light.
Scene busy_scene() {
  Scene s;
  s.add(make_uv_sphere(1.0, 128, 96, {0, 0, 1}));
  Material red;
  red.color = {0.8f, 0.1f, 0.1f, 1};
  s.add(make_cube(0.6, {1.2, -1.0, 0.6}), red);
  Material grey;
  grey.color = {0.5f, 0.5f, 0.5f, 0.6f};
  grey.lighting = Lighting::gouraud;
  s.add(make_quad(3.0), grey);
  return s;
}

// Looking along +y at the origin from y = -distance, z up.
Camera front_camera(double distance, Projection projection = Projection::perspective) {
  Camera cam;
  cam.eye = {0, -distance, 0};
  cam.center = {0, 0, 0};
  cam.up = {0, 0, 1};
  cam.projection = projection;
  return cam;
}

Mesh inside_out(Mesh m) {
  for (auto& t : m.triangles) std::swap(t.y, t.z);
  return m;
}

}  // namespace

TEST_CASE("the image does not depend on threads, scanline mode or band order", "[render][determinism]") {
  const Scene scene = busy_scene();
  REQUIRE(scene.objects[0].mesh->triangle_count() > 16384);
  for (int aa : {1, 3}) {
    RenderOptions opt;
    opt.width = 97;  // not a multiple of the 16-row bands
    opt.height = 61;
    opt.aa = aa;
    opt.want_depth = opt.want_id = opt.want_normal = true;
    opt.threads = 1;
    const RenderResult ref = render(scene, opt);
    REQUIRE(covered_pixels(ref.color) == 97 * 61);  // opaque background
    for (unsigned threads : {1u, 2u, 3u})
      for (bool scanline : {false, true}) {
        INFO("aa " << aa << " threads " << threads << " scanline " << scanline);
        opt.threads = threads;
        opt.scanline = scanline;
        const RenderResult r = render(scene, opt);
        CHECK(same_bytes(r.color, ref.color));
        CHECK(same_bytes(r.depth, ref.depth));
        CHECK(same_bytes(r.id, ref.id));
        CHECK(same_bytes(r.normal, ref.normal));
      }
  }
}

TEST_CASE("8-bit output: the sRGB bytes of the float image, at any thread count and in scanline mode",
          "[render][determinism]") {
  Scene scene = busy_scene();
  Material clear;  // see-through layers composited over the row before it is encoded
  clear.color = {0.2f, 0.3f, 0.9f, 0.4f};
  scene.add(make_cube(0.5, {-0.8, -1.2, 0.2}), clear);
  for (int aa : {1, 2}) {
    RenderOptions opt;
    opt.width = 97;
    opt.height = 61;
    opt.aa = aa;
    opt.threads = 1;
    const RenderResult ref = render(scene, opt);
    std::vector<std::uint8_t> want(std::size_t(97) * 61 * 4);
    premultiplied_to_srgb8(ref.color.data(), std::size_t(97) * 61, want.data());
    opt.srgb8 = true;
    for (unsigned threads : {1u, 2u, 3u})
      for (bool scanline : {false, true}) {
        INFO("aa " << aa << " threads " << threads << " scanline " << scanline);
        opt.threads = threads;
        opt.scanline = scanline;
        const RenderResult r = render(scene, opt);
        CHECK(r.color.empty());
        CHECK(r.srgb8 == want);
      }
  }
}

TEST_CASE("runs of samples shaded as one batch give the colours of the per-sample path",
          "[render][determinism]") {
  // Without AOVs each run of a triangle's samples in a row is stepped and lit as a batch;
  // asking for depth sends every sample of a 1x image through the per-sample path instead.
  // The two round differently, so the colours agree to float precision, not bit for bit.
  // Triangles tens of samples wide, smooth (15 degrees apart), flat and Gouraud shaded.
  Scene scene = busy_scene();
  scene.objects[0].mesh = std::make_shared<const Mesh>(make_uv_sphere(1.0, 24, 16, {0, 0, 1}));
  RenderOptions opt;
  opt.width = 320;
  opt.height = 240;
  opt.threads = 1;
  const RenderResult batched = render(scene, opt);
  opt.want_depth = true;
  const RenderResult single = render(scene, opt);
  float worst = 0;
  for (int y = 0; y < opt.height; ++y)
    for (int x = 0; x < opt.width; ++x)
      for (int k = 0; k < 4; ++k) worst = std::max(worst, std::abs(batched.color.at(x, y, k) - single.color.at(x, y, k)));
  CHECK(worst < 1e-4f);
  CHECK(covered_pixels(batched.color) == opt.width * opt.height);
}

TEST_CASE("the image does not depend on the order of the objects' triangles at equal depth",
          "[render][determinism]") {
  // Two coincident quads (z-fighting): the lower primitive id wins everywhere, every run.
  Scene s;
  Material a = lambert_white(), b = lambert_white();
  a.color = {1, 0, 0, 1};
  b.color = {0, 0, 1, 1};
  s.add(make_quad(1.0), a);
  s.add(make_quad(1.0), b);
  s.lights = {directional_light({0, 0, 1})};
  RenderOptions opt = options_for(camera_down_z(5, Projection::parallel, 1.5), 32, 32);
  opt.want_id = true;
  const RenderResult r = render(s, opt);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) {
      REQUIRE(r.id.at(x, y, 0) == 1.0f);
      REQUIRE(r.color.at(x, y, 0) == Approx(1.0f));
    }
}

TEST_CASE("closed meshes are back-face culled, two-sided ones are not", "[render][culling]") {
  // From inside a closed cube every face points away: nothing is drawn.
  Scene scene;
  scene.add(make_cube(2.0));
  REQUIRE_FALSE(scene.objects[0].two_sided);
  Camera inside;
  inside.eye = {0, 0, 0};
  inside.center = {0, 1, 0};
  inside.up = {0, 0, 1};
  inside.fov = 60;
  RenderOptions opt = options_for(inside, 24, 16);
  opt.want_id = true;
  opt.transparent = true;
  RenderResult r = render(scene, opt);
  CHECK(covered_pixels(r.color) == 0);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) REQUIRE(r.id.at(x, y, 0) == 0.0f);
  // The same cube drawn two-sided: every pixel sees a face.
  scene.objects[0].two_sided = true;
  r = render(scene, opt);
  CHECK(covered_pixels(r.color) == 24 * 16);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 24; ++x) REQUIRE(r.id.at(x, y, 0) == 1.0f);
}

TEST_CASE("culling removes the faces turned away: an inside-out cube shows its far side",
          "[render][culling]") {
  // Camera 10 in front of a unit cube: the near face is at depth 9, the far one at 11.
  RenderOptions opt = options_for(front_camera(10), 33, 33);
  opt.want_depth = opt.want_id = true;
  Scene normal;
  normal.add(make_cube(1.0));
  Scene flipped;
  flipped.add(inside_out(make_cube(1.0)));
  REQUIRE_FALSE(flipped.objects[0].two_sided);  // still closed and consistently oriented
  const RenderResult rn = render(normal, opt), rf = render(flipped, opt);
  CHECK(rn.id.at(16, 16, 0) == 1.0f);
  CHECK(rf.id.at(16, 16, 0) == 1.0f);
  CHECK(rn.depth.at(16, 16, 0) == Approx(9.0).epsilon(1e-5));
  CHECK(rf.depth.at(16, 16, 0) == Approx(11.0).epsilon(1e-5));
  // Drawn two-sided the near face hides the far one again.
  flipped.objects[0].two_sided = true;
  CHECK(render(flipped, opt).depth.at(16, 16, 0) == Approx(9.0).epsilon(1e-5));
}

TEST_CASE("AOVs: id is the object index + 1, depth the distance, background 0 and +inf",
          "[render][aov]") {
  Scene scene;
  scene.add(make_cube(0.5, {-1, 0, 0}));
  scene.add(make_cube(0.5, {1, 1, 0}));  // farther back by 1
  const int w = 64, h = 32;
  Camera cam = front_camera(10, Projection::parallel);
  cam.view_height = 2.0;
  RenderOptions opt = options_for(cam, w, h);
  opt.want_depth = opt.want_id = opt.want_normal = true;
  const RenderResult r = render(scene, opt);
  REQUIRE(r.depth.channels() == 1);
  REQUIRE(r.id.channels() == 1);
  REQUIRE(r.normal.channels() == 3);
  // The view is 4 wide: x = -2 .. 2 over 64 pixels; cube 1 covers x in [-1.5, -0.5].
  const int x1 = 16, x2 = 48, y = 16;
  CHECK(r.id.at(x1, y, 0) == 1.0f);
  CHECK(r.id.at(x2, y, 0) == 2.0f);
  CHECK(r.depth.at(x1, y, 0) == Approx(9.5).epsilon(1e-6));
  CHECK(r.depth.at(x2, y, 0) == Approx(10.5).epsilon(1e-6));
  for (int x : {x1, x2}) {  // the front faces look at -y
    CHECK(r.normal.at(x, y, 0) == Approx(0.0f).margin(1e-6));
    CHECK(r.normal.at(x, y, 1) == Approx(-1.0f));
    CHECK(r.normal.at(x, y, 2) == Approx(0.0f).margin(1e-6));
  }
  // Between the cubes and at the corners: background.
  for (int x : {0, 32, w - 1}) {
    CHECK(r.id.at(x, y, 0) == 0.0f);
    CHECK(r.depth.at(x, y, 0) == std::numeric_limits<float>::infinity());
    for (int k = 0; k < 3; ++k) CHECK(r.normal.at(x, y, k) == 0.0f);
  }
  // AOVs are only made when asked for.
  RenderOptions plain = options_for(cam, w, h);
  const RenderResult p = render(scene, plain);
  CHECK(p.depth.empty());
  CHECK(p.id.empty());
  CHECK(p.normal.empty());
}

TEST_CASE("hidden-line drawings show feature edges only, not the diagonals of faces",
          "[render][lines]") {
  Scene scene;
  Material m = lambert_white();
  m.color = {1, 1, 1, 1};
  scene.add(make_cube(1.0), m);
  Camera cam = front_camera(10, Projection::parallel);
  cam.view_height = 4.0;
  const int n = 81;  // the cube spans pixels 20 .. 60; its front face's diagonal runs through 40,40
  RenderOptions opt = options_for(cam, n, n);
  opt.draw = DrawMode::hidden_line;
  opt.background = {1, 1, 1, 1};
  const RenderResult r = render(scene, opt);
  const float line = 0.15f;
  CHECK(r.color.at(40, 40, 0) == Approx(1.0f));  // on the diagonal: not a feature
  CHECK(r.color.at(30, 50, 0) == Approx(1.0f));  // inside the face
  CHECK(r.color.at(5, 5, 0) == Approx(1.0f));    // background
  CHECK(r.color.at(20, 40, 0) == Approx(line));  // the face's left edge at x = -1
  CHECK(r.color.at(40, 20, 0) == Approx(line));  // and its top edge
}

TEST_CASE("wireframes show hidden edges, hidden-line drawings do not", "[render][lines]") {
  Scene scene;
  Material m = lambert_white();
  scene.add(make_cube(1.0), m);
  Camera cam = front_camera(5);
  cam.fov = 45;
  const int n = 101;
  // The back face (distance 6) has its left edge at NDC x = -1 / (6 tan 22.5), pixel 30,
  // inside the front face (distance 4), which spans pixels 20 .. 81.
  const double edge_px = (-1 / (6 * std::tan(radians(22.5))) * 0.5 + 0.5) * n;
  REQUIRE(std::abs(edge_px - 30.5) < 0.4);
  RenderOptions opt = options_for(cam, n, n);
  opt.background = {1, 1, 1, 1};
  opt.want_id = true;
  opt.draw = DrawMode::wireframe;
  const RenderResult wire = render(scene, opt);
  opt.draw = DrawMode::hidden_line;
  const RenderResult hidden = render(scene, opt);
  const float line = 0.15f;
  CHECK(wire.color.at(30, 50, 0) == Approx(line));
  CHECK(hidden.color.at(30, 50, 0) == Approx(1.0f));
  for (const RenderResult* r : {&wire, &hidden}) {
    CHECK(r->color.at(50, 40, 0) == Approx(1.0f));  // inside the front face, off every edge
    CHECK(r->color.at(50, 50, 0) == Approx(1.0f));  // on the front face's diagonal
    CHECK(r->color.at(50, 50, 3) == Approx(1.0f));
  }
  // The hidden-line surface is still there for the AOVs.
  CHECK(hidden.id.at(50, 50, 0) == 1.0f);
}

TEST_CASE("render_into reuses the result's images and leaves nothing of the previous frame",
          "[render][determinism]") {
  const Scene a = busy_scene();
  Scene b;
  b.add(make_cube(0.5));
  RenderOptions opt;
  opt.width = 40;
  opt.height = 30;
  opt.threads = 2;
  opt.want_depth = opt.want_id = true;
  RenderResult reused;
  render_into(a, opt, reused);
  const float* pixels = reused.color.data();
  render_into(b, opt, reused);
  CHECK(reused.color.data() == pixels);  // same size: the same memory
  const RenderResult fresh = render(b, opt);
  CHECK(same_bytes(reused.color, fresh.color));
  CHECK(same_bytes(reused.depth, fresh.depth));
  CHECK(same_bytes(reused.id, fresh.id));
  // Another size, and AOVs no longer wanted.
  opt.width = 24;
  opt.want_depth = opt.want_id = false;
  render_into(a, opt, reused);
  CHECK(same_bytes(reused.color, render(a, opt).color));
  CHECK(reused.depth.empty());
  CHECK(reused.id.empty());
}

TEST_CASE("render rejects impossible image sizes", "[render]") {
  Scene scene;
  scene.add(make_cube(1.0));
  RenderOptions opt;
  opt.width = 0;
  CHECK_THROWS_AS(render(scene, opt), UsageError);
  opt.width = 10;
  opt.aa = 0;
  CHECK_THROWS_AS(render(scene, opt), UsageError);
  opt.aa = 2;
  opt.height = 40000;  // 80000 samples high
  CHECK_THROWS_AS(render(scene, opt), UsageError);
}

TEST_CASE("shading_mesh adds split vertex normals only when smooth shading needs them", "[render]") {
  Scene scene;
  scene.add(make_cube(1.0));
  const Object& o = scene.objects[0];
  Material flat, lines, phong;
  flat.lighting = Lighting::flat;
  lines.draw = DrawMode::hidden_line;  // lit as phong, were it drawn as a surface
  CHECK(shading_mesh(o, flat) == o.mesh);
  CHECK(shading_mesh(o, lines) == o.mesh);
  const auto smooth = shading_mesh(o, phong);
  REQUIRE(smooth->has_normals());
  CHECK(smooth->vertex_count() == 24);  // split at the 90-degree creases
  Mesh with = make_quad(1.0);
  with.normals.assign(4, vec3(0, 0, 1));
  scene.add(with);
  Material gouraud;
  gouraud.lighting = Lighting::gouraud;
  CHECK(shading_mesh(scene.objects[1], gouraud) == scene.objects[1].mesh);
}
