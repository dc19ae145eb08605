// Filtered look-ups into an image texture. An interface, so that the renderer need not know
// where the image lives: io/texture_file.h implements it with OpenImageIO's TextureSystem
// (MIP-maps, anisotropic filtering) in the OpenImageIO plugin.
#pragma once

#include <cstddef>

namespace r3d {

// What lies outside the image's [0, 1] square: the image again, its edge texels, or black.
enum class TextureWrap { repeat, clamp, black };

// How texels are combined for a look-up: over the footprint (anisotropic, along its long axis,
// or trilinear, between two MIP levels), or at one point of the full-size image (bilinear, or
// the closest texel), which is what POV-Ray's image_map does (interpolate 2, or none).
enum class TextureFilter { anisotropic, trilinear, bilinear, closest };

// `count` look-ups: image coordinates s (0 at the left edge, 1 at the right) and t (0 at the
// top row, 1 at the bottom), and how much each changes from one sample to the next in x and
// in y (the footprint that picks the MIP level and the filter's shape).
struct TextureLookups {
  std::size_t count = 0;
  const float *s = nullptr, *t = nullptr;
  const float *dsdx = nullptr, *dtdx = nullptr, *dsdy = nullptr, *dtdy = nullptr;
};

class TextureSampler {
 public:
  virtual ~TextureSampler() = default;
  // Writes 3 * count linear RGB values (a grey image gives grey). Deterministic: the same
  // look-ups give the same values whatever the thread and whatever was looked up before.
  virtual void sample(const TextureLookups& lookups, TextureWrap wrap, TextureFilter filter,
                      float* rgb) const noexcept = 0;
};

}  // namespace r3d
