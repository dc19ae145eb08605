// The BVH's two builders (BvhBuild: Embree's Morton-code and SAH builders): each gives the
// same bytes for any thread count (the builder runs on the render's threads), both find the
// same surfaces, and the automatic rule is the Morton builder.
#include "r3d/raytrace/ray_tracer.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <cstring>
#include <memory>

using namespace r3d;
using namespace r3d::test;

namespace {

// A 40 x 40 grid of unit tiles (shared edges: ties between triangles) under a 60k-triangle
// ball, seen from above at a slant, lit with shadows.
TraceSetup tiles_and_ball(BvhBuild bvh, unsigned threads) {
  TraceSetup s;
  s.width = 96;
  s.height = 72;
  s.threads = threads;
  s.bvh = bvh;
  const glm::dvec3 eye(3, -14, 12);
  s.world_to_clip = glm::perspective(radians(45.0), 96.0 / 72.0, 1.0, 60.0) *
                    glm::lookAt(eye, glm::dvec3(0), glm::dvec3(0, 0, 1));
  s.eye = glm::vec3(eye);
  s.forward = glm::normalize(-glm::vec3(eye));
  Mesh floor;
  for (int i = -20; i < 20; ++i)
    for (int j = -20; j < 20; ++j) {
      Mesh t = make_quad(0.5);
      t.transform(glm::translate(mat4(1.0), vec3(i + 0.5, j + 0.5, 0)));
      floor.append(t);
    }
  s.objects.push_back({std::make_shared<const Mesh>(floor), Material{}, true});
  s.objects.push_back({std::make_shared<const Mesh>(make_uv_sphere(3.0, 250, 121, {0, 0, 3})), Material{}, true});
  TraceLight light;
  light.light.direction = glm::normalize(glm::vec3(-1, -2, 3));
  light.light.shadows = true;
  s.lights = {light};
  return s;
}

Image traced(const TraceSetup& s) {
  const RayTracer tracer(s);
  Image color(s.width, s.height, 4);
  tracer.trace_rows(0, s.height, {&color}, s.threads);
  return color;
}

bool same_bytes(const Image& a, const Image& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.pixel(0, 0), b.pixel(0, 0), sizeof(float) * 4 * a.width() * a.height()) == 0;
}

}  // namespace

TEST_CASE("ray traced BVH: each builder gives the same bytes at 1, 2 and 3 threads", "[raytrace]") {
  REQUIRE(tiles_and_ball(BvhBuild::fast, 1).objects[1].mesh->triangles.size() >= 60000);
  Image first[2];
  int k = 0;
  for (BvhBuild b : {BvhBuild::fast, BvhBuild::thorough}) {
    first[k] = traced(tiles_and_ball(b, 1));
    for (unsigned threads : {2u, 3u}) {
      INFO((b == BvhBuild::fast ? "fast" : "thorough") << ", " << threads << " threads");
      CHECK(same_bytes(first[k], traced(tiles_and_ball(b, threads))));
    }
    ++k;
  }
  // Both trees hold the same triangles: the images differ at most where a ray meets an edge
  // two triangles share, which either may report.
  int differ = 0, covered = 0;
  for (int y = 0; y < 72; ++y)
    for (int x = 0; x < 96; ++x) {
      covered += first[0].at(x, y, 3) > 0;
      for (int c = 0; c < 4; ++c)
        if (std::abs(first[0].at(x, y, c) - first[1].at(x, y, c)) > 1e-4f) {
          ++differ;
          break;
        }
    }
  CHECK(covered > 96 * 72 / 2);
  CHECK(differ <= 96 * 72 / 200);
  // The automatic rule is the Morton builder.
  CHECK(same_bytes(first[0], traced(tiles_and_ball(BvhBuild::automatic, 2))));
}
