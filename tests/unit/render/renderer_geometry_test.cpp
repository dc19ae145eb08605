// Where things land on screen: projected silhouettes, near-plane clipping, and
// perspective-correct interpolation, all against analytic projections.
#include "r3d/render/renderer.h"

#include "render/render_util.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace r3d;
using namespace r3d::test;

namespace {

struct Extent { int row = 0, column = 0; };

// Covered pixels along the middle row and the middle column.
Extent middle_extent(const Image& color) {
  Extent e;
  for (int x = 0; x < color.width(); ++x) e.row += color.at(x, color.height() / 2, 3) > 0;
  for (int y = 0; y < color.height(); ++y) e.column += color.at(color.width() / 2, y, 3) > 0;
  return e;
}

double alpha_sum(const Image& color) {
  double s = 0;
  for (int y = 0; y < color.height(); ++y)
    for (int x = 0; x < color.width(); ++x) s += color.at(x, y, 3);
  return s;
}

// Eye 1 above the ground plane z = 0, looking horizontally along +y.
Camera ground_camera(double fov) {
  Camera cam;
  cam.eye = {0, 0, 1};
  cam.center = {0, 10, 1};
  cam.up = {0, 0, 1};
  cam.fov = fov;
  return cam;
}

}  // namespace

TEST_CASE("a sphere's silhouette radius matches the perspective projection", "[render][geometry]") {
  const double r = 1, d = 4, fov = 40;
  const int w = 241, h = 201;  // odd: the optical axis runs through a pixel centre
  Scene scene;
  scene.add(make_uv_sphere(r, 256, 128));
  REQUIRE_FALSE(scene.objects[0].two_sided);  // closed
  RenderOptions opt = options_for(camera_down_z(d, Projection::perspective, fov), w, h);
  opt.transparent = true;
  opt.threads = 2;
  // The silhouette is a circle of angular radius asin(r/d) around the axis.
  const double radius = std::tan(std::asin(r / d)) / std::tan(radians(fov) / 2) * h / 2;
  REQUIRE(radius == Approx(71.29).epsilon(1e-3));  // sanity of the formula itself

  const RenderResult one = render(scene, opt);
  const Extent e = middle_extent(one.color);
  CHECK(std::abs(e.row - 2 * radius) <= 1.0);
  CHECK(std::abs(e.column - 2 * radius) <= 1.0);
  CHECK(std::sqrt(covered_pixels(one.color) / kPi) == Approx(radius).margin(0.2));

  // With 3x3 samples the coverage-weighted area pins the radius down further.
  opt.aa = 3;
  const RenderResult aa = render(scene, opt);
  CHECK(std::sqrt(alpha_sum(aa.color) / kPi) == Approx(radius).margin(0.05));
}

TEST_CASE("a sphere's silhouette radius matches the parallel projection", "[render][geometry]") {
  Scene scene;
  scene.add(make_uv_sphere(1.0, 256, 128));
  const double view_height = 3.1;
  const int w = 161, h = 201;
  RenderOptions opt = options_for(camera_down_z(10, Projection::parallel, view_height), w, h);
  opt.transparent = true;
  opt.aa = 3;
  const double radius = 1.0 / (view_height / 2) * h / 2;
  const RenderResult res = render(scene, opt);
  CHECK(std::sqrt(alpha_sum(res.color) / kPi) == Approx(radius).margin(0.05));
  opt.aa = 1;
  const Extent e = middle_extent(render(scene, opt).color);
  CHECK(std::abs(e.row - 2 * radius) <= 1.0);
  CHECK(std::abs(e.column - 2 * radius) <= 1.0);
}

TEST_CASE("a ground quad with vertices behind the eye is clipped, not dropped", "[render][geometry]") {
  // Corners at y = -1000 are behind the eye; the quad must still fill everything below the
  // horizon (which is at the middle of the image, the far edge 0.05 pixels under it).
  Scene scene;
  scene.add(make_quad(1000.0));
  const int w = 80, h = 60;
  const double fov = 60;
  RenderOptions opt = options_for(ground_camera(fov), w, h);
  opt.transparent = true;
  opt.want_depth = true;
  const RenderResult res = render(scene, opt);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      INFO("pixel " << x << ", " << y);
      if (y < h / 2) REQUIRE(res.color.at(x, y, 3) == 0.0f);
      if (y > h / 2) REQUIRE(res.color.at(x, y, 3) == 1.0f);
    }
  // And the depth there is the analytic distance to the plane along the view direction, taken
  // at the pixel centre (with 3x3 samples: the middle one).
  const double t = std::tan(radians(fov) / 2);
  opt.aa = 3;
  const RenderResult res3 = render(scene, opt);
  for (int y = h / 2 + 1; y < h; ++y) {
    const double ny = 1 - (y + 0.5) / h * 2;  // < 0 below the horizon
    const double want = 1 / (-ny * t);
    INFO("row " << y);
    for (const RenderResult* r : {&res, &res3}) {
      CHECK(r->depth.at(7, y, 0) == Approx(want).epsilon(1e-4));
      CHECK(r->depth.at(w - 3, y, 0) == Approx(want).epsilon(1e-4));
    }
  }
}

TEST_CASE("depth and normals are interpolated perspective-correctly", "[render][geometry]") {
  // A triangle on the ground plane seen at a grazing angle, with vertex normals that vary
  // across it. Both the depth (the hit point's distance along +y) and the interpolated normal
  // are affine in world space, not in screen space.
  const vec3 A(-6, 1.5, 0), B(6, 1.5, 0), C(0, 30, 0);
  Mesh tri = make_triangle(A, B, C);
  const vec3 nA(0, 0, 1), nB = glm::normalize(vec3(1, 0, 1)), nC = glm::normalize(vec3(0, 1, 2));
  tri.normals = {nA, nB, nC};
  Scene scene;
  Material m;
  m.lighting = Lighting::phong;
  scene.add(tri, m);
  const int w = 96, h = 64;
  const double fov = 50, t = std::tan(radians(fov) / 2), aspect = double(w) / h;
  RenderOptions opt = options_for(ground_camera(fov), w, h);
  opt.want_depth = opt.want_id = opt.want_normal = true;
  const RenderResult res = render(scene, opt);

  // NDC of a world point on the ground (eye at z = 1, right = +x, forward = +y).
  auto ndc = [&](const vec3& q) { return vec2(q.x / (q.y * t * aspect), (q.z - 1) / (q.y * t)); };
  const vec2 sa = ndc(A), sb = ndc(B), sc = ndc(C);
  auto bary2 = [](vec2 p, vec2 a, vec2 b, vec2 c) {
    const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
    const double l1 = ((p.x - a.x) * (c.y - a.y) - (c.x - a.x) * (p.y - a.y)) / det;
    const double l2 = ((b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y)) / det;
    return vec3(1 - l1 - l2, l1, l2);
  };
  int checked = 0, affine_would_fail = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (res.id.at(x, y, 0) != 1.0f) continue;
      const vec2 p(( x + 0.5) / w * 2 - 1, 1 - (y + 0.5) / h * 2);
      // The ray through the pixel centre meets the ground at distance s along +y.
      const double s = 1 / (-p.y * t);
      const vec3 hit(p.x * t * aspect * s, s, 0);
      const vec3 b = bary2(vec2(hit), vec2(A), vec2(B), vec2(C));  // world barycentrics
      const vec3 n = glm::normalize(b.x * nA + b.y * nB + b.z * nC);
      INFO("pixel " << x << ", " << y);
      // The sample is inside the triangle, give or take the edge pixels.
      if (b.x < 1e-3 || b.y < 1e-3 || b.z < 1e-3) continue;
      CHECK(res.depth.at(x, y, 0) == Approx(s).epsilon(1e-5));
      for (int k = 0; k < 3; ++k) CHECK(res.normal.at(x, y, k) == Approx(n[k]).margin(1e-4));
      // What interpolating affinely on screen would have given.
      const vec3 bs = bary2(p, sa, sb, sc);
      const double affine_depth = bs.x * A.y + bs.y * B.y + bs.z * C.y;
      const vec3 affine_n = glm::normalize(bs.x * nA + bs.y * nB + bs.z * nC);
      if (std::abs(affine_depth - s) > 0.05 * s && glm::length(affine_n - n) > 1e-2) ++affine_would_fail;
      ++checked;
    }
  CHECK(checked > 300);
  CHECK(affine_would_fail > checked / 2);  // the check above tells the two apart
}

TEST_CASE("Gouraud colours are the vertex colours interpolated perspective-correctly",
          "[render][geometry]") {
  // The ground triangle again: each vertex is lit with its own normal and view vector, and the
  // pixel gets the world-barycentric mix of the three colours (not the lit mixed normal).
  const vec3 P[3] = {{-6, 1.5, 0}, {6, 1.5, 0}, {0, 30, 0}};
  const vec3 N[3] = {{0, 0, 1}, glm::normalize(vec3(1, 0, 1)), glm::normalize(vec3(0, 1, 2))};
  Mesh tri = make_triangle(P[0], P[1], P[2]);
  tri.normals = {N[0], N[1], N[2]};
  Material m;
  m.lighting = Lighting::gouraud;
  m.color = {0.9f, 0.5f, 0.2f, 1};
  m.ambient = 0.1f;
  m.diffuse = 0.6f;
  m.specular = 0.4f;
  m.shininess = 8;
  Scene scene;
  scene.add(tri, m);
  Light light;
  light.direction = {0.3, -0.6, 0.7};
  scene.lights = {light};
  const int w = 96, h = 64;
  const double fov = 50, t = std::tan(radians(fov) / 2), aspect = double(w) / h;
  const Camera cam = ground_camera(fov);
  RenderOptions opt = options_for(cam, w, h);
  opt.want_id = true;
  const RenderResult res = render(scene, opt);
  // The vertex colours, from the formula.
  const vec3 l = glm::normalize(light.direction);
  vec3 lit[3];
  for (int i = 0; i < 3; ++i) {
    const vec3 v = glm::normalize(cam.eye - P[i]);
    const double ndotl = std::max(0.0, glm::dot(N[i], l));
    const double spec = ndotl > 0 ? m.specular * std::pow(std::max(0.0, glm::dot(N[i], glm::normalize(l + v))), m.shininess) : 0;
    for (int k = 0; k < 3; ++k) lit[i][k] = m.ambient * m.color[k] + m.diffuse * m.color[k] * ndotl + spec;
  }
  int checked = 0, phong_would_fail = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (res.id.at(x, y, 0) != 1.0f) continue;
      const vec2 p((x + 0.5) / w * 2 - 1, 1 - (y + 0.5) / h * 2);
      const double s = 1 / (-p.y * t);
      const vec2 hit(p.x * t * aspect * s, s);
      // World barycentrics of the hit point.
      const vec2 a(P[0]), b(P[1]), c(P[2]);
      const double det = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
      const double l1 = ((hit.x - a.x) * (c.y - a.y) - (c.x - a.x) * (hit.y - a.y)) / det;
      const double l2 = ((b.x - a.x) * (hit.y - a.y) - (hit.x - a.x) * (b.y - a.y)) / det;
      const double l0 = 1 - l1 - l2;
      if (l0 < 1e-3 || l1 < 1e-3 || l2 < 1e-3) continue;  // edge pixels
      const vec3 want = l0 * lit[0] + l1 * lit[1] + l2 * lit[2];
      INFO("pixel " << x << ", " << y);
      for (int k = 0; k < 3; ++k) CHECK(res.color.at(x, y, k) == Approx(want[k]).margin(1e-4));
      // Lighting the interpolated normal instead gives something else.
      const vec3 n = glm::normalize(l0 * N[0] + l1 * N[1] + l2 * N[2]);
      const vec3 v = glm::normalize(cam.eye - vec3(hit, 0));
      const double ndotl = std::max(0.0, glm::dot(n, l));
      const double phong = m.ambient * m.color[0] + m.diffuse * m.color[0] * ndotl +
                           m.specular * std::pow(std::max(0.0, glm::dot(n, glm::normalize(l + v))), m.shininess);
      phong_would_fail += std::abs(phong - want[0]) > 1e-3;
      ++checked;
    }
  CHECK(checked > 300);
  CHECK(phong_would_fail > checked / 2);
}
