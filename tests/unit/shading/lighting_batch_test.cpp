// The vectorized lighting batch computes the same model as shade_point.
#include "r3d/shading/lighting_batch.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace r3d;

TEST_CASE("specular_power is x^e", "[shading]") {
  for (float x : {0.0f, 0.1f, 0.5f, 0.9f, 0.999f, 1.0f})
    for (float e : {0.0f, 1.0f, 2.0f, 7.0f, 32.0f, 100.0f, 1024.0f, 2.5f, 33.3f, 5000.0f}) {
      INFO(x << " ^ " << e);
      CHECK(specular_power(x, e) == Approx(std::pow(double(x), double(e))).epsilon(1e-5).margin(1e-30));
    }
}

TEST_CASE("light_batch agrees with shade_point", "[shading]") {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1, 1), u01(0, 1);
  std::vector<Light> lights(3);
  lights[0].direction = {0.3, -0.5, 0.8};
  lights[1].direction = {-0.7, 0.2, 0.4};
  lights[1].color = {1, 0.5, 0.25};
  lights[1].intensity = 0.8;
  lights[2].kind = Light::Kind::point;
  lights[2].position = {2, 3, 4};
  const auto sl = shading_lights(lights);
  // Runs of points, each run one material; whole and fractional exponents.
  const std::size_t runs[] = {0, 1, 40, 41, 130, 257};
  std::vector<Material> mats;
  for (std::size_t r = 0; r + 1 < std::size(runs); ++r) {
    Material m;
    m.color = {u01(rng), u01(rng), u01(rng), 1};
    m.ambient = u01(rng) * 0.3f;
    m.diffuse = u01(rng);
    m.specular = u01(rng);
    m.shininess = (r % 2) ? float(1 + 13 * r) : 1.5f + u01(rng) * 50;
    mats.push_back(m);
  }
  for (bool perspective : {true, false}) {
    INFO("perspective " << perspective);
    const glm::vec3 eye(0.5f, -6, 3), view_dir = glm::normalize(glm::vec3(0.1f, -1, 0.5f));
    const std::size_t n = runs[std::size(runs) - 1];
    LightingBatch bt;
    bt.reserve(n);
    bt.size = n;
    std::vector<glm::vec3> points(n), normals(n);
    for (std::size_t i = 0; i < n; ++i) {
      points[i] = {u(rng), u(rng), u(rng)};
      normals[i] = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
      // Inputs may be homogeneous positions and unnormalised normals.
      const float w = 0.5f + u01(rng), len = 0.25f + u01(rng);
      bt.px[i] = points[i].x * w; bt.py[i] = points[i].y * w; bt.pz[i] = points[i].z * w; bt.pw[i] = w;
      bt.nx[i] = normals[i].x * len; bt.ny[i] = normals[i].y * len; bt.nz[i] = normals[i].z * len;
    }
    for (std::size_t r = 0; r + 1 < std::size(runs); ++r)
      light_batch(bt, runs[r], runs[r + 1], mats[r], sl, perspective, eye, view_dir);
    for (std::size_t r = 0; r + 1 < std::size(runs); ++r)
      for (std::size_t i = runs[r]; i < runs[r + 1]; ++i) {
        const glm::vec3 v = perspective ? glm::normalize(eye - points[i]) : view_dir;
        const glm::vec3 want = shade_point(mats[r], sl, points[i], normals[i], v);
        INFO("point " << i << " of run " << r);
        CHECK(bt.r[i] == Approx(want.r).margin(1e-5));
        CHECK(bt.g[i] == Approx(want.g).margin(1e-5));
        CHECK(bt.b[i] == Approx(want.b).margin(1e-5));
      }
  }
}
