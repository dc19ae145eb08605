// Shadow maps: the scene's depth rendered from a light as if the light were the viewer, with the
// project's own rasterizer (raster/), then looked up for every shaded sample.
//
// A directional light gets one orthographic map fitted to the scene's bounding sphere. A point
// light outside the bounding sphere gets one perspective map whose frustum just holds the
// sphere; a point light inside it (or close to it) gets a cube of six 90-degree maps.
// Every caster is drawn two-sided (no culling), so open surfaces cast shadows too.
// See-through casters (a transmittance above 0) are kept per texel as a list of layers, so
// the light reaching a point is the product of the transmittances of the layers in front of
// it: POV-Ray's transmit.
#pragma once

#include "r3d/geometry/mesh.h"
#include "r3d/math/types.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace r3d {

struct ShadowLayer {
  float depth;          // distance along the light's axis
  float transmittance;  // fraction of the light let through
};

struct ShadowFace {
  mat4 view{1.0};            // world -> light view (right-handed, looking down -z)
  mat4 view_proj{1.0};       // world -> light clip space
  double near_plane = 0, far_plane = 0;  // light view distances
  double tan_half = 0;       // perspective: tan of half the field of view (0: orthographic)
  double half_width = 0;     // orthographic: half the side of the map, world units
  std::vector<float> depth;  // size x size, row 0 at the top: distance along the light's axis, +inf = nothing
  // See-through layers nearer than depth, per texel nearest first: texel i has
  // layers[layer_start[i] .. layer_start[i + 1]). Both empty when nothing is see-through.
  std::vector<std::uint32_t> layer_start;
  std::vector<ShadowLayer> layers;
};

class ShadowMap {
 public:
  // Draws `casters` (world space) into maps of size x size texels for a light: directional
  // (`towards_light` is the unit direction towards it) or a point light at `position`.
  // `bounds` must hold every point that is shaded. Deterministic for any thread count.
  // transmittance: per caster, the fraction of light it lets through (0 = opaque, the default
  // when empty; 1 casts nothing).
  static std::shared_ptr<const ShadowMap> build(bool directional, const glm::dvec3& towards_light,
                                                const glm::dvec3& position, const std::vector<const Mesh*>& casters,
                                                const Bounds& bounds, int size, unsigned threads,
                                                const std::vector<float>& transmittance = {});

  // The fraction of the light reaching world point p (0 = in shadow, 1 = lit), from 2 x 2
  // texels weighted bilinearly (percentage-closer filtering), each attenuated by the
  // see-through layers in front of p. n: the surface's unit normal
  // (either side), for the slope-scaled bias.
  float visibility(const glm::vec3& p, const glm::vec3& n) const noexcept;

  int size() const { return size_; }
  const std::vector<ShadowFace>& faces() const { return faces_; }

 private:
  bool directional_ = true;
  glm::dvec3 towards_light_{0, 0, 1};
  glm::dvec3 position_{0};
  int size_ = 0;
  double epsilon_ = 0;  // constant part of the bias, world units
  std::vector<ShadowFace> faces_;
};

}  // namespace r3d
