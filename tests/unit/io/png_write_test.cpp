// The PNG writer's image data (io/png_deflate.h: rows filtered and deflated in groups on
// several threads): libpng's reader gives back every sample bit for bit, for 8 and 16 bits,
// 1 to 4 channels, odd sizes, one row, rows wider than a group; the bytes are the same for
// any thread count and however the rows are handed over.
#include "r3d/io/png_deflate.h"
#include "r3d/io/png_io.h"

#include "test_util.h"

#include <catch2/catch.hpp>
#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <bit>
#include <csetjmp>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

using namespace r3d;
using namespace r3d::test;
using image_plugin::Layout;
using image_plugin::PixelType;

namespace {

struct Case {
  int width, height, channels, sample_bytes;
};

// Samples with flat runs, smooth ramps and noise, so that every filter is somewhere the best.
std::vector<unsigned char> test_pixels(const Case& c) {
  const std::size_t row = std::size_t(c.width) * c.channels;
  std::vector<unsigned char> bytes(row * c.height * c.sample_bytes);
  std::uint32_t state = 12345;
  for (int y = 0; y < c.height; ++y)
    for (std::size_t i = 0; i < row; ++i) {
      state = state * 1664525u + 1013904223u;
      const std::size_t x = i / c.channels;
      std::uint32_t v = (y / 7) % 3 == 0 ? 40 : (y / 7) % 3 == 1 ? std::uint32_t(x * 3 + y + i % c.channels * 50)
                                                                   : state >> 8;
      if (x % 97 < 11) v = state >> 16;
      const std::size_t k = std::size_t(y) * row + i;
      if (c.sample_bytes == 2) {
        const std::uint16_t s = std::uint16_t(v * 257 + (state >> 28));
        std::memcpy(bytes.data() + 2 * k, &s, 2);
      } else {
        bytes[k] = (unsigned char)v;
      }
    }
  return bytes;
}

Layout layout_of(const Case& c) {
  Layout l;
  l.width = c.width, l.height = c.height, l.channels = c.channels;
  l.type = c.sample_bytes == 2 ? PixelType::uint16 : PixelType::uint8;
  l.srgb = c.sample_bytes == 1;
  return l;
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// Writes through the library's writer, `band` rows at a time.
void write_png(const std::string& path, const Case& c, const std::vector<unsigned char>& pixels, unsigned threads,
               int band) {
  std::string error;
  auto out = open_png_file(path, layout_of(c), threads, error);
  REQUIRE(out);
  const std::size_t row = std::size_t(c.width) * c.channels * c.sample_bytes;
  for (int y = 0; y < c.height; y += band) {
    const int end = std::min(c.height, y + band);
    REQUIRE(out->write_rows(y, end, pixels.data() + row * y));
  }
  REQUIRE(out->close());
}

struct Decoded {
  int width = 0, height = 0, channels = 0, depth = 0;
  std::vector<unsigned char> bytes;  // native byte order
  std::string error;
};

bool read_rows(png_structp png, png_infop info, std::FILE* f, Decoded& d) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, f);
  png_read_info(png, info);
  d.width = int(png_get_image_width(png, info));
  d.height = int(png_get_image_height(png, info));
  d.channels = png_get_channels(png, info);
  d.depth = png_get_bit_depth(png, info);
  if (d.depth == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  png_read_update_info(png, info);
  const std::size_t row = png_get_rowbytes(png, info);
  d.bytes.resize(row * d.height);
  std::vector<png_bytep> rows(d.height);
  for (int y = 0; y < d.height; ++y) rows[y] = d.bytes.data() + row * y;
  png_read_image(png, rows.data());
  png_read_end(png, nullptr);
  return true;
}

void on_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

// libpng's own reader, no transformation but the byte order: CRCs and adler32 are checked.
Decoded read_with_libpng(const std::string& path) {
  Decoded d;
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f);
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &d.error, on_error, on_warning);
  png_infop info = png_create_info_struct(png);
  const bool ok = read_rows(png, info, f, d);
  png_destroy_read_struct(&png, &info, nullptr);
  std::fclose(f);
  INFO(d.error);
  REQUIRE(ok);
  return d;
}

}  // namespace

TEST_CASE("PNG writer: libpng reads back every sample bit for bit", "[io][image][png]") {
  TempDir dir;
  const Case cases[] = {
      {1, 1, 1, 1},     {1, 1, 4, 2},      {7, 5, 3, 1},     {7, 5, 2, 2},    {1000, 1, 4, 1},  {999, 1, 3, 2},
      {333, 517, 4, 1}, {129, 301, 1, 2},  {301, 97, 2, 1},  {257, 211, 4, 2}, {40000, 3, 4, 1}, {20001, 4, 3, 2},
      {3, 4000, 1, 1},
  };
  for (const Case& c : cases) {
    INFO(c.width << "x" << c.height << ", " << c.channels << " channels of " << c.sample_bytes * 8 << " bits");
    const std::vector<unsigned char> pixels = test_pixels(c);
    const std::string path = dir.file("a.png");
    write_png(path, c, pixels, 2, c.height);
    const Decoded d = read_with_libpng(path);
    CHECK(d.width == c.width);
    CHECK(d.height == c.height);
    CHECK(d.channels == c.channels);
    CHECK(d.depth == 8 * c.sample_bytes);
    CHECK(d.bytes == pixels);
  }
}

TEST_CASE("PNG writer: the same bytes for any thread count and any bands of rows", "[io][image][png]") {
  TempDir dir;
  for (const Case& c : {Case{333, 517, 4, 1}, Case{257, 211, 4, 2}, Case{40000, 3, 4, 1}}) {
    INFO(c.width << "x" << c.height);
    // Several groups, so that the threads have more than one each to do.
    const int rows_per_group = png_deflate::Encoder(c.width, c.height, c.channels, c.sample_bytes, 1).rows_per_group();
    CHECK(c.height / rows_per_group >= 3);
    const std::vector<unsigned char> pixels = test_pixels(c);
    write_png(dir.file("one.png"), c, pixels, 1, c.height);
    const std::string want = file_bytes(dir.file("one.png"));
    for (const auto& [threads, band] : {std::pair{2u, c.height}, {3u, c.height}, {0u, c.height}, {2u, 1}, {3u, 7},
                                        {1u, rows_per_group}, {2u, rows_per_group + 1}}) {
      INFO(threads << " threads, bands of " << band << " rows");
      write_png(dir.file("b.png"), c, pixels, threads, band);
      CHECK(file_bytes(dir.file("b.png")) == want);
    }
  }
}

TEST_CASE("PNG writer: every filter choice and deflate setting decodes to the same samples", "[io][image][png]") {
  // The stream alone, in a minimal PNG of this test's making: IHDR, one IDAT, IEND.
  TempDir dir;
  const Case c{211, 181, 3, 1};
  const std::vector<unsigned char> pixels = test_pixels(c);
  auto chunk = [](const std::string& type, const std::string& body) {
    auto be32 = [](std::uint32_t v) { return std::string{char(v >> 24), char(v >> 16), char(v >> 8), char(v)}; };
    const std::string typed = type + body;
    return be32(std::uint32_t(body.size())) + typed +
           be32(std::uint32_t(crc32(0, reinterpret_cast<const Bytef*>(typed.data()), uInt(typed.size()))));
  };
  using png_deflate::Filters;
  std::vector<std::size_t> sizes;
  for (Filters f : {Filters::up, Filters::paeth, Filters::sub_up_paeth, Filters::all_five})
    for (int level : {0, 1, 2, 6, 9}) {  // 0: run lengths (Z_RLE)
      INFO("filters " << int(f) << ", level " << level);
      png_deflate::Settings s;
      s.filters = f, s.run_lengths = level == 0, s.level = std::max(level, 1);
      s.group_bytes = 1;  // the smallest groups: a window each, primed with the one before
      png_deflate::Encoder e(c.width, c.height, c.channels, 1, 2, s);
      std::vector<unsigned char> data;
      e.add_rows(pixels.data(), c.height, data);
      CHECK(e.finished());
      sizes.push_back(data.size());
      const std::string ihdr = std::string{0, 0, 0, char(c.width), 0, 0, 0, char(c.height), 8, 2, 0, 0, 0};
      std::ofstream(dir.file("f.png"), std::ios::binary)
          << std::string("\x89PNG\r\n\x1a\n", 8) << chunk("IHDR", ihdr)
          << chunk("IDAT", std::string(data.begin(), data.end())) << chunk("IEND", "");
      CHECK(read_with_libpng(dir.file("f.png")).bytes == pixels);
    }
  // The filters and levels do change the stream.
  CHECK(sizes.front() != sizes.back());
}
