// The ray queries of the ray tracer live in a plugin, librender3d_embree.so, opened with
// dlopen on first use: Embree and TBB cost a process start-up time that a rasterized render
// (or `render3d --version`) should not pay. This header is the contract between the library
// and the plugin; both are built from this tree together. The plugin only builds Embree's BVH
// over triangles and answers ray queries: everything else of the ray tracer (cameras,
// shading, sampling) is the library's, so the plugin knows no render3d type.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace r3d::embree {

// Bumped whenever Api or the types below change: a stale plugin is refused, not called.
inline constexpr int abi_version = 3;

// A ray, laid out as Embree's RTCRay (the plugin checks it), so that arrays of rays go to
// Embree as they are, without a copy each way. World units, single precision. It covers
// org + t * dir for t in [tnear, tfar]; after `occluded`, tfar is -inf when something lies
// on it. Make rays with make_ray (the other fields as Embree wants them).
struct alignas(16) Ray {
  float org[3];
  float tnear;
  float dir[3];
  float time;
  float tfar;
  std::uint32_t mask, id, flags;
};

inline constexpr std::uint32_t kNoHit = ~0u;

// A ray and, after `intersect`, its nearest hit: Embree's RTCRayHit (one instance level).
struct alignas(16) RayHit {
  Ray ray;           // tfar: the hit's distance
  float ng[3];       // unnormalised geometric normal (unused by the library)
  float u, v;        // barycentrics of the triangle's 2nd and 3rd vertex
  std::uint32_t triangle;
  std::uint32_t mesh = kNoHit;  // index of the mesh in the list given to build; kNoHit: missed
  std::uint32_t instance;
  bool hit() const { return mesh != kNoHit; }
};

inline Ray make_ray(float ox, float oy, float oz, float dx, float dy, float dz, float tnear, float tfar) {
  return Ray{{ox, oy, oz}, tnear, {dx, dy, dz}, 0.0f, tfar, ~0u, 0u, 0u};
}
inline RayHit make_query(const Ray& r) {
  RayHit q;
  q.ray = r;
  q.mesh = kNoHit;
  q.instance = kNoHit;
  return q;
}
inline bool blocked(const Ray& r) { return r.tfar == -std::numeric_limits<float>::infinity(); }

// A triangle mesh: positions x, y, z per vertex (with 4 floats of padding after the last, as
// Embree reads 16 bytes at a time), three vertex indices per triangle. The arrays are
// shared, not copied: they must outlive the scene built from them.
struct MeshView {
  const float* positions = nullptr;
  std::size_t vertex_count = 0;
  const std::uint32_t* indices = nullptr;
  std::size_t triangle_count = 0;
};

// Embree's builders: low is its Morton-code builder (RTC_BUILD_QUALITY_LOW for the scene and
// every geometry: both are needed), medium its SAH builder (better trees, slower to build).
enum class BuildQuality : int { low = 0, medium = 1 };

// Functions report failure by returning null with a message in `error`; no exception
// crosses the plugin boundary. The query functions may be called from many threads at once.
struct Api {
  int abi_version;
  // Builds the BVH over the meshes with `threads` worker threads.
  void* (*build)(const MeshView* meshes, std::size_t count, unsigned threads, BuildQuality quality,
                 std::string& error);
  void (*release)(void* scene);
  // The nearest hit of each ray, in place. Many rays at once are taken as coherent (a row
  // of camera rays, shadow rays of neighbouring points): Embree traces them as packets.
  void (*intersect)(const void* scene, RayHit* rays, std::size_t count);
  // Whether anything lies on each ray (any hit, not the nearest), in place: blocked(ray).
  void (*occluded)(const void* scene, Ray* rays, std::size_t count);
};

// The plugin's file (core/plugin.h says where it is looked for) and its one exported symbol.
inline constexpr const char* file_name = "librender3d_embree.so";
inline constexpr const char* entry_point = "r3d_embree_plugin_api";
using EntryPoint = const Api* (*)();

// The plugin's Api, loaded on first call. Throws IoError "<action>: <why it is not there>".
const Api& load(const std::string& action);

}  // namespace r3d::embree
