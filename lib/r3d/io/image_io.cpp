#include "r3d/io/image_io.h"

#include "r3d/core/error.h"
#include "r3d/core/thread_pool.h"
#include "r3d/image/color.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/image_plugin.h"
#include "r3d/io/png_io.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

namespace r3d {
namespace {

using image_plugin::Layout;
using image_plugin::PixelType;

bool is_float_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

// PNG through libpng in the library; every other format through the OpenImageIO plugin,
// loaded only now. `action` starts the error message ("cannot write 'a.exr'").
const image_plugin::Api& format_api(const std::string& path, const std::string& action) {
  return lower_extension(path) == ".png" ? png_api() : image_plugin::load(action);
}

// Opens `file` for writing in the format of `path` (its final name); a PNG's image data is
// deflated on `threads` threads.
std::unique_ptr<image_plugin::Writer> open_writer(const std::string& path, const std::string& file,
                                                  const Layout& layout, unsigned threads = 1) {
  const std::string action = "cannot write '" + path + "'";
  std::string error;
  auto writer = lower_extension(path) == ".png" ? open_png_file(file, layout, threads, error)
                                                : format_api(path, action).open_writer(path, file, layout, error);
  if (!writer) throw IoError(action + ": " + error);
  return writer;
}

}  // namespace

bool is_writable_image_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".tif" || ext == ".tiff" ||
         ext == ".exr";
}

namespace {

// How an image of `channels` floats per pixel is stored in a file.
struct FilePlan {
  Layout layout;
  enum class Encoding { float_values, srgb8, data16 } encoding;
  int in_channels = 0;
};

FilePlan plan_file(const std::string& path, int w, int h, int nc, bool data) {
  FilePlan p;
  p.in_channels = nc;
  p.layout.width = w;
  p.layout.height = h;
  p.layout.channels = nc;
  if (is_float_format(path)) {
    p.encoding = FilePlan::Encoding::float_values;
    p.layout.type = PixelType::float32;
  } else if (data) {
    p.encoding = FilePlan::Encoding::data16;
    p.layout.type = PixelType::uint16;
  } else {
    const std::string ext = lower_extension(path);
    const bool alpha = nc == 4 && ext != ".jpg" && ext != ".jpeg";
    p.encoding = FilePlan::Encoding::srgb8;
    p.layout.type = PixelType::uint8;
    p.layout.channels = nc == 4 ? (alpha ? 4 : 3) : nc;
    p.layout.srgb = true;
    p.layout.straight_alpha = alpha;
  }
  if (p.layout.channels == 4) p.layout.alpha_channel = 3;
  return p;
}

// sRGB 8-bit values of pixels [begin, end).
void encode_srgb8(const FilePlan& p, const float* src, std::size_t begin, std::size_t end, unsigned char* out) {
  const int nc = p.in_channels, out_nc = p.layout.channels;
  if (nc == 4 && out_nc == 4 && p.layout.straight_alpha) {  // RGBA (PNG, TIFF): the renderer's own encoder
    premultiplied_to_srgb8(src + 4 * begin, end - begin, out + 4 * begin);
    return;
  }
  for (std::size_t i = begin; i < end; ++i) {
    const float* px = src + i * nc;
    // A pixel that repeats the one before (a background) has its codes: the conversion is a
    // function of the values alone. A third of a 1080p mesh render's encoding.
    if (i > begin && std::memcmp(px, px - nc, sizeof(float) * std::size_t(nc)) == 0) {
      std::memcpy(out + i * out_nc, out + (i - 1) * out_nc, std::size_t(out_nc));
      continue;
    }
    const float a = nc == 4 ? px[3] : 1.0f;
    for (int c = 0; c < std::min(nc, 3); ++c) {
      // Straight alpha in the file; JPEG has no alpha and gets the colour as composited.
      const float v = (p.layout.straight_alpha && a > 0.0f) ? px[c] / a : px[c];
      out[i * out_nc + c] = linear_to_srgb8(v);
    }
    if (p.layout.straight_alpha) out[i * out_nc + 3] = std::uint8_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f));
  }
}

// Encodes `pixels` pixels of linear premultiplied floats into the file's values. The sRGB
// conversion, a fifth of a 1080p render's process when done serially, runs in blocks of a
// fixed size on `threads` threads (each pixel's bytes are its own: the same for any count).
void encode(const FilePlan& p, const float* src, std::size_t pixels, std::vector<unsigned char>& out,
            unsigned threads = 1) {
  const int nc = p.in_channels, out_nc = p.layout.channels;
  switch (p.encoding) {
    case FilePlan::Encoding::float_values:
      out.resize(pixels * nc * sizeof(float));
      std::memcpy(out.data(), src, out.size());
      return;
    case FilePlan::Encoding::data16: {
      out.resize(pixels * nc * 2);
      auto* v = reinterpret_cast<std::uint16_t*>(out.data());
      for (std::size_t i = 0; i < pixels * nc; ++i)
        v[i] = std::uint16_t(std::clamp(std::lround(src[i]), 0L, 65535L));
      return;
    }
    case FilePlan::Encoding::srgb8: {
      out.resize(pixels * out_nc);
      parallel_ranges(pixels, [&](std::size_t begin, std::size_t end) { encode_srgb8(p, src, begin, end, out.data()); },
                      threads);
      return;
    }
  }
}

// Writes `height` rows of the file's values, all at once; the file appears only when complete.
void write_encoded(const std::string& path, const FilePlan& plan, int height, const unsigned char* bytes,
                   unsigned threads) {
  write_atomically(path, [&](const std::string& temp) {
    auto out = open_writer(path, temp, plan.layout, threads);
    const bool ok = out->write_rows(0, height, bytes);
    const bool closed = out->close();
    if (!ok || !closed) throw IoError("cannot write '" + path + "': " + out->error());
  });
}

void write_whole(const Image& image, const std::string& path, bool data, unsigned threads) {
  const FilePlan plan = plan_file(path, image.width(), image.height(), image.channels(), data);
  std::vector<unsigned char> bytes;
  encode(plan, image.data(), std::size_t(image.width()) * image.height(), bytes, threads);
  write_encoded(path, plan, image.height(), bytes.data(), threads);
}

}  // namespace

void write_image(const Image& image, const std::string& path, unsigned threads) {
  if (!is_writable_image_path(path))
    throw IoError("cannot write '" + path + "': unsupported image format (use .png .jpg .tif .exr)");
  write_whole(image, path, false, threads);
}

bool stores_srgb8_rgba(const std::string& path) {
  if (!is_writable_image_path(path)) return false;
  const FilePlan plan = plan_file(path, 1, 1, 4, false);
  return plan.encoding == FilePlan::Encoding::srgb8 && plan.layout.straight_alpha;
}

void write_srgb8_image(const std::uint8_t* rgba, int width, int height, const std::string& path,
                       unsigned threads) {
  if (!stores_srgb8_rgba(path)) throw IoError("cannot write '" + path + "': not an 8-bit RGBA format");
  write_encoded(path, plan_file(path, width, height, 4, false), height, rgba, threads);
}

void write_data_image(const Image& image, const std::string& path) {
  if (!is_writable_image_path(path))
    throw IoError("cannot write '" + path + "': unsupported image format (use .png .tif .exr)");
  write_whole(image, path, true, 1);
}

struct ImageRowWriter::Impl {
  std::string path;
  std::unique_ptr<TemporaryFile> temp;
  FilePlan plan;
  std::unique_ptr<image_plugin::Writer> out;
  int next_row = 0;
  unsigned threads = 1;
  bool done = false;
  std::vector<unsigned char> bytes;
};

ImageRowWriter::ImageRowWriter(const std::string& path, int width, int height, int channels, bool data,
                               unsigned threads)
    : impl_(std::make_unique<Impl>()) {
  if (!is_writable_image_path(path))
    throw IoError("cannot write '" + path + "': unsupported image format (use .png .jpg .tif .exr)");
  impl_->path = path;
  impl_->temp = std::make_unique<TemporaryFile>(path);
  impl_->plan = plan_file(path, width, height, channels, data);
  impl_->out = open_writer(path, impl_->temp->path(), impl_->plan.layout, threads);
  impl_->threads = threads;
}

ImageRowWriter::~ImageRowWriter() {
  if (impl_ && !impl_->done && impl_->out) impl_->out->close();  // then the temporary is removed
}

void ImageRowWriter::write_rows(const Image& block, int rows) {
  Impl& m = *impl_;
  encode(m.plan, block.data(), std::size_t(block.width()) * rows, m.bytes, m.threads);
  if (!m.out->write_rows(m.next_row, m.next_row + rows, m.bytes.data()))
    throw IoError("cannot write '" + m.path + "': " + m.out->error());
  m.next_row += rows;
}

void ImageRowWriter::finish() {
  Impl& m = *impl_;
  if (m.next_row != m.plan.layout.height) throw IoError("cannot write '" + m.path + "': incomplete image");
  if (!m.out->close()) throw IoError("cannot write '" + m.path + "': " + m.out->error());
  m.temp->commit();
  m.done = true;
}

namespace {

// Reads every channel as float (integers normalised to 0..1), alpha unassociated as stored.
image_plugin::ReadResult read_raw(const std::string& path) {
  if (!std::filesystem::exists(path)) throw IoError("cannot open '" + path + "': no such file");
  const std::string action = "cannot read image '" + path + "'";
  image_plugin::ReadResult r;
  std::string error;
  if (!format_api(path, action).read(path, r, error)) throw IoError(action + ": " + error);
  return r;
}

Image to_image(const image_plugin::ReadResult& r) {
  Image image = Image::uninitialized(r.layout.width, r.layout.height, r.layout.channels);
  std::copy(r.pixels.begin(), r.pixels.end(), image.data());
  return image;
}

}  // namespace

Image read_data_image(const std::string& path) {
  const image_plugin::ReadResult r = read_raw(path);
  Image image = to_image(r);
  if (r.layout.type != PixelType::float32) {
    const double scale = r.layout.type == PixelType::uint16 ? 65535.0
                         : r.layout.type == PixelType::uint8 ? 255.0 : 1.0;
    for (std::size_t i = 0, n = std::size_t(image.width()) * image.height() * image.channels(); i < n; ++i)
      image.data()[i] = float(std::round(image.data()[i] * scale));
  }
  return image;
}

Image read_image(const std::string& path) {
  const image_plugin::ReadResult r = read_raw(path);
  Image image = to_image(r);
  const int w = r.layout.width, h = r.layout.height, nc = r.layout.channels;
  const int alpha = r.layout.alpha_channel;
  if (r.layout.type != PixelType::float32) {
    for (std::size_t i = 0, n = std::size_t(w) * h; i < n; ++i) {
      float* p = image.data() + i * nc;
      const float a = alpha >= 0 ? p[alpha] : 1.0f;
      for (int c = 0; c < nc; ++c)
        if (c != alpha) p[c] = srgb_to_linear(p[c]) * a;  // to linear, premultiplied
    }
  }
  return image;
}

ImageSize read_image_size(const std::string& path) {
  const std::string action = "cannot read image '" + path + "'";
  ImageSize size;
  std::string error;
  if (!format_api(path, action).read_size(path, size.width, size.height, error)) throw IoError(action + ": " + error);
  return size;
}

}  // namespace r3d
