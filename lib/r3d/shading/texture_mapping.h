// Surface colours from textures (scene/texture.h), for both renderers: the mappings from a
// place on the surface to image coordinates, their footprints for the filter, and the checker.
// A renderer gives each sample's place and its neighbours' (the footprint); what a neighbour
// is (the next sample of the raster, a ray differential) is the renderer's business.
#pragma once

#include "r3d/geometry/mesh.h"
#include "r3d/math/types.h"
#include "r3d/scene/texture.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace r3d {

// A texture as one object draws it.
struct PlacedTexture {
  const Texture* texture = nullptr;
  // World -> pattern space: the texture's frame, divided by its scale (all but the uv mapping).
  glm::mat4 pattern{1.0f};
  // On the uv mapping of an image: each vertex's (u, v) divided by the scale ((0, 0) where
  // the mesh has none).
  bool on_uvs = false;
  std::vector<glm::vec2> uv;
  // Colours are multiplied by this: a see-through object's alpha (premultiplied, as its colour).
  float weight = 1.0f;

  // What texture_colors takes as the place of the point with barycentrics b on triangle t,
  // whose corners are at `corner` in the world: (u, v, 0) on the uv mapping, else the point.
  glm::vec3 place(const glm::vec3 corner[3], const uvec3& t, const glm::vec3& b) const {
    if (on_uvs) return glm::vec3(b.x * uv[t.x] + b.y * uv[t.y] + b.z * uv[t.z], 0.0f);
    return b.x * corner[0] + b.y * corner[1] + b.z * corner[2];
  }
};

// The texture t as drawn on mesh m (whose uvs it reads on the uv mapping; without any, (0, 0)).
PlacedTexture place_texture(const Texture& t, const Mesh& m, float weight);

// The surface colours of `count` samples: each sample's place and its neighbours' in x and
// in y (the footprint: the places one sample step away on the same surface plane). Writes
// linear RGB, times the weight, into r, g, b. The result depends on each sample's own values
// only, never on the batch it came in.
void texture_colors(const PlacedTexture& t, std::size_t count, const glm::vec3* at, const glm::vec3* right,
                    const glm::vec3* below, float* r, float* g, float* b);

}  // namespace r3d
