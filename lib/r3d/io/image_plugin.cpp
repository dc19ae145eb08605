#include "r3d/io/image_plugin.h"

#include "r3d/core/error.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>

// Set for this file only by lib/CMakeLists.txt.
#ifndef R3D_PLUGIN_FILE
#define R3D_PLUGIN_FILE "librender3d_oiio.so"
#endif
#ifndef R3D_INSTALL_PLUGIN_DIR_RELATIVE
#define R3D_INSTALL_PLUGIN_DIR_RELATIVE "lib/render3d"
#endif
#ifndef R3D_INSTALL_PLUGIN_DIR
#define R3D_INSTALL_PLUGIN_DIR ""
#endif
#ifndef R3D_BUILD_PLUGIN_DIR
#define R3D_BUILD_PLUGIN_DIR ""
#endif

namespace r3d::image_plugin {
namespace fs = std::filesystem;

namespace {

// Where the plugin may be, in order: as the standard library folder (lang/library_folder.cpp),
// next to the program or Python module holding this code, then where it is installed, then
// the build tree. RENDER3D_IMAGE_PLUGIN, when set, names the one file to use.
std::vector<fs::path> candidates() {
  if (const char* chosen = std::getenv("RENDER3D_IMAGE_PLUGIN"); chosen && *chosen) return {chosen};
  std::vector<fs::path> out;
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&candidates), &info) != 0 && info.dli_fname) {
    const fs::path binary(info.dli_fname);
    if (binary.is_absolute()) {
      out.push_back(binary.parent_path() / R3D_PLUGIN_FILE);
      out.push_back(binary.parent_path() / ".." / R3D_INSTALL_PLUGIN_DIR_RELATIVE / R3D_PLUGIN_FILE);
    }
  }
  for (const char* configured : {R3D_INSTALL_PLUGIN_DIR, R3D_BUILD_PLUGIN_DIR})
    if (*configured) out.push_back(fs::path(configured) / R3D_PLUGIN_FILE);
  return out;
}

struct Loaded {
  const Api* api = nullptr;
  std::string why_not;  // when api is null
};

Loaded open_plugin() {
  const std::vector<fs::path> paths = candidates();
  std::string looked;
  for (const fs::path& p : paths) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) {
      looked += (looked.empty() ? "" : ", ") + p.lexically_normal().string();
      continue;
    }
    // Never closed: OpenImageIO keeps threads and caches until the process exits.
    void* handle = dlopen(p.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) return {nullptr, std::string("cannot load the image plugin: ") + dlerror()};
    auto entry = reinterpret_cast<EntryPoint>(dlsym(handle, entry_point));
    const Api* api = entry ? entry() : nullptr;
    if (!api || api->abi_version != image_plugin::abi_version)
      return {nullptr, "the image plugin '" + p.string() + "' is from another version of render3d"};
    return {api, {}};
  }
  return {nullptr, "this format needs render3d's image plugin " R3D_PLUGIN_FILE
                   " (OpenImageIO), which is not installed (looked for " + looked + ")"};
}

}  // namespace

const Api& load(const std::string& action) {
  static const Loaded loaded = open_plugin();  // thread-safe, once
  if (!loaded.api) throw IoError(action + ": " + loaded.why_not);
  return *loaded.api;
}

}  // namespace r3d::image_plugin
