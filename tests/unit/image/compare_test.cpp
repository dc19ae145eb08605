// Image comparison on the 8-bit sRGB codes a file would hold.
#include "r3d/image/compare.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace r3d;

namespace {

// An opaque image whose pixel (x, y) has the sRGB code (4x + y) % 256 in every channel.
Image gradient(int w, int h) {
  Image im(w, h, 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = srgb_to_linear(float((4 * x + y) % 256) / 255.0f);
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = v;
      im.at(x, y, 3) = 1;
    }
  return im;
}

void set_code(Image& im, int x, int y, int code) {
  for (int c = 0; c < 3; ++c) im.at(x, y, c) = srgb_to_linear(code / 255.0f);
}

}  // namespace

TEST_CASE("compare_images: identical images pass with zero error", "[compare]") {
  const Image a = gradient(32, 16);
  const CompareResult r = compare_images(a, a, {});
  CHECK(r.pass);
  CHECK(r.pixels == 32 * 16);
  CHECK(r.compared == 32 * 16);
  CHECK(r.failed == 0);
  CHECK(r.coverage_mismatch == 0);
  CHECK(r.max_error == 0);
  CHECK(r.mean_error == 0);
  CHECK(std::isinf(r.psnr));
  CHECK(r.diff.width() == 32);
  CHECK(r.diff.channels() == 3);
}

TEST_CASE("compare_images: a difference of one code is under the default threshold", "[compare]") {
  const Image a = gradient(32, 16);
  Image b = a;
  set_code(b, 5, 7, (4 * 5 + 7) + 1);
  CompareResult r = compare_images(a, b, {});
  CHECK(r.pass);
  CHECK(r.failed == 0);
  CHECK(r.max_error == Approx(1 / 255.0).epsilon(1e-4));
  CHECK(r.max_x == 5);
  CHECK(r.max_y == 7);
  // Three codes are over it.
  set_code(b, 5, 7, (4 * 5 + 7) + 3);
  r = compare_images(a, b, {});
  CHECK_FALSE(r.pass);
  CHECK(r.failed == 1);
  CHECK(r.max_error == Approx(3 / 255.0).epsilon(1e-4));
  CHECK(r.rms_error == Approx(3 / 255.0 / std::sqrt(32.0 * 16)).epsilon(1e-3));
  // Unless a fraction of failing pixels is allowed.
  CompareOptions lenient;
  lenient.allowed_fraction = 1.0 / (32 * 16);
  CHECK(compare_images(a, b, lenient).pass);
  CompareOptions strict;
  strict.threshold = 0;
  set_code(b, 5, 7, (4 * 5 + 7) + 1);
  CHECK_FALSE(compare_images(a, b, strict).pass);
}

TEST_CASE("compare_images: an edge band masks differences near an id change", "[compare]") {
  const int w = 24, h = 12;
  const Image a = gradient(w, h);
  Image b = a;
  set_code(b, 13, 6, 0);  // far off, one pixel right of an id change at x = 12
  Image ids(w, h, 1);
  for (int y = 0; y < h; ++y)
    for (int x = 12; x < w; ++x) ids.at(x, y, 0) = 2;
  CompareOptions opt;
  opt.ids = &ids;
  opt.edge_band = 2;
  CompareResult r = compare_images(a, b, opt);
  CHECK(r.pass);
  CHECK(r.failed == 0);
  CHECK(r.masked == std::size_t(h) * 6);  // columns 9 .. 14 (edge pixels 11, 12 grown by 2)
  CHECK(r.compared == std::size_t(w * h) - r.masked);
  CHECK(r.diff.at(13, 6, 2) == 1.0f);  // masked pixels show blue
  // Without the ids, or without the band, it is a failure.
  opt.ids = nullptr;
  CHECK_FALSE(compare_images(a, b, opt).pass);
  opt.ids = &ids;
  opt.edge_band = 0;
  CHECK_FALSE(compare_images(a, b, opt).pass);
  // A difference away from the edge is not masked.
  Image c = a;
  set_code(c, 3, 6, 0);
  opt.edge_band = 2;
  CHECK_FALSE(compare_images(a, c, opt).pass);
}

TEST_CASE("compare_images: coverage differences count separately", "[compare]") {
  const Image a = gradient(16, 16);
  Image b = a;
  for (int c = 0; c < 4; ++c) b.at(8, 8, c) = 0;  // transparent in b only
  CompareResult r = compare_images(a, b, {});
  CHECK(r.coverage_mismatch == 1);
  CHECK(r.failed == 0);
  CHECK_FALSE(r.pass);
  CHECK(r.diff.at(8, 8, 0) == 1.0f);
  CHECK(r.diff.at(8, 8, 2) == 1.0f);
  CompareOptions opt;
  opt.allowed_coverage = 1.0 / 256;
  CHECK(compare_images(a, b, opt).pass);
  // A coverage change is an edge: a band masks it.
  opt = {};
  opt.edge_band = 1;
  r = compare_images(a, b, opt);
  CHECK(r.pass);
  CHECK(r.masked == 21);  // the 5 pixels of the coverage change, grown by 1
}

TEST_CASE("compare_images compares straight colour: premultiplied pixels that match pass",
          "[compare]") {
  Image a(4, 4, 4), b(4, 4, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x) {
      const float v = srgb_to_linear(0.6f);
      for (int c = 0; c < 3; ++c) {
        a.at(x, y, c) = v * 0.75f;  // premultiplied by alpha 0.75
        b.at(x, y, c) = v * 0.75f;
      }
      a.at(x, y, 3) = b.at(x, y, 3) = 0.75f;
    }
  CHECK(compare_images(a, b, {}).pass);
  b.at(1, 1, 0) = srgb_to_linear(0.7f) * 0.75f;
  CHECK_FALSE(compare_images(a, b, {}).pass);
}

TEST_CASE("compare_images rejects images of different sizes", "[compare]") {
  CHECK_THROWS_AS(compare_images(Image(4, 4), Image(4, 5), {}), UsageError);
  Image ids(3, 3, 1);
  CompareOptions opt;
  opt.ids = &ids;
  CHECK_THROWS_AS(compare_images(Image(4, 4), Image(4, 4), opt), UsageError);
}
