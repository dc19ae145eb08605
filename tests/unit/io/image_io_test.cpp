// Image files (PNG through libpng, the rest through the OpenImageIO plugin): round trips,
// colour encoding, the exact bytes of a PNG, atomic writes.
#include "r3d/io/image_io.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"
#include "test_util.h"

#include <catch2/catch.hpp>
#include <zlib.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string_view>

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

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

std::string from_hex(std::string_view hex) {
  std::string out;
  for (std::size_t i = 0; i + 1 < hex.size(); i += 2) out += char(std::stoi(std::string(hex.substr(i, 2)), nullptr, 16));
  return out;
}

std::string be32(std::uint32_t v) { return {char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; }

std::string png_chunk(const std::string& type, const std::string& body) {
  const std::string typed = type + body;
  return be32(std::uint32_t(body.size())) + typed +
         be32(std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()))));
}

// A PNG file of the given header and filtered rows (`raw`), with chunks before the data.
std::string png_file(int w, int h, int depth, int colour_type, const std::string& raw, const std::string& chunks = "",
                     int interlace = 0) {
  std::string packed(compressBound(uLong(raw.size())), '\0');
  uLongf size = uLongf(packed.size());
  compress(reinterpret_cast<Bytef*>(packed.data()), &size, reinterpret_cast<const Bytef*>(raw.data()), uLong(raw.size()));
  packed.resize(size);
  const std::string ihdr = be32(std::uint32_t(w)) + be32(std::uint32_t(h)) +
                           std::string{char(depth), char(colour_type), 0, 0, char(interlace)};
  return std::string("\x89PNG\r\n\x1a\n", 8) + png_chunk("IHDR", ihdr) + chunks + png_chunk("IDAT", packed) +
         png_chunk("IEND", "");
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

TEST_CASE("a PNG holds the bytes premultiplied_to_srgb8 gives (the renderer's 8-bit output)", "[io][image]") {
  TempDir dir;
  Image im(37, 5, 4);
  std::uint32_t seed = 12345;
  auto next = [&] { return (seed = seed * 1664525u + 1013904223u) >> 8; };
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 37; ++x) {
      const float a = (x % 3 == 0) ? 1.0f : float(next() % 1000) / 999.0f;
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = a * float(next() % 100000) / 90000.0f;
      im.at(x, y, 3) = a;
    }
  write_image(im, dir.file("a.png"));
  std::vector<std::uint8_t> bytes(std::size_t(37) * 5 * 4);
  premultiplied_to_srgb8(im.data(), std::size_t(37) * 5, bytes.data());
  const Image raw = read_data_image(dir.file("a.png"));
  std::size_t wrong = 0;
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 37; ++x)
      for (int c = 0; c < 4; ++c) wrong += raw.at(x, y, c) != float(bytes[(std::size_t(y) * 37 + x) * 4 + c]);
  CHECK(wrong == 0);
  // write_srgb8_image of those bytes is the very file.
  CHECK(stores_srgb8_rgba(dir.file("b.png")));
  CHECK(stores_srgb8_rgba(dir.file("b.tif")));
  CHECK_FALSE(stores_srgb8_rgba(dir.file("b.jpg")));
  CHECK_FALSE(stores_srgb8_rgba(dir.file("b.exr")));
  CHECK_THROWS_AS(write_srgb8_image(bytes.data(), 37, 5, dir.file("b.jpg")), IoError);
  write_srgb8_image(bytes.data(), 37, 5, dir.file("b.png"));
  auto slurp = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  CHECK(slurp(dir.file("a.png")) == slurp(dir.file("b.png")));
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

TEST_CASE("PNG bytes: OpenImageIO's chunks, then the row groups' image data", "[io][image]") {
  // The chunks before the image data are those OpenImageIO 2.4 wrote (uint8 sRGB RGBA with
  // straight alpha; a uint16 data image), which wrote every PNG before libpng was called
  // directly; the image data is io/png_deflate's (Paeth, Sub or Up per row, run lengths). Any
  // change to these bytes changes the gallery's.
  TempDir dir;
  Image im(4, 3, 4);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 4; ++x) {
      const float a = x == 3 && y == 2 ? 128 / 255.0f : 1.0f;
      const int codes[] = {x * 60 + y * 20, 255 - x * 50, y * 100};
      for (int c = 0; c < 3; ++c) im.at(x, y, c) = srgb_to_linear(codes[c] / 255.0f) * a;
      im.at(x, y, 3) = a;
    }
  write_image(im, dir.file("rgba.png"));
  const std::string rgba_header =
      from_hex("89504e470d0a1a0a0000000d4948445200000004000000030806000000b4f4aec60000000467414d"
               "410000b18f0bfc610500000001735247420337c74d53000000206348524d00007a26000080840000"
               "fa00000080e8000075300000ea6000003a98000017709cba513c000000096f464673000000000000"
               "000000da2ab6ce00000014744558746f69696f3a436f6c6f72537061636500735247425e2d4bbb");
  CHECK(file_bytes(dir.file("rgba.png")) ==
        rgba_header + from_hex("0000002949444154780105c1011100200804b07967848f431c8a58904ab81d6b6ba8a1861b2d08"
                               "821b2d08c2fbfef9070fcb377d220000000049454e44ae426082"));
  Image ids(3, 2, 1);
  for (int i = 0; i < 6; ++i) ids.data()[i] = float(i * 12345);
  write_data_image(ids, dir.file("ids.png"));
  const std::string ids_header =
      from_hex("89504e470d0a1a0a0000000d4948445200000003000000021000000000e88fe585000000096f4646"
               "73000000000000000000da2ab6ce");
  CHECK(file_bytes(dir.file("ids.png")) ==
        ids_header + from_hex("0000001649444154780163646030b034b0649cb0dac0d2d0120010a202e3c00e31c80000000049"
                              "454e44ae426082"));
}

TEST_CASE("PNG reading expands palettes, low bit depths, transparency and interlacing", "[io][image]") {
  // The values OpenImageIO read from these files, which the libpng reader must keep.
  TempDir dir;
  const std::string palette = png_chunk("PLTE", std::string("\xff\0\0\0\xff\0\0\0\xff\x0a\x14\x1e", 12)) +
                              png_chunk("tRNS", std::string("\0\x80", 2));
  write_file(dir.file("palette.png"), png_file(4, 1, 2, 3, std::string("\0\x1b", 2), palette));  // indices 0 1 2 3
  const Image p = read_data_image(dir.file("palette.png"));
  REQUIRE(p.channels() == 4);
  const float want[4][4] = {{255, 0, 0, 0}, {0, 255, 0, 128}, {0, 0, 255, 255}, {10, 20, 30, 255}};
  for (int x = 0; x < 4; ++x)
    for (int c = 0; c < 4; ++c) CHECK(p.at(x, 0, c) == want[x][c]);

  write_file(dir.file("bits.png"), png_file(8, 1, 1, 0, std::string("\0\xb0", 2)));  // grey, 1 bit: 10110000
  const Image b = read_data_image(dir.file("bits.png"));
  REQUIRE(b.channels() == 1);
  const float bits[8] = {255, 0, 255, 255, 0, 0, 0, 0};
  for (int x = 0; x < 8; ++x) CHECK(b.at(x, 0, 0) == bits[x]);

  // Grey and alpha, 16 bits: alpha is the second channel.
  write_file(dir.file("ga16.png"), png_file(1, 1, 16, 4, std::string("\0\x12\x34\x80\0", 5)));
  const Image raw = read_data_image(dir.file("ga16.png"));
  REQUIRE(raw.channels() == 2);
  CHECK(raw.at(0, 0, 0) == 0x1234);
  CHECK(raw.at(0, 0, 1) == 0x8000);
  const Image ga = read_image(dir.file("ga16.png"));
  CHECK(ga.at(0, 0, 1) == 0x8000 * (1.0f / 65535.0f));
  CHECK(ga.at(0, 0, 0) == srgb_to_linear(0x1234 * (1.0f / 65535.0f)) * ga.at(0, 0, 1));

  // Adam7 interlaced 2x2 grey: passes 1, 6 and 7 hold (0,0), (1,0) and row 1.
  write_file(dir.file("interlaced.png"), png_file(2, 2, 8, 0, std::string("\0\x0a\0\x14\0\x1e\x28", 7), "", 1));
  const Image i = read_data_image(dir.file("interlaced.png"));
  CHECK(i.at(0, 0, 0) == 10);
  CHECK(i.at(1, 0, 0) == 20);
  CHECK(i.at(0, 1, 0) == 30);
  CHECK(i.at(1, 1, 0) == 40);
}

TEST_CASE("a damaged PNG gives libpng's reason in the IoError", "[io][image]") {
  TempDir dir;
  std::string cut = png_file(8, 8, 8, 6, std::string(8 * 33, '\0'));
  cut.erase(cut.size() - 30, 18);  // into the image data; the IDAT's CRC no longer matches
  write_file(dir.file("cut.png"), cut);
  try {
    read_image(dir.file("cut.png"));
    FAIL("no error");
  } catch (const IoError& e) {
    CHECK_THAT(e.message(), Catch::StartsWith("cannot read image '" + dir.file("cut.png") + "': "));
    CHECK(e.message().size() > dir.file("cut.png").size() + 24);  // a reason follows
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
