// The image formats beyond PNG (JPEG, TIFF, EXR, ...) live in a plugin, librender3d_oiio.so,
// opened with dlopen on first use: OpenImageIO and the ~250 libraries it pulls in cost a
// process about 0.4 s of start-up, which a PNG render should not pay. This header is the
// contract between the library and the plugin; both are built from this tree together.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace r3d::image_plugin {

// Bumped whenever Api or the types below change: a stale plugin is refused, not called.
inline constexpr int abi_version = 2;

enum class PixelType { uint8, uint16, float32, other };

// How pixels are laid out in a file: interleaved channels, rows top to bottom.
struct Layout {
  int width = 0, height = 0, channels = 0;
  PixelType type = PixelType::uint8;
  int alpha_channel = -1;      // -1: none
  bool srgb = false;           // the values are sRGB encoded (tagged as such in the file)
  bool straight_alpha = false; // colour not multiplied by alpha
};

// An open output file; rows are handed over in order, in the layout's type.
class Writer {
 public:
  virtual ~Writer() = default;
  // Rows [begin, end). Returns false with error() set on failure.
  virtual bool write_rows(int begin, int end, const void* pixels) = 0;
  virtual bool close() = 0;
  virtual std::string error() const = 0;
};

struct ReadResult {
  Layout layout;               // type as stored in the file
  std::vector<float> pixels;   // integers scaled to 0..1, alpha as stored
};

// Functions report failure by returning null / false with a message in `error`; no
// exception crosses the plugin boundary.
struct Api {
  int abi_version;
  // Opens `file` for writing in the format `format_path`'s extension names (the file itself
  // is a temporary name).
  std::unique_ptr<Writer> (*open_writer)(const std::string& format_path, const std::string& file,
                                         const Layout& layout, std::string& error);
  bool (*read)(const std::string& path, ReadResult& out, std::string& error);
  // The size the file's header announces, without decoding the pixels.
  bool (*read_size)(const std::string& path, int& width, int& height, std::string& error);
  // Image files of one size (`frames`, in order) as one animation in a multi-image format
  // (GIF), `fps` frames a second, looping; `file` is a temporary name as for open_writer.
  bool (*write_animation)(const std::vector<std::string>& frames, const std::string& format_path,
                          const std::string& file, double fps, std::string& error);
};

// The plugin's file (core/plugin.h says where it is looked for) and its one exported symbol.
inline constexpr const char* file_name = "librender3d_oiio.so";
inline constexpr const char* entry_point = "r3d_image_plugin_api";
using EntryPoint = const Api* (*)();

// The plugin's Api, loaded on first call. Throws IoError "<action>: <why it is not there>",
// e.g. action "cannot write 'a.exr'".
const Api& load(const std::string& action);

}  // namespace r3d::image_plugin
