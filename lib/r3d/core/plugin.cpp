#include "r3d/core/plugin.h"

#include "r3d/core/code_location.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <system_error>
#include <vector>

// Set for this file only by lib/CMakeLists.txt.
#ifndef R3D_INSTALL_PLUGIN_DIR_RELATIVE
#define R3D_INSTALL_PLUGIN_DIR_RELATIVE "lib/render3d"
#endif
#ifndef R3D_INSTALL_PLUGIN_DIR
#define R3D_INSTALL_PLUGIN_DIR ""
#endif
#ifndef R3D_BUILD_PLUGIN_DIR
#define R3D_BUILD_PLUGIN_DIR ""
#endif

namespace r3d {
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> plugin_dirs() {
  if (const char* chosen = std::getenv("RENDER3D_PLUGIN_DIR"); chosen && *chosen) return {chosen};
  std::vector<fs::path> out;
  if (const fs::path code = code_folder(); !code.empty()) {
    out.push_back(code);
    out.push_back(code / ".." / R3D_INSTALL_PLUGIN_DIR_RELATIVE);
  }
  for (const char* configured : {R3D_INSTALL_PLUGIN_DIR, R3D_BUILD_PLUGIN_DIR})
    if (*configured) out.emplace_back(configured);
  return out;
}

}  // namespace

void* open_plugin(const std::string& file_name, const char* entry_point, std::string& why_not) {
  std::string looked;
  for (const fs::path& dir : plugin_dirs()) {
    const fs::path path = (dir / file_name).lexically_normal();
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      looked += (looked.empty() ? "" : ", ") + path.string();
      continue;
    }
    // Never closed: a plugin's libraries may keep threads and caches until the process exits.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      why_not = std::string("cannot load ") + dlerror();
      return nullptr;
    }
    void* entry = dlsym(handle, entry_point);
    if (!entry) why_not = "'" + path.string() + "' is not a render3d plugin (no " + entry_point + ")";
    return entry;
  }
  why_not = "render3d's plugin " + file_name + " is not installed (looked for " + looked + ")";
  return nullptr;
}

}  // namespace r3d
