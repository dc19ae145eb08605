#include "r3d/io/png_io.h"

#include "r3d/io/png_deflate.h"

#include <png.h>
#include <zlib.h>

#include <bit>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <new>
#include <optional>
#include <string>
#include <vector>

// libpng reports errors by longjmp to the setjmp of the function that called it. Every
// function here that calls libpng therefore does its setjmp first and holds only plain
// values, so that the jump skips no destructor; the C++ objects live in its callers.

namespace r3d {
namespace {

using image_plugin::Layout;
using image_plugin::PixelType;
using image_plugin::ReadResult;

// The error text goes where png_get_error_ptr points (a std::string of the caller's).
[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  *static_cast<std::string*>(png_get_error_ptr(png)) = message;
  png_longjmp(png, 1);
}
// Warnings (say, about an odd ancillary chunk) do not stop the work and are not printed.
void on_png_warning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// The chunks OpenImageIO wrote before libpng was called directly, so that every PNG keeps
// them: an sRGB image is tagged sRGB (with the matching gAMA and cHRM) and, as OpenImageIO's
// own text, "oiio:ColorSpace"; every image carries a zero offset (oFFs).
bool write_header(png_structp png, png_infop info, std::FILE* file, const Layout& l) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  static const int colour_types[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                     PNG_COLOR_TYPE_RGB_ALPHA};
  png_set_IHDR(png, info, png_uint_32(l.width), png_uint_32(l.height), l.type == PixelType::uint16 ? 16 : 8,
               colour_types[l.channels - 1], PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (l.srgb) {
    png_set_sRGB_gAMA_and_cHRM(png, info, PNG_sRGB_INTENT_ABSOLUTE);
    png_text text{};
    text.compression = PNG_TEXT_COMPRESSION_NONE;
    text.key = const_cast<char*>("oiio:ColorSpace");
    text.text = const_cast<char*>("sRGB");
    png_set_text(png, info, &text, 1);
  }
  png_set_oFFs(png, info, 0, 0, PNG_OFFSET_PIXEL);
  png_write_info(png, info);
  return true;
}

// The image data goes out as IDAT chunks through png_write_chunk rather than png_write_row:
// libpng filters and deflates one row at a time on one thread, where png_deflate.h does row
// groups on all of them. libpng still writes every chunk (its header chunks, CRCs and I/O
// errors as before); png_write_end is not called, as it knows of no IDAT written this way.
bool write_chunk(png_structp png, const char* type, const unsigned char* data, std::size_t size) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_write_chunk(png, reinterpret_cast<png_const_bytep>(type), data, size);
  return true;
}

class PngWriter final : public image_plugin::Writer {
 public:
  ~PngWriter() override { png_destroy_write_struct(&png_, &info_); }

  bool open(const std::string& file, const Layout& l, unsigned threads) {
    if (l.channels < 1 || l.channels > 4 || (l.type != PixelType::uint8 && l.type != PixelType::uint16)) {
      error_ = "PNG holds 1 to 4 channels of 8 or 16 bits";
      return false;
    }
    file_.reset(std::fopen(file.c_str(), "wb"));
    if (!file_) {
      error_ = std::strerror(errno);
      return false;
    }
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error_, on_png_error, on_png_warning);
    if (png_) info_ = png_create_info_struct(png_);
    if (!info_) {
      error_ = "out of memory";
      return false;
    }
    encoder_.emplace(l.width, l.height, l.channels, l.type == PixelType::uint16 ? 2 : 1, threads);
    return write_header(png_, info_, file_.get(), l);
  }

  bool write_rows(int begin, int end, const void* pixels) override {
    try {
      encoder_->add_rows(static_cast<const unsigned char*>(pixels), end - begin, data_);
    } catch (const std::bad_alloc&) {
      error_ = "out of memory";
      return false;
    }
    // Whole chunks only until the end: their sizes depend on the stream, never on the bands.
    std::size_t written = 0;
    for (; data_.size() - written >= kChunkBytes; written += kChunkBytes)
      if (!write_chunk(png_, "IDAT", data_.data() + written, kChunkBytes)) return false;
    data_.erase(data_.begin(), data_.begin() + std::ptrdiff_t(written));
    return true;
  }

  bool close() override {
    if (!file_) return true;
    bool ended = encoder_->finished();
    if (!ended) error_ = "incomplete image";
    ended = ended && (data_.empty() || write_chunk(png_, "IDAT", data_.data(), data_.size())) &&
            write_chunk(png_, "IEND", nullptr, 0);
    // fclose flushes: a full disk shows here.
    const bool closed = std::fclose(file_.release()) == 0;
    if (ended && !closed) error_ = std::strerror(errno);
    return ended && closed;
  }

  std::string error() const override { return error_; }

 private:
  static constexpr std::size_t kChunkBytes = std::size_t(1) << 18;
  File file_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  std::optional<png_deflate::Encoder> encoder_;
  std::vector<unsigned char> data_;  // zlib bytes not yet in a chunk
  std::string error_;
};

std::unique_ptr<image_plugin::Writer> open_png_writer(const std::string&, const std::string& file,
                                                      const Layout& layout, std::string& error) {
  return open_png_file(file, layout, 1, error);
}

// What the reader gives after its transformations (png_read_update_info).
struct Header {
  png_uint_32 width, height;
  int channels, bit_depth;
  std::size_t row_bytes;
};

bool read_header(png_structp png, png_infop info, std::FILE* file, Header& h) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  png_read_info(png, info);
  png_set_expand(png);  // palette to RGB, grey of 1, 2, 4 bits to 8, tRNS to alpha
  if (png_get_bit_depth(png, info) == 16 && std::endian::native == std::endian::little) png_set_swap(png);
  png_set_interlace_handling(png);
  png_read_update_info(png, info);
  h = {png_get_image_width(png, info), png_get_image_height(png, info), png_get_channels(png, info),
       png_get_bit_depth(png, info), png_get_rowbytes(png, info)};
  return true;
}

bool read_png_rows(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

struct ReadStruct {
  png_structp png = nullptr;
  png_infop info = nullptr;
  ~ReadStruct() { png_destroy_read_struct(&png, &info, nullptr); }
};

// Opens `path` and reads its header into s and h; false with the reason in `error`.
bool open_png(const std::string& path, File& file, ReadStruct& s, Header& h, std::string& error) {
  file.reset(std::fopen(path.c_str(), "rb"));
  if (!file) {
    error = std::strerror(errno);
    return false;
  }
  unsigned char signature[8];
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0) {
    error = "not a PNG file";
    return false;
  }
  s.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  if (s.png) s.info = png_create_info_struct(s.png);
  if (!s.info) {
    error = "out of memory";
    return false;
  }
  return read_header(s.png, s.info, file.get(), h);
}

bool read_png_size(const std::string& path, int& width, int& height, std::string& error) {
  File file;
  ReadStruct s;
  Header h{};
  if (!open_png(path, file, s, h, error)) return false;
  width = int(h.width);
  height = int(h.height);
  return true;
}

bool read_png(const std::string& path, ReadResult& out, std::string& error) {
  File file;
  ReadStruct s;
  Header h{};
  if (!open_png(path, file, s, h, error)) return false;
  std::vector<unsigned char> bytes(h.row_bytes * h.height);
  std::vector<png_bytep> rows(h.height);
  for (png_uint_32 y = 0; y < h.height; ++y) rows[y] = bytes.data() + y * h.row_bytes;
  if (!read_png_rows(s.png, rows.data())) return false;

  const bool wide = h.bit_depth == 16;
  out.layout = Layout{int(h.width), int(h.height), h.channels, wide ? PixelType::uint16 : PixelType::uint8,
                      h.channels == 2 || h.channels == 4 ? h.channels - 1 : -1};
  out.pixels.resize(std::size_t(h.width) * h.height * h.channels);
  // Multiplied by the reciprocal, as OpenImageIO converted: the same floats as before.
  if (wide) {
    const auto* v = reinterpret_cast<const std::uint16_t*>(bytes.data());
    for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = float(v[i]) * (1.0f / 65535.0f);
  } else {
    for (std::size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = float(bytes[i]) * (1.0f / 255.0f);
  }
  return true;
}

}  // namespace

std::unique_ptr<image_plugin::Writer> open_png_file(const std::string& file, const image_plugin::Layout& layout,
                                                    unsigned threads, std::string& error) {
  auto writer = std::make_unique<PngWriter>();
  if (writer->open(file, layout, threads)) return writer;
  error = writer->error();
  return nullptr;
}

const image_plugin::Api& png_api() {
  // No write_animation: animated PNGs are assembled by io/animation_io.cpp from the frames' data.
  static const image_plugin::Api api{image_plugin::abi_version, &open_png_writer, &read_png, &read_png_size,
                                     nullptr};
  return api;
}

}  // namespace r3d
