// Surface colours from textures (scene/texture.h): the mappings from a place on the surface to
// image coordinates, their footprints for the filter, and the checker pattern.
#include "r3d/shading/texture_mapping.h"

#include "r3d/image/texture_sampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace r3d {
namespace {

// POV-Ray's checker moves a point on a cell boundary into the cell above it, so that a face
// lying on a boundary (a floor at z = 0) is one colour rather than rounding noise.
constexpr float kCheckerTolerance = 1e-4f;

// The angle around z from +x towards +y, in turns [0, 1).
float turns(const glm::vec3& q) {
  const float a = std::atan2(q.y, q.x) * (0.5f / std::numbers::pi_v<float>);
  return a < 0.0f ? a + 1.0f : a;
}

// (u, v) of a place: uv mapping, the interpolated coordinates; else the world point taken to
// pattern space and projected.
glm::vec2 mapped(TextureMapping mapping, const glm::mat4& pattern, const glm::vec3& place) {
  if (mapping == TextureMapping::uv) return {place.x, place.y};
  const glm::vec3 q(pattern * glm::vec4(place, 1.0f));
  switch (mapping) {
    case TextureMapping::planar: return {q.x, q.y};
    case TextureMapping::cylindrical: return {turns(q), q.z};
    default: {
      const float len = glm::length(q);
      const float lat = len > 0.0f ? std::asin(std::clamp(q.z / len, -1.0f, 1.0f)) : 0.0f;
      return {turns(q), 0.5f + lat / std::numbers::pi_v<float>};
    }
  }
}

// The change of u from one place to its neighbour; around the seam of an angle (0 = 1 turn)
// the short way.
float step(float from, float to, bool angular) {
  float d = to - from;
  if (angular) d -= std::round(d);
  return d;
}

struct Lookups {
  std::vector<float> s, t, dsdx, dtdx, dsdy, dtdy, rgb;
  void resize(std::size_t n) {
    for (auto* v : {&s, &t, &dsdx, &dtdx, &dsdy, &dtdy}) v->resize(n);
    rgb.resize(3 * n);
  }
};

}  // namespace

PlacedTexture place_texture(const Texture& t, const Mesh& m, float weight) {
  PlacedTexture p;
  p.texture = &t;
  p.weight = weight;
  const vec3 inv_scale = 1.0 / t.scale;
  if (t.mapping == TextureMapping::uv && !t.is_checker()) {  // the checker is a solid pattern
    p.on_uvs = true;
    p.uv.resize(m.positions.size(), glm::vec2(0.0f));
    if (m.has_uvs())
      for (std::size_t i = 0; i < m.uvs.size(); ++i) p.uv[i] = glm::vec2(m.uvs[i] * vec2(inv_scale));
  } else {
    mat4 s(1.0);
    for (int k = 0; k < 3; ++k) s[k][k] = inv_scale[k];
    p.pattern = glm::mat4(s * t.frame);
  }
  return p;
}

void texture_colors(const PlacedTexture& o, std::size_t count, const glm::vec3* at, const glm::vec3* right,
                    const glm::vec3* below, float* r, float* g, float* b) {
  const Texture& tex = *o.texture;
  const float w = o.weight;
  if (tex.is_checker()) {
    for (std::size_t i = 0; i < count; ++i) {
      const glm::vec3 q = glm::vec3(o.pattern * glm::vec4(at[i], 1.0f)) + kCheckerTolerance;
      const long cell = long(std::floor(q.x)) + long(std::floor(q.y)) + long(std::floor(q.z));
      const glm::vec3 c = tex.colors[cell & 1] * w;
      r[i] = c.r;
      g[i] = c.g;
      b[i] = c.b;
    }
    return;
  }
  thread_local Lookups l;
  l.resize(count);
  const bool angular = tex.mapping == TextureMapping::cylindrical || tex.mapping == TextureMapping::spherical;
  for (std::size_t i = 0; i < count; ++i) {
    const glm::vec2 a = mapped(tex.mapping, o.pattern, at[i]);
    const glm::vec2 x = mapped(tex.mapping, o.pattern, right[i]);
    const glm::vec2 y = mapped(tex.mapping, o.pattern, below[i]);
    // Image coordinates run down the image, v up it.
    l.s[i] = a.x;
    l.t[i] = 1.0f - a.y;
    l.dsdx[i] = step(a.x, x.x, angular);
    l.dtdx[i] = -(x.y - a.y);
    l.dsdy[i] = step(a.x, y.x, angular);
    l.dtdy[i] = -(y.y - a.y);
  }
  const TextureLookups q{count, l.s.data(), l.t.data(), l.dsdx.data(), l.dtdx.data(), l.dsdy.data(), l.dtdy.data()};
  tex.image->sample(q, tex.wrap, tex.filter, l.rgb.data());
  for (std::size_t i = 0; i < count; ++i) {
    r[i] = l.rgb[3 * i] * w;
    g[i] = l.rgb[3 * i + 1] * w;
    b[i] = l.rgb[3 * i + 2] * w;
  }
}

}  // namespace r3d
