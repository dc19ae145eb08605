// The seed's lighting model, which is exactly POV-Ray's finish (see docs/pipeline.md):
//   I = Ka*C*Ia + sum over lights Ip*(Kd*C*max(N.L, 0) + Ks*max(N.H, 0)^n),
// C the surface colour, Ia = 1 white ambient, H = normalize(L + V), specular untinted and only
// where the light reaches the surface (N.L > 0). All vectors world space, colours linear.
#pragma once

#include "r3d/scene/light.h"
#include "r3d/scene/material.h"
#include "r3d/shading/shadow_map.h"

#include <glm/glm.hpp>

#include <cmath>
#include <memory>
#include <vector>

namespace r3d {

struct ShadingLight {
  bool directional = true;
  glm::vec3 direction{0, 0, 1};  // directional: unit, towards the light
  glm::vec3 position{0};         // point light
  glm::vec3 radiance{1};         // colour * intensity
  bool shadows = false;          // the light asks for shadows (Light::shadows after overrides)
  std::shared_ptr<const ShadowMap> shadow;  // its shadow map, when shadows are drawn
};

std::vector<ShadingLight> shading_lights(const std::vector<Light>& lights);

// x^e for x in [0, 1]: repeated squaring when e is a small whole number (the usual case,
// several times faster than pow and within a few ulps of it), pow otherwise.
inline float specular_power(float x, float e) {
  const int k = int(e);
  if (float(k) != e || k < 0 || k > 1024) return std::pow(x, e);
  float r = 1.0f, b = x;
  for (int i = k; i; i >>= 1, b *= b)
    if (i & 1) r *= b;
  return r;
}

// One light's diffuse and specular term at p (colour c, lit by `light` unshadowed), zero where
// the light is behind the surface. n: unit shading normal facing the viewer; v: unit vector
// towards the eye. The ray tracer weighs it by the light's visibility.
inline glm::vec3 light_term(const Material& m, const glm::vec3& c, const ShadingLight& light, const glm::vec3& p,
                            const glm::vec3& n, const glm::vec3& v) {
  const glm::vec3 l = light.directional ? light.direction : glm::normalize(light.position - p);
  const float ndotl = glm::dot(n, l);
  if (ndotl <= 0.0f) return glm::vec3(0.0f);
  glm::vec3 term = m.diffuse * ndotl * c;
  const glm::vec3 h = glm::normalize(l + v);
  const float ndoth = glm::dot(n, h);
  if (ndoth > 0.0f && m.specular > 0.0f) term += glm::vec3(m.specular * specular_power(ndoth, m.shininess));
  return light.radiance * term;
}

// n: unit shading normal facing the viewer; v: unit vector towards the eye; p: the point.
inline glm::vec3 shade_point(const Material& m, const std::vector<ShadingLight>& lights,
                             const glm::vec3& p, const glm::vec3& n, const glm::vec3& v) {
  const glm::vec3 c(m.color);
  glm::vec3 out = m.ambient * c;
  for (const auto& light : lights) out += light_term(m, c, light, p, n, v);
  return out;
}

}  // namespace r3d
