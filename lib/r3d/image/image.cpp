#include "r3d/image/image.h"

namespace r3d {

Image::Image(int width, int height, int channels, float fill)
    : width_(width), height_(height), channels_(channels),
      pixels_(std::size_t(width) * height * channels, fill) {}

}  // namespace r3d
