// What colours a surface point by point instead of the material's one colour: an image (from a
// file, through image/texture_sampler.h) placed by a mapping, or the checker pattern. The
// lighting model is unchanged: the texture's colour is C in it (material.h).
#pragma once

#include "r3d/image/texture_sampler.h"
#include "r3d/math/types.h"

#include <glm/glm.hpp>

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace r3d {

// How a point of the surface finds its place (u, v) in the image, in the texture's frame
// (Texture::frame) divided by its scale; u runs left to right and v bottom to top, one copy
// of the image per unit:
//   uv           the mesh's own texture coordinates (OBJ vt, PLY u,v);
//   planar       (x, y): the image lies on the x-y plane and is seen from +z;
//   cylindrical  u = the angle around z from +x towards +y over 360 degrees, v = z;
//   spherical    u as cylindrical, v = 1/2 + latitude / 180 degrees (0 at -z, 1 at +z).
// They are POV-Ray's uv_mapping and map_type 0, 2 and 1 with its y axis turned to our z.
enum class TextureMapping { uv, planar, cylindrical, spherical };

struct Texture {
  // An image texture: its file (for messages and the POV-Ray export) and its sampler.
  std::string file;
  std::shared_ptr<const TextureSampler> image;
  bool srgb = true;  // the file's values are sRGB-encoded (as OpenImageIO says): the export says so
  TextureWrap wrap = TextureWrap::repeat;
  TextureFilter filter = TextureFilter::anisotropic;
  TextureMapping mapping = TextureMapping::uv;
  // Or, with no image, POV-Ray's checker: cubes of side 1 in the pattern space, alternately
  // colours[0] and colours[1] (linear RGB), colours[0] in the cube at the origin.
  glm::vec3 colors[2] = {glm::vec3(1), glm::vec3(0)};
  // Pattern space: a world point p maps to frame * p, divided by scale component by component
  // (uv mapping: the coordinates (u, v) are divided by scale.x and scale.y).
  mat4 frame{1.0};
  vec3 scale{1.0};

  bool is_checker() const { return !image; }
};

// "anisotropic", "trilinear", "bilinear" or "closest" (the language's, the CLI's and Python's
// names); nullopt for anything else.
inline std::optional<TextureFilter> parse_texture_filter(std::string_view name) {
  if (name == "anisotropic") return TextureFilter::anisotropic;
  if (name == "trilinear") return TextureFilter::trilinear;
  if (name == "bilinear") return TextureFilter::bilinear;
  if (name == "closest") return TextureFilter::closest;
  return std::nullopt;
}

}  // namespace r3d
