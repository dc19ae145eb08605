// The renderer's per-frame working data (internal to lib/r3d/render).
#pragma once

#include "r3d/core/uninit_vector.h"
#include "r3d/raster/lines.h"
#include "r3d/raster/rasterizer.h"
#include "r3d/render/renderer.h"
#include "r3d/shading/lighting.h"
#include "r3d/shading/texture_mapping.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <vector>

namespace r3d::detail {

constexpr std::size_t kChunkTriangles = 16384;
constexpr int kBandPixelRows = 16;
constexpr float kLineDarkening = 0.15f;  // lines are the material colour, darkened

struct PreparedObject {
  const Object* object = nullptr;
  std::shared_ptr<const Mesh> mesh;  // with vertex normals when the shading needs them
  // mesh->triangles' data: the shading loads a triangle per run of samples, and each pointer
  // less to follow on the way is a dependent load less.
  const uvec3* triangles = nullptr;
  Material material;
  CullMode cull = CullMode::back;
  bool casts_shadows = true;
  // Alpha under 1: drawn into per-sample fragment lists, two-sided, its material colour
  // premultiplied by alpha (so lighting gives POV-Ray's a*(ambient + diffuse) + specular).
  bool see_through = false;
  std::uint32_t first_prim = 0;
  // Per-vertex arrays are filled in parallel by the vertex stage, so they are sized without
  // being zeroed first.
  UninitVector<glm::vec4> clip;      // per vertex, clip space
  UninitVector<std::uint8_t> outcode;   // per vertex, planes it is outside of (raster/clip.h)
  UninitVector<ScreenVertex> screen;    // per vertex, projected (valid where outcode is 0)
  UninitVector<glm::vec3> pos;       // per vertex, world space
  UninitVector<glm::vec3> nrm;       // per vertex, world space (phong, gouraud)
  std::vector<glm::vec3> lit;       // per vertex colour (gouraud): ambient and unshadowed lights
  std::vector<std::vector<glm::vec3>> lit_shadowed;  // per shadowed light (Frame::shadowed), per vertex
  std::vector<std::uint8_t> edges;  // per triangle feature-edge bits (hidden-line, wireframe)
  // Textured (material.texture): how its texture is placed on it (shading/texture_mapping.h).
  PlacedTexture texture;
};

struct Chunk {
  BinnedTriangles opaque, see_through;
};

struct Frame {
  int width = 0, height = 0;  // samples
  int aa = 1;
  float guard = 1;
  int band_rows = 0;  // sample rows per band
  int bands = 0;
  mat4 view_proj{1.0};
  glm::vec3 eye{0}, forward{0, 0, -1};
  bool perspective = true;
  glm::vec4 background{0};  // premultiplied
  std::vector<ShadingLight> lights;
  std::vector<std::size_t> shadowed;  // indices of the lights with a shadow map
  std::vector<PreparedObject> objects;
  std::vector<std::unique_ptr<Object>> extra_objects;  // drawn but not the scene's: the axes
  std::vector<Chunk> chunks;
  std::uint32_t prim_count = 0;
  bool any_see_through = false;
  // Wireframe edges, drawn over everything; tag = index into line_colors + 1.
  std::vector<ScreenSegment> segments;
  std::vector<glm::vec4> line_colors;  // premultiplied
};

// AOV values of one row of samples, filled when asked for.
struct RowAovs {
  float* depth = nullptr;       // width floats
  float* id = nullptr;          // width floats
  glm::vec3* normal = nullptr;  // width vectors
};

// Shades one row of the visibility buffer: rgba[4 * col ...] gets the premultiplied sample
// colour of every column (the background where keys[col] is empty, and outside `covered`,
// whose keys are not read). layer: the keys are one layer of see-through fragments, shaded
// without the background (0 where empty).
void shade_row(const Frame& frame, const VisKey* keys, int row, RowSpan covered, float* rgba, const RowAovs& aovs,
               bool layer = false);

}  // namespace r3d::detail
