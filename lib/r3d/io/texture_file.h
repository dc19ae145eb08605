// Image textures from files: a TextureSampler (image/texture_sampler.h) over OpenImageIO's
// TextureSystem in the OpenImageIO plugin, which is loaded only when a texture is used.
#pragma once

#include "r3d/core/error.h"
#include "r3d/image/image.h"
#include "r3d/image/texture_sampler.h"

#include <memory>
#include <string>

namespace r3d {

struct TextureFile {
  std::shared_ptr<const TextureSampler> sampler;
  int width = 0, height = 0;
  bool srgb = false;  // OpenImageIO says the file is sRGB-encoded (decoded to linear light before filtering)
};

// Opens `path` and reads it through once (a damaged image fails here, not while rendering).
// Throws IoError at `where` ("cannot read the texture 'x.png': ...") when the file is missing,
// not an image or damaged, or the plugin cannot be loaded.
TextureFile open_texture_file(const std::string& path, const SourceLoc& where = {});

// A texture from pixels in memory: linear values, one channel (grey) or three or more (RGB;
// a fourth is ignored), row 0 the image's top. Made MIP-mapped by the plugin, so it is
// filtered as a file is. Throws IoError when the plugin cannot be loaded or cannot make it.
TextureFile texture_from_pixels(const Image& pixels);

}  // namespace r3d
