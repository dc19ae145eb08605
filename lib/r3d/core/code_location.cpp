#include "r3d/core/code_location.h"

#include <dlfcn.h>

namespace r3d {

std::filesystem::path code_folder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&code_folder), &info) == 0 || !info.dli_fname) return {};
  const std::filesystem::path binary(info.dli_fname);
  return binary.is_absolute() ? binary.parent_path() : std::filesystem::path();
}

}  // namespace r3d
