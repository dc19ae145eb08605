#include "r3d/image/image.h"

namespace r3d {

Image::Image(int width, int height, int channels, float fill)
    : width_(width), height_(height), channels_(channels),
      pixels_(std::size_t(width) * height * channels, fill) {}

Image Image::uninitialized(int width, int height, int channels) {
  Image im;
  im.width_ = width;
  im.height_ = height;
  im.channels_ = channels;
  im.pixels_.resize(std::size_t(width) * height * channels);
  return im;
}

}  // namespace r3d
