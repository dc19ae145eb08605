#include "r3d/io/image_io.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"
#include "r3d/io/atomic_file.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <vector>

namespace r3d {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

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

void write_image(const Image& image, const std::string& path) {
  if (!is_writable_image_path(path))
    throw IoError("cannot write '" + path + "': unsupported image format (use .png .jpg .tif .exr)");
  const int w = image.width(), h = image.height(), nc = image.channels();
  if (is_float_format(path)) {
    OIIO::ImageSpec spec(w, h, nc, OIIO::TypeDesc::FLOAT);
    if (nc == 4) spec.alpha_channel = 3;
    write_pixels(path, spec, OIIO::TypeDesc::FLOAT, image.data());
    return;
  }
  const std::string ext = lower_extension(path);
  const bool has_alpha = nc == 4 && ext != ".jpg" && ext != ".jpeg";
  const int out_nc = nc == 4 ? (has_alpha ? 4 : 3) : nc;
  std::vector<std::uint8_t> bytes(std::size_t(w) * h * out_nc);
  for (std::size_t i = 0, n = std::size_t(w) * h; i < n; ++i) {
    const float* p = image.data() + i * nc;
    const float a = nc == 4 ? p[3] : 1.0f;
    for (int c = 0; c < std::min(nc, 3); ++c) {
      // Straight alpha in the file; JPEG has no alpha and gets the colour as composited.
      const float v = (has_alpha && a > 0.0f) ? p[c] / a : p[c];
      bytes[i * out_nc + c] = linear_to_srgb8(v);
    }
    if (has_alpha) bytes[i * out_nc + 3] = std::uint8_t(std::lround(std::clamp(a, 0.0f, 1.0f) * 255.0f));
  }
  OIIO::ImageSpec spec(w, h, out_nc, OIIO::TypeDesc::UINT8);
  spec.attribute("oiio:ColorSpace", "sRGB");
  if (has_alpha) {
    spec.alpha_channel = 3;
    spec.attribute("oiio:UnassociatedAlpha", 1);
  }
  // No timestamp or software tag: the same image gives the same bytes.
  write_pixels(path, spec, OIIO::TypeDesc::UINT8, bytes.data());
}

void write_data_image(const Image& image, const std::string& path) {
  const int w = image.width(), h = image.height(), nc = image.channels();
  if (is_float_format(path)) {
    write_pixels(path, OIIO::ImageSpec(w, h, nc, OIIO::TypeDesc::FLOAT), OIIO::TypeDesc::FLOAT, image.data());
    return;
  }
  std::vector<std::uint16_t> values(std::size_t(w) * h * nc);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = std::uint16_t(std::clamp(std::lround(image.data()[i]), 0L, 65535L));
  write_pixels(path, OIIO::ImageSpec(w, h, nc, OIIO::TypeDesc::UINT16), OIIO::TypeDesc::UINT16, values.data());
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

}  // namespace r3d
