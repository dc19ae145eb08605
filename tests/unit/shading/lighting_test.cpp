// The lighting model I = Ka*C + sum Ip*(Kd*C*(N.L) + Ks*(N.H)^n), evaluated directly.
#include "r3d/shading/lighting.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace r3d;

namespace {

Material plain(float ka, float kd, float ks, float n, glm::vec3 c) {
  Material m;
  m.color = glm::vec4(c, 1);
  m.ambient = ka;
  m.diffuse = kd;
  m.specular = ks;
  m.shininess = n;
  return m;
}

Light directional(const vec3& dir, const vec3& color = vec3(1), double intensity = 1) {
  Light l;
  l.direction = dir;
  l.color = color;
  l.intensity = intensity;
  return l;
}

}  // namespace

TEST_CASE("shading_lights normalises directions and folds colour and intensity", "[shading]") {
  Light p;
  p.kind = Light::Kind::point;
  p.position = {1, 2, 3};
  const auto ls = shading_lights({directional({0, 3, 4}, {0.5, 1, 0.25}, 2), p,
                                  directional({0, 0, 0})});  // the zero direction is dropped
  REQUIRE(ls.size() == 2);
  CHECK(ls[0].directional);
  CHECK(ls[0].direction.y == Approx(0.6f));
  CHECK(ls[0].direction.z == Approx(0.8f));
  CHECK(ls[0].radiance == glm::vec3(1, 2, 0.5f));
  CHECK_FALSE(ls[1].directional);
  CHECK(ls[1].position == glm::vec3(1, 2, 3));
}

TEST_CASE("shade_point: Lambert at 60 degrees is cos 60", "[shading]") {
  const auto ls = shading_lights({directional({std::sin(radians(60)), 0, std::cos(radians(60))})});
  const glm::vec3 out = shade_point(plain(0, 1, 0, 1, glm::vec3(1)), ls, {0, 0, 0}, {0, 0, 1}, {0, 0, 1});
  for (int c = 0; c < 3; ++c) CHECK(out[c] == Approx(0.5).margin(1e-6));
}

TEST_CASE("shade_point: ambient, diffuse and specular terms follow the formula", "[shading]") {
  const glm::vec3 c(0.8f, 0.5f, 0.25f);
  const float ka = 0.2f, kd = 0.6f, ks = 0.5f, n = 10;
  // Light 60 degrees from the normal, viewer along the normal: H is 30 degrees off.
  const auto ls = shading_lights({directional({std::sin(radians(60)), 0, std::cos(radians(60))},
                                              {1, 0.5, 0.25}, 2)});
  const glm::vec3 out = shade_point(plain(ka, kd, ks, n, c), ls, {0, 0, 0}, {0, 0, 1}, {0, 0, 1});
  const glm::vec3 ip = glm::vec3(2.0f, 1.0f, 0.5f);
  const double spec = ks * std::pow(std::cos(radians(30)), n);
  for (int k = 0; k < 3; ++k) CHECK(out[k] == Approx(ka * c[k] + ip[k] * (kd * c[k] * 0.5 + spec)).margin(1e-6));
}

TEST_CASE("shade_point: a light behind the surface adds nothing, not even specular", "[shading]") {
  const auto ls = shading_lights({directional({std::sin(radians(120)), 0, std::cos(radians(120))})});
  // The viewer is on the light's side of the half-vector: N.H > 0 but N.L < 0.
  const glm::vec3 v = glm::normalize(glm::vec3(-1, 0, 1));
  const glm::vec3 out = shade_point(plain(0.25f, 0.7f, 1.0f, 2, glm::vec3(1, 0.5f, 0)), ls, {0, 0, 0}, {0, 0, 1}, v);
  CHECK(out.x == Approx(0.25f));
  CHECK(out.y == Approx(0.125f));
  CHECK(out.z == Approx(0.0f).margin(1e-7));
}

TEST_CASE("shade_point: point lights shine from their position, lights add up", "[shading]") {
  Light p;
  p.kind = Light::Kind::point;
  p.position = {0, 0, 8};
  // Straight above: N.L = 1. The directional one at 60 degrees adds cos 60.
  const auto ls = shading_lights({p, directional({0, std::sin(radians(60)), std::cos(radians(60))})});
  const glm::vec3 out = shade_point(plain(0, 0.5f, 0, 1, glm::vec3(1)), ls, {0, 0, 0}, {0, 0, 1}, {0, 0, 1});
  CHECK(out.x == Approx(0.5f * (1 + 0.5f)));
  // Seen from a point off to the side, the point light's angle changes: L = (0,-6,8)/10.
  const glm::vec3 o2 = shade_point(plain(0, 1, 0, 1, glm::vec3(1)), shading_lights({p}), {0, 6, 0}, {0, 0, 1}, {0, 0, 1});
  CHECK(o2.x == Approx(0.8f));
}
