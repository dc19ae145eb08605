#include "r3d/lang/library_folder.h"

#include "r3d/core/code_location.h"

#include <filesystem>
#include <system_error>
#include <vector>

// Set for this file only by lang/sources.cmake.
#ifndef R3D_INSTALL_DATADIR_RELATIVE
#define R3D_INSTALL_DATADIR_RELATIVE "share"
#endif
#ifndef R3D_INSTALL_LIBRARY_FOLDER
#define R3D_INSTALL_LIBRARY_FOLDER ""
#endif
#ifndef R3D_SOURCE_LIBRARY_FOLDER
#define R3D_SOURCE_LIBRARY_FOLDER ""
#endif

namespace r3d::lang {
namespace fs = std::filesystem;

namespace {

void add_in(const fs::path& dir, std::vector<fs::path>& out) {
  if (dir.empty() || !dir.is_absolute()) return;
  out.push_back(dir / ".." / R3D_INSTALL_DATADIR_RELATIVE / "render3d" / "libraries");
  out.push_back(dir / "libraries");
}

std::string find_folder() {
  std::vector<fs::path> candidates;
  add_in(code_folder(), candidates);
  std::error_code ec;
  add_in(fs::read_symlink("/proc/self/exe", ec).parent_path(), candidates);
  for (const char* configured : {R3D_INSTALL_LIBRARY_FOLDER, R3D_SOURCE_LIBRARY_FOLDER})
    if (*configured) candidates.emplace_back(configured);
  for (const auto& c : candidates)
    if (fs::is_directory(c / "render3d", ec)) return fs::weakly_canonical(c, ec).string();
  return {};
}

}  // namespace

const std::string& standard_library_folder() {
  static const std::string folder = find_folder();
  return folder;
}

}  // namespace r3d::lang
