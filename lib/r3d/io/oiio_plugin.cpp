// librender3d_oiio.so: the image formats beyond PNG through OpenImageIO (image_plugin.h).
// Built as a module of its own; it links OpenImageIO and nothing of the render3d library.
#include "r3d/io/image_plugin.h"
#include "r3d/io/oiio_texture.h"

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <exception>

namespace {

using namespace r3d::image_plugin;

OIIO::TypeDesc oiio_type(PixelType t) {
  switch (t) {
    case PixelType::uint8: return OIIO::TypeDesc::UINT8;
    case PixelType::uint16: return OIIO::TypeDesc::UINT16;
    default: return OIIO::TypeDesc::FLOAT;
  }
}

OIIO::ImageSpec oiio_spec(const Layout& l) {
  OIIO::ImageSpec spec(l.width, l.height, l.channels, oiio_type(l.type));
  spec.alpha_channel = l.alpha_channel;
  if (l.srgb) spec.attribute("oiio:ColorSpace", "sRGB");
  if (l.straight_alpha) spec.attribute("oiio:UnassociatedAlpha", 1);
  // No timestamp: the same image gives the same bytes. OpenImageIO's TIFF and OpenEXR writers
  // stamp the time of writing unless the spec has a DateTime; an empty one is written as none.
  spec.attribute("DateTime", "");
  return spec;
}

class OiioWriter final : public Writer {
 public:
  OiioWriter(std::unique_ptr<OIIO::ImageOutput> out, OIIO::TypeDesc type) : out_(std::move(out)), type_(type) {}
  ~OiioWriter() override { close(); }
  bool write_rows(int begin, int end, const void* pixels) override {
    return out_->write_scanlines(begin, end, 0, type_, pixels);
  }
  bool close() override {
    if (closed_) return true;
    closed_ = true;
    return out_->close();
  }
  std::string error() const override { return out_->geterror(); }

 private:
  std::unique_ptr<OIIO::ImageOutput> out_;
  OIIO::TypeDesc type_;
  bool closed_ = false;
};

std::unique_ptr<Writer> open_writer(const std::string& format_path, const std::string& file,
                                    const Layout& layout, std::string& error) try {
  auto out = OIIO::ImageOutput::create(format_path);
  if (!out) {
    error = OIIO::geterror();
    return nullptr;
  }
  if (!out->open(file, oiio_spec(layout))) {
    error = out->geterror();
    return nullptr;
  }
  return std::make_unique<OiioWriter>(std::move(out), oiio_type(layout.type));
} catch (const std::exception& e) {
  error = e.what();
  return nullptr;
}

PixelType pixel_type(OIIO::TypeDesc t) {
  if (t.basetype == OIIO::TypeDesc::UINT8) return PixelType::uint8;
  if (t.basetype == OIIO::TypeDesc::UINT16) return PixelType::uint16;
  return t.is_floating_point() ? PixelType::float32 : PixelType::other;
}

bool read(const std::string& path, ReadResult& result, std::string& error) try {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  if (!in) {
    error = OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec& spec = in->spec();
  result.layout = Layout{spec.width, spec.height, spec.nchannels, pixel_type(spec.format), spec.alpha_channel};
  result.pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, result.pixels.data())) {
    error = in->geterror();
    return false;
  }
  return true;
} catch (const std::exception& e) {
  error = e.what();
  return false;
}

bool read_size(const std::string& path, int& width, int& height, std::string& error) try {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    error = OIIO::geterror();
    return false;
  }
  width = in->spec().width;
  height = in->spec().height;
  return true;
} catch (const std::exception& e) {
  error = e.what();
  return false;
}

bool write_animation(const std::vector<std::string>& frames, const std::string& format_path, const std::string& file,
                     double fps, std::string& error) try {
  auto out = OIIO::ImageOutput::create(format_path);
  if (!out) {
    error = OIIO::geterror();
    return false;
  }
  if (!out->supports("multiimage") || !out->supports("appendsubimage")) {
    error = std::string(out->format_name()) + " files hold one image, not an animation";
    return false;
  }
  std::vector<unsigned char> pixels;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    auto in = OIIO::ImageInput::open(frames[i]);
    if (!in) {
      error = OIIO::geterror();
      return false;
    }
    OIIO::ImageSpec spec(in->spec().width, in->spec().height, in->spec().nchannels, OIIO::TypeDesc::UINT8);
    spec.alpha_channel = in->spec().alpha_channel;
    const int rate[2] = {int(std::lround(fps * 100)), 100};
    spec.attribute("FramesPerSecond", OIIO::TypeRational, rate);
    spec.attribute("oiio:Movie", 1);
    spec.attribute("oiio:LoopCount", 0);  // forever
    pixels.resize(std::size_t(spec.width) * spec.height * spec.nchannels);
    if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, pixels.data())) {
      error = in->geterror();
      return false;
    }
    if (!out->open(file, spec, i == 0 ? OIIO::ImageOutput::Create : OIIO::ImageOutput::AppendSubimage) ||
        !out->write_image(OIIO::TypeDesc::UINT8, pixels.data())) {
      error = out->geterror();
      return false;
    }
  }
  return out->close() || (error = out->geterror(), false);
} catch (const std::exception& e) {
  error = e.what();
  return false;
}

const Api api{abi_version, &open_writer, &read, &read_size, &write_animation, &open_texture, &open_texture_pixels,
              &sample_texture};

}  // namespace

extern "C" __attribute__((visibility("default"))) const Api* r3d_image_plugin_api() { return &api; }
