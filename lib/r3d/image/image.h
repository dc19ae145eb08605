// An image of linear float pixels, row 0 at the top.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace r3d {

// Leaves new elements uninitialised (for buffers that are written in full right away).
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U> struct rebind { using other = DefaultInitAllocator<U>; };
  DefaultInitAllocator() = default;
  template <class U> DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U> void construct(U* p) noexcept { ::new (static_cast<void*>(p)) U; }
  template <class U, class... A> void construct(U* p, A&&... a) { ::new (static_cast<void*>(p)) U(std::forward<A>(a)...); }
};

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
  std::vector<float, DefaultInitAllocator<float>> pixels_;
};

}  // namespace r3d
