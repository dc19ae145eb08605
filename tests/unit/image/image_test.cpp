// The Image container.
#include "r3d/image/image.h"

#include <catch2/catch.hpp>

using namespace r3d;

TEST_CASE("Image stores rows top to bottom, channels interleaved", "[image]") {
  Image im(3, 2, 4, 0.5f);
  CHECK(im.width() == 3);
  CHECK(im.height() == 2);
  CHECK(im.channels() == 4);
  CHECK_FALSE(im.empty());
  for (int i = 0; i < 3 * 2 * 4; ++i) REQUIRE(im.data()[i] == 0.5f);
  im.at(2, 1, 3) = 7;
  CHECK(im.data()[(1 * 3 + 2) * 4 + 3] == 7);
  CHECK(im.pixel(1, 1) == im.data() + (1 * 3 + 1) * 4);
  Image copy = im;
  CHECK(copy == im);
  copy.at(0, 0, 0) = 1;
  CHECK_FALSE(copy == im);
  CHECK(Image().empty());
}

TEST_CASE("Image::uninitialized has the requested shape", "[image]") {
  Image im = Image::uninitialized(5, 4, 3);
  CHECK(im.width() == 5);
  CHECK(im.height() == 4);
  CHECK(im.channels() == 3);
  for (int i = 0; i < 5 * 4 * 3; ++i) im.data()[i] = float(i);  // every element is writable
  CHECK(im.at(4, 3, 2) == 59.0f);
}
