// The lighting model (lighting.h) for many points at once, in structure-of-arrays form so the
// compiler vectorizes it (and an AVX2 clone is picked at run time where the CPU has it). The
// arithmetic is the same IEEE operations in the same order on every path, with no fused
// multiply-add, so the result does not depend on the CPU.
#pragma once

#include "r3d/shading/lighting.h"

#include <glm/glm.hpp>

#include <cstddef>
#include <vector>

namespace r3d {

struct LightingBatch {
  std::size_t size = 0;
  // Inputs per point: position (world, homogeneous: the point is (px, py, pz) / pw) and normal
  // facing the viewer (any non-zero length).
  std::vector<float> px, py, pz, pw, nx, ny, nz;
  // The surface colour C per point (linear RGB), read when light_batch is told so (textures).
  std::vector<float> cr, cg, cb;
  // Output: linear RGB.
  std::vector<float> r, g, b;
  // Scratch.
  std::vector<float> vx, vy, vz, spec_base, spec, squares, vis;

  void clear() { size = 0; }
  // Makes room for n points; size is set by the caller.
  void reserve(std::size_t n);
};

// Lights points [begin, end) of the batch, all of one material; `colored`: with the colours
// cr, cg, cb of the points rather than the material's colour. A light with a shadow map
// reaches each point in the fraction its map gives (diffuse and specular alike, as POV-Ray). eye: the camera position
// (perspective) or, with perspective false, `view_dir` is the constant unit vector towards the
// viewer.
void light_batch(LightingBatch& batch, std::size_t begin, std::size_t end, const Material& material,
                 const std::vector<ShadingLight>& lights, bool perspective, const glm::vec3& eye,
                 const glm::vec3& view_dir, bool colored = false);

}  // namespace r3d
