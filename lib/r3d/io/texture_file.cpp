#include "r3d/io/texture_file.h"

#include "r3d/io/image_plugin.h"

#include <filesystem>
#include <system_error>
#include <vector>

namespace r3d {
namespace {

image_plugin::Wrap plugin_wrap(TextureWrap w) {
  switch (w) {
    case TextureWrap::clamp: return image_plugin::Wrap::clamp;
    case TextureWrap::black: return image_plugin::Wrap::black;
    default: return image_plugin::Wrap::repeat;
  }
}

class PluginTexture final : public TextureSampler {
 public:
  PluginTexture(const image_plugin::Api& api, void* handle) : api_(api), handle_(handle) {}

  void sample(const TextureLookups& q, TextureWrap wrap, TextureFilter filter, float* rgb) const noexcept override {
    const image_plugin::TextureQuery query{q.count, q.s, q.t, q.dsdx, q.dtdx, q.dsdy, q.dtdy, rgb};
    std::string error;
    // The file was read through when opened: a failure now (a file changed under us) leaves
    // black texels rather than stopping the render half way.
    api_.sample_texture(handle_, plugin_wrap(wrap), image_plugin::Filter(int(filter)), query, error);
  }

 private:
  const image_plugin::Api& api_;
  void* handle_;  // lives as long as the process (the plugin's TextureSystem owns the file)
};

}  // namespace

TextureFile open_texture_file(const std::string& path, const SourceLoc& where) {
  const std::string what = "cannot read the texture '" + path + "'";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw IoError(what + ": no such file", where);
  if (std::filesystem::is_directory(path, ec)) throw IoError(what + ": is a directory", where);
  const image_plugin::Api* api = nullptr;
  try {
    api = &image_plugin::load(what);
  } catch (const IoError& e) {
    throw IoError(e.message(), where);
  }
  image_plugin::TextureInfo info;
  std::string error;
  void* handle = api->open_texture(std::filesystem::absolute(path, ec).string(), info, error);
  // OpenImageIO's messages can run to several lines: the first says what is wrong.
  if (!handle) throw IoError(what + ": " + error.substr(0, error.find('\n')), where);
  TextureFile out;
  out.sampler = std::make_shared<PluginTexture>(*api, handle);
  out.width = info.width;
  out.height = info.height;
  out.srgb = info.srgb;
  return out;
}

TextureFile texture_from_pixels(const Image& pixels) {
  const std::string what = "cannot make a texture of the pixels";
  if (pixels.width() <= 0 || pixels.height() <= 0 || pixels.channels() <= 0) throw IoError(what + ": there are none");
  const image_plugin::Api& api = image_plugin::load(what);
  const int channels = pixels.channels() >= 3 ? 3 : 1;
  std::vector<float> packed(std::size_t(pixels.width()) * pixels.height() * channels);
  for (std::size_t i = 0; i < packed.size() / channels; ++i)
    for (int c = 0; c < channels; ++c) packed[i * channels + c] = pixels.data()[i * pixels.channels() + c];
  image_plugin::TextureInfo info;
  std::string error;
  void* handle = api.open_texture_pixels(pixels.width(), pixels.height(), channels, packed.data(), info, error);
  if (!handle) throw IoError(what + ": " + error);
  TextureFile out;
  out.sampler = std::make_shared<PluginTexture>(api, handle);
  out.width = info.width;
  out.height = info.height;
  return out;
}

}  // namespace r3d
