#include "r3d/io/image_io.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"
#include "r3d/io/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

namespace r3d {
namespace {

bool is_float_format(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".exr" || ext == ".hdr" || ext == ".pfm";
}

void write_pixels(const std::string& path, const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
                  const void* data) {
  write_atomically(path, [&](const std::string& temp) {
    auto out = OIIO::ImageOutput::create(path);  // the format follows the final name
    if (!out) throw IoError("cannot write '" + path + "': " + OIIO::geterror());
    if (!out->open(temp, spec)) throw IoError("cannot write '" + path + "': " + out->geterror());
    const bool ok = out->write_image(type, data);
    const bool closed = out->close();
    if (!ok || !closed) throw IoError("cannot write '" + path + "': " + out->geterror());
  });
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
  OIIO::ImageSpec spec;
  OIIO::TypeDesc type;  // of the buffer handed to OpenImageIO
  enum class Encoding { float_values, srgb8, data16 } encoding;
  bool alpha = false;   // straight alpha written (srgb8)
  int in_channels = 0;
};

FilePlan plan_file(const std::string& path, int w, int h, int nc, bool data) {
  FilePlan p;
  p.in_channels = nc;
  if (is_float_format(path)) {
    p.encoding = FilePlan::Encoding::float_values;
    p.type = OIIO::TypeDesc::FLOAT;
    p.spec = OIIO::ImageSpec(w, h, nc, OIIO::TypeDesc::FLOAT);
    if (nc == 4 && !data) p.spec.alpha_channel = 3;
    return p;
  }
  if (data) {
    p.encoding = FilePlan::Encoding::data16;
    p.type = OIIO::TypeDesc::UINT16;
    p.spec = OIIO::ImageSpec(w, h, nc, OIIO::TypeDesc::UINT16);
    return p;
  }
  const std::string ext = lower_extension(path);
  p.encoding = FilePlan::Encoding::srgb8;
  p.alpha = nc == 4 && ext != ".jpg" && ext != ".jpeg";
  const int out_nc = nc == 4 ? (p.alpha ? 4 : 3) : nc;
  p.type = OIIO::TypeDesc::UINT8;
  p.spec = OIIO::ImageSpec(w, h, out_nc, OIIO::TypeDesc::UINT8);
  p.spec.attribute("oiio:ColorSpace", "sRGB");
  if (p.alpha) {
    p.spec.alpha_channel = 3;
    p.spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  // No timestamp or software tag: the same image gives the same bytes.
  return p;
}

// Encodes `pixels` pixels of linear premultiplied floats into the file's values.
void encode(const FilePlan& p, const float* src, std::size_t pixels, std::vector<unsigned char>& out) {
  const int nc = p.in_channels, out_nc = p.spec.nchannels;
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
    case FilePlan::Encoding::srgb8:
      out.resize(pixels * out_nc);
      for (std::size_t i = 0; i < pixels; ++i) {
        const float* px = src + i * nc;
        const float a = nc == 4 ? px[3] : 1.0f;
        for (int c = 0; c < std::min(nc, 3); ++c) {
          // Straight alpha in the file; JPEG has no alpha and gets the colour as composited.
          const float v = (p.alpha && a > 0.0f) ? px[c] / a : px[c];
          out[i * out_nc + c] = linear_to_srgb8(v);
        }
        if (p.alpha) out[i * out_nc + 3] = std::uint8_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f));
      }
      return;
  }
}

void write_whole(const Image& image, const std::string& path, bool data) {
  const FilePlan plan = plan_file(path, image.width(), image.height(), image.channels(), data);
  std::vector<unsigned char> bytes;
  encode(plan, image.data(), std::size_t(image.width()) * image.height(), bytes);
  write_pixels(path, plan.spec, plan.type, bytes.data());
}

}  // namespace

void write_image(const Image& image, const std::string& path) {
  if (!is_writable_image_path(path))
    throw IoError("cannot write '" + path + "': unsupported image format (use .png .jpg .tif .exr)");
  write_whole(image, path, false);
}

void write_data_image(const Image& image, const std::string& path) {
  if (!is_writable_image_path(path))
    throw IoError("cannot write '" + path + "': unsupported image format (use .png .tif .exr)");
  write_whole(image, path, true);
}

struct ImageRowWriter::Impl {
  std::string path;
  std::unique_ptr<TemporaryFile> temp;
  FilePlan plan;
  std::unique_ptr<OIIO::ImageOutput> out;
  int next_row = 0;
  bool done = false;
  std::vector<unsigned char> bytes;
};

ImageRowWriter::ImageRowWriter(const std::string& path, int width, int height, int channels, bool data)
    : impl_(std::make_unique<Impl>()) {
  if (!is_writable_image_path(path))
    throw IoError("cannot write '" + path + "': unsupported image format (use .png .jpg .tif .exr)");
  impl_->path = path;
  impl_->temp = std::make_unique<TemporaryFile>(path);
  impl_->plan = plan_file(path, width, height, channels, data);
  impl_->out = OIIO::ImageOutput::create(path);
  if (!impl_->out || !impl_->out->open(impl_->temp->path(), impl_->plan.spec))
    throw IoError("cannot write '" + path + "': " + (impl_->out ? impl_->out->geterror() : OIIO::geterror()));
}

ImageRowWriter::~ImageRowWriter() {
  if (impl_ && !impl_->done && impl_->out) impl_->out->close();  // then the temporary is removed
}

void ImageRowWriter::write_rows(const Image& block, int rows) {
  Impl& m = *impl_;
  encode(m.plan, block.data(), std::size_t(block.width()) * rows, m.bytes);
  if (!m.out->write_scanlines(m.next_row, m.next_row + rows, 0, m.plan.type, m.bytes.data()))
    throw IoError("cannot write '" + m.path + "': " + m.out->geterror());
  m.next_row += rows;
}

void ImageRowWriter::finish() {
  Impl& m = *impl_;
  if (m.next_row != m.plan.spec.height) throw IoError("cannot write '" + m.path + "': incomplete image");
  if (!m.out->close()) throw IoError("cannot write '" + m.path + "': " + m.out->geterror());
  m.temp->commit();
  m.done = true;
}

namespace {

// Reads every channel as float (integers normalised to 0..1), alpha unassociated as stored.
Image read_raw(const std::string& path, OIIO::ImageSpec& spec) {
  if (!std::filesystem::exists(path)) throw IoError("cannot open '" + path + "': no such file");
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) throw IoError("cannot read image '" + path + "': " + OIIO::geterror());
  spec = in->spec();
  Image image(spec.width, spec.height, spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, image.data()))
    throw IoError("cannot read image '" + path + "': " + in->geterror());
  return image;
}

}  // namespace

Image read_data_image(const std::string& path) {
  OIIO::ImageSpec spec;
  Image image = read_raw(path, spec);
  if (!spec.format.is_floating_point()) {
    const double scale = spec.format.basetype == OIIO::TypeDesc::UINT16 ? 65535.0
                         : spec.format.basetype == OIIO::TypeDesc::UINT8 ? 255.0 : 1.0;
    for (std::size_t i = 0, n = std::size_t(image.width()) * image.height() * image.channels(); i < n; ++i)
      image.data()[i] = float(std::round(image.data()[i] * scale));
  }
  return image;
}

Image read_image(const std::string& path) {
  OIIO::ImageSpec spec;
  Image image = read_raw(path, spec);
  const int w = spec.width, h = spec.height, nc = spec.nchannels;
  const bool linear = spec.format.is_floating_point();
  const int alpha = spec.alpha_channel;
  if (!linear) {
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
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw IoError("cannot read image '" + path + "': " + OIIO::geterror());
  return {in->spec().width, in->spec().height};
}

}  // namespace r3d
