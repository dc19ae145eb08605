// The plugin's image textures: OpenImageIO's TextureSystem, one shared by the process. PNG and
// JPEG files are not MIP-mapped, so the system builds the levels itself (automip) the first
// time a file is looked up; look-ups are trilinear with anisotropic footprints.
#include "r3d/io/oiio_texture.h"

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>
#include <OpenImageIO/strutil.h>
#include <OpenImageIO/texture.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <unistd.h>

namespace r3d::image_plugin {
namespace {

OIIO::TextureSystem& texture_system() {
  static OIIO::TextureSystem* ts = [] {
    OIIO::TextureSystem* t = OIIO::TextureSystem::create(/*shared=*/false);
    t->attribute("automip", 1);
    t->attribute("autotile", 64);
    t->attribute("max_memory_MB", 1024.0f);
    return t;
  }();
  return *ts;
}

OIIO::TextureOpt::Wrap oiio_wrap(Wrap w) {
  switch (w) {
    case Wrap::clamp: return OIIO::TextureOpt::WrapClamp;
    case Wrap::black: return OIIO::TextureOpt::WrapBlack;
    default: return OIIO::TextureOpt::WrapPeriodic;
  }
}

OIIO::TextureOpt options(Wrap wrap, Filter filter) {
  OIIO::TextureOpt opt;
  opt.swrap = opt.twrap = oiio_wrap(wrap);
  switch (filter) {
    case Filter::trilinear: opt.mipmode = OIIO::TextureOpt::MipModeTrilinear; break;
    case Filter::bilinear:
    case Filter::closest: opt.mipmode = OIIO::TextureOpt::MipModeNoMIP; break;
    default: opt.mipmode = OIIO::TextureOpt::MipModeAniso;
  }
  opt.interpmode = filter == Filter::closest ? OIIO::TextureOpt::InterpClosest : OIIO::TextureOpt::InterpBilinear;
  return opt;
}

// The folder for textures made from pixels in memory, removed when the process ends (the
// TextureSystem reopens its files whenever it likes, so they stay while the process runs).
class PixelFolder {
 public:
  const std::string& path() {
    if (path_.empty()) {
      std::string pattern = (std::filesystem::temp_directory_path() / "render3d-textures-XXXXXX").string();
      if (mkdtemp(pattern.data())) path_ = pattern;
    }
    return path_;
  }
  ~PixelFolder() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }

 private:
  std::string path_;
};

// A new file name in that folder.
std::string temporary_texture(std::string& error) {
  static PixelFolder folder;
  static std::atomic<int> made{0};
  if (folder.path().empty()) {
    error = "cannot make a temporary folder for it";
    return {};
  }
  return folder.path() + "/" + std::to_string(made++) + ".exr";
}

// Writes the image as a MIP-mapped float texture, so that the TextureSystem filters those
// values as they are.
bool write_texture(const OIIO::ImageBuf& image, const std::string& file, std::string& error) {
  OIIO::ImageSpec config;
  config.tile_width = config.tile_height = 64;
  config.format = OIIO::TypeDesc::FLOAT;
  if (!OIIO::ImageBufAlgo::make_texture(OIIO::ImageBufAlgo::MakeTxTexture, image, file, config)) {
    error = OIIO::geterror();
    return false;
  }
  return true;
}

struct Handle {
  OIIO::TextureSystem::TextureHandle* handle;
  int channels;  // looked up: 1 (grey) or 3
};

// The handles live as long as the process (the TextureSystem owns the files): kept here, so
// that they stay reachable and are never freed under a renderer still holding one.
constexpr std::int64_t kMaxTexturePixels = std::int64_t(8192) * 8192;

Handle* keep(const Handle& h) {
  static std::mutex mutex;
  static std::deque<Handle> handles;
  const std::lock_guard lock(mutex);
  handles.push_back(h);
  return &handles.back();
}

}  // namespace

void* open_as_stored(const std::string& path, TextureInfo& info, std::string& error) try {
  OIIO::TextureSystem& ts = texture_system();
  OIIO::TextureSystem::TextureHandle* h = ts.get_texture_handle(OIIO::ustring(path));
  OIIO::ImageSpec spec;
  if (!h || !ts.get_imagespec(h, nullptr, 0, spec)) {
    error = ts.geterror();
    if (error.empty()) error = "not an image OpenImageIO can read";
    return nullptr;
  }
  // From the header, before a pixel is read: the first look-up below reads them all (a 400 KB
  // PNG of 20000 x 20000 took 44 s and 3.4 GB), as would the sRGB decoding.
  if (std::int64_t(spec.width) * spec.height > kMaxTexturePixels) {
    error = std::to_string(spec.width) + " x " + std::to_string(spec.height) +
            " pixels, over the 8192 x 8192 a texture may have";
    return nullptr;
  }
  info.width = spec.width;
  info.height = spec.height;
  info.channels = spec.nchannels;
  const std::string space = spec.get_string_attribute("oiio:ColorSpace");
  info.srgb = OIIO::Strutil::icontains(space, "srgb");
  const Handle out{h, spec.nchannels >= 3 ? 3 : 1};
  // One look-up over the whole image reads every pixel (to make the MIP levels): a damaged file
  // fails here, before any rendering.
  OIIO::TextureOpt opt = options(Wrap::clamp, Filter::anisotropic);
  float rgb[3];
  if (!ts.texture(h, nullptr, opt, 0.5f, 0.5f, 1.0f, 0.0f, 0.0f, 1.0f, out.channels, rgb)) {
    error = ts.geterror();
    if (error.empty()) error = "its pixels cannot be read";
    return nullptr;
  }
  return keep(out);
} catch (const std::exception& e) {
  error = e.what();
  return nullptr;
}

bool sample_texture(void* texture, Wrap wrap, Filter filter, const TextureQuery& q, std::string& error) try {
  OIIO::TextureSystem& ts = texture_system();
  const Handle& h = *static_cast<const Handle*>(texture);
  OIIO::TextureSystem::Perthread* thread = ts.get_perthread_info();
  OIIO::TextureOpt opt = options(wrap, filter);
  bool ok = true;
  for (std::size_t i = 0; i < q.count; ++i) {
    float* out = q.rgb + 3 * i;
    if (!ts.texture(h.handle, thread, opt, q.s[i], q.t[i], q.dsdx[i], q.dtdx[i], q.dsdy[i], q.dtdy[i], h.channels,
                    out)) {
      ok = false;
      std::fill_n(out, 3, 0.0f);
      continue;
    }
    if (h.channels == 1) out[1] = out[2] = out[0];
  }
  if (!ok) error = ts.geterror();
  return ok;
} catch (const std::exception& e) {
  error = e.what();
  return false;
}

void* open_texture_pixels(int width, int height, int channels, const float* pixels, TextureInfo& info,
                          std::string& error) try {
  const std::string file = temporary_texture(error);
  if (file.empty()) return nullptr;
  OIIO::ImageBuf image(OIIO::ImageSpec(width, height, channels, OIIO::TypeDesc::FLOAT), const_cast<float*>(pixels));
  if (!write_texture(image, file, error)) return nullptr;
  return open_as_stored(file, info, error);
} catch (const std::exception& e) {
  error = e.what();
  return nullptr;
}

void* open_texture(const std::string& path, TextureInfo& info, std::string& error) try {
  TextureInfo stored;
  void* handle = open_as_stored(path, stored, error);
  if (!handle || !stored.srgb) {
    info = stored;
    return handle;
  }
  // An sRGB file is decoded to linear light first, as POV-Ray does, so that filtering averages
  // light, not encoded values (which would darken every edge between bright and dark texels).
  // Into floats: left to itself, colorconvert keeps the file's 8 bits, which would round the
  // linear values of dark texels to steps of 1/255 (sRGB 17 came out as 13, 5 as 0).
  OIIO::ImageBuf encoded(path);
  OIIO::ImageSpec spec = encoded.spec();
  spec.set_format(OIIO::TypeDesc::FLOAT);
  OIIO::ImageBuf linear(spec);
  if (!OIIO::ImageBufAlgo::colorconvert(linear, encoded, "sRGB", "linear")) {
    error = linear.geterror();
    return nullptr;
  }
  const std::string file = temporary_texture(error);
  if (file.empty() || !write_texture(linear, file, error)) return nullptr;
  void* decoded = open_as_stored(file, info, error);
  info.srgb = true;  // the file's values were sRGB; the texture's are linear
  return decoded;
} catch (const std::exception& e) {
  error = e.what();
  return nullptr;
}

}  // namespace r3d::image_plugin
