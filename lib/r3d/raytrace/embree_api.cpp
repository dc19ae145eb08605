#include "r3d/raytrace/embree_api.h"

#include "r3d/core/error.h"
#include "r3d/core/plugin.h"

namespace r3d::embree {
namespace {

struct Loaded {
  const Api* api = nullptr;
  std::string why_not;  // when api is null
};

Loaded open_embree_plugin() {
  Loaded r;
  auto entry = reinterpret_cast<EntryPoint>(open_plugin(file_name, entry_point, r.why_not));
  if (!entry) return r;
  r.api = entry();
  if (r.api->abi_version != embree::abi_version) {
    r.api = nullptr;
    r.why_not = std::string(file_name) + " is from another version of render3d";
  }
  return r;
}

}  // namespace

const Api& load(const std::string& action) {
  static const Loaded loaded = open_embree_plugin();  // thread-safe, once
  if (!loaded.api) throw IoError(action + ": the ray tracer needs the Embree plugin: " + loaded.why_not);
  return *loaded.api;
}

}  // namespace r3d::embree
