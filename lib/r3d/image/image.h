// An image of linear float pixels, row 0 at the top.
#pragma once

#include "r3d/core/uninit_vector.h"

#include <cstddef>
#include <vector>

namespace r3d {

class Image {
 public:
  Image() = default;
  Image(int width, int height, int channels = 4, float fill = 0.0f);
  // An image whose pixels are not set: the caller writes every one.
  static Image uninitialized(int width, int height, int channels);

  int width() const { return width_; }
  int height() const { return height_; }
  int channels() const { return channels_; }
  bool empty() const { return pixels_.empty(); }

  float* data() { return pixels_.data(); }
  const float* data() const { return pixels_.data(); }
  float* pixel(int x, int y) { return pixels_.data() + (std::size_t(y) * width_ + x) * channels_; }
  const float* pixel(int x, int y) const {
    return pixels_.data() + (std::size_t(y) * width_ + x) * channels_;
  }
  float& at(int x, int y, int c) { return pixel(x, y)[c]; }
  float at(int x, int y, int c) const { return pixel(x, y)[c]; }

  bool operator==(const Image& o) const = default;

 private:
  int width_ = 0, height_ = 0, channels_ = 0;
  UninitVector<float> pixels_;  // written in full right after sizing
};

}  // namespace r3d
