// Image files through OpenImageIO: round trips, colour encoding, atomic writes.
#include "r3d/io/image_io.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

using namespace r3d;
using namespace r3d::test;
namespace fs = std::filesystem;

namespace {

// Linear values spread over 0..1 (and, for float formats, beyond).
Image test_image(int w, int h, int channels, bool hdr = false) {
  Image im(w, h, channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < channels; ++c) {
        float v = std::fmod(0.37f * x + 0.61f * y + 0.23f * c, 1.0f);
        if (hdr) v = v * 5.0f - 1.0f;
        im.at(x, y, c) = v;
      }
  if (channels == 4 && !hdr)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) im.at(x, y, 3) = 1.0f;
  return im;
}

bool same_bytes(const Image& a, const Image& b) {
  return a.width() == b.width() && a.height() == b.height() && a.channels() == b.channels() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * std::size_t(a.width()) * a.height() * a.channels()) == 0;
}

}  // namespace

TEST_CASE("PNG round trip: 8-bit sRGB within half a code", "[io][image]") {
  TempDir dir;
  const Image im = test_image(13, 7, 4);
  const std::string path = dir.file("out.png");
  write_image(im, path);
  const Image back = read_image(path);
  REQUIRE(back.width() == 13);
  REQUIRE(back.height() == 7);
  REQUIRE(back.channels() == 4);
  for (int y = 0; y < 7; ++y)
    for (int x = 0; x < 13; ++x) {
      for (int c = 0; c < 3; ++c) {
        INFO("pixel " << x << ", " << y << " channel " << c);
        CHECK(std::abs(linear_to_srgb(back.at(x, y, c)) - linear_to_srgb(im.at(x, y, c))) <= 0.5f / 255 + 1e-5f);
      }
      CHECK(back.at(x, y, 3) == 1.0f);
    }
  CHECK(dir.entries() == 1);  // no temporary left beside it
}

TEST_CASE("PNG alpha: straight in the file, premultiplied in memory", "[io][image]") {
  TempDir dir;
  Image im(4, 1, 4);
  const float alphas[] = {0.0f, 0.25f, 0.5f, 1.0f};
  const float colour = srgb_to_linear(200 / 255.0f);
  for (int x = 0; x < 4; ++x) {
    for (int c = 0; c < 3; ++c) im.at(x, 0, c) = colour * alphas[x];
    im.at(x, 0, 3) = alphas[x];
  }
  write_image(im, dir.file("a.png"));
  // The raw file values: straight sRGB colour code 200, alpha as a code.
  const Image raw = read_data_image(dir.file("a.png"));
  for (int x = 1; x < 4; ++x) {
    CHECK(raw.at(x, 0, 0) == 200.0f);
    CHECK(raw.at(x, 0, 3) == std::round(alphas[x] * 255));
  }
  const Image back = read_image(dir.file("a.png"));
  for (int x = 0; x < 4; ++x) {
    const float a = std::round(alphas[x] * 255) / 255;
    CHECK(back.at(x, 0, 3) == Approx(a));
    CHECK(back.at(x, 0, 0) == Approx(colour * a).margin(1e-6));
  }
}

TEST_CASE("EXR round trip is exact and linear, values outside 0..1 included", "[io][image]") {
  TempDir dir;
  for (int channels : {1, 3, 4}) {
    INFO(channels << " channels");
    const Image im = test_image(9, 5, channels, true);
    const std::string path = dir.file("out" + std::to_string(channels) + ".exr");
    write_image(im, path);
    CHECK(same_bytes(read_image(path), im));
  }
}

TEST_CASE("data images keep integer ids exactly (16-bit PNG)", "[io][image]") {
  TempDir dir;
  Image ids(6, 3, 1);
  for (int i = 0; i < 18; ++i) ids.data()[i] = float(i * 3000 % 65536);
  write_data_image(ids, dir.file("ids.png"));
  CHECK(same_bytes(read_data_image(dir.file("ids.png")), ids));
  write_data_image(ids, dir.file("ids.exr"));
  CHECK(same_bytes(read_data_image(dir.file("ids.exr")), ids));
}

TEST_CASE("a failed write throws IoError and leaves no file behind", "[io][image]") {
  TempDir dir;
  const Image im = test_image(4, 4, 4);
  // Into a folder that does not exist.
  const std::string missing = dir.file("no/such/folder/out.png");
  CHECK_THROWS_AS(write_image(im, missing), IoError);
  CHECK_FALSE(fs::exists(missing));
  CHECK(dir.entries() == 0);
  // Onto a name taken by a non-empty folder: the rename fails after the temporary was written.
  fs::create_directories(dir.path() / "taken.png" / "inside");
  CHECK_THROWS_AS(write_image(im, dir.file("taken.png")), IoError);
  CHECK(fs::is_directory(dir.path() / "taken.png"));
  CHECK(dir.entries() == 1);
  // An unsupported format.
  CHECK_THROWS_AS(write_image(im, dir.file("out.xyz")), IoError);
  CHECK(dir.entries() == 1);
  CHECK_FALSE(is_writable_image_path("a.gif"));
  CHECK(is_writable_image_path("a.PNG"));
  CHECK(is_writable_image_path("a.exr"));
}

TEST_CASE("a successful write replaces an existing file", "[io][image]") {
  TempDir dir;
  const std::string path = dir.file("out.exr");
  write_image(test_image(4, 4, 3, true), path);
  const Image second = test_image(5, 2, 3, true);
  write_image(second, path);
  CHECK(same_bytes(read_image(path), second));
  CHECK(dir.entries() == 1);
}

TEST_CASE("reading a missing or malformed image throws IoError", "[io][image]") {
  TempDir dir;
  CHECK_THROWS_AS(read_image(dir.file("missing.png")), IoError);
  {
    std::ofstream garbage(dir.file("garbage.png"), std::ios::binary);
    garbage << "this is not a PNG file at all";
  }
  CHECK_THROWS_AS(read_image(dir.file("garbage.png")), IoError);
  CHECK_THROWS_AS(read_data_image(dir.file("garbage.png")), IoError);
}
