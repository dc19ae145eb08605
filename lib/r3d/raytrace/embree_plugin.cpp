// The Embree plugin (embree_api.h): a BVH over the ray tracer's triangles and ray queries,
// nothing else. Built as a module that only the ray tracer loads.
#include "r3d/raytrace/embree_api.h"

#include <embree3/rtcore.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace r3d::embree {
namespace {

struct Scene {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  ~Scene() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }
};

std::string device_error(RTCDevice device, const char* what) {
  const RTCError code = rtcGetDeviceError(device);
  return std::string("Embree: ") + what + " failed (error " + std::to_string(int(code)) + ")";
}

void* build(const MeshView* meshes, std::size_t count, unsigned threads, BuildQuality quality, std::string& error) {
  auto s = std::make_unique<Scene>();
  // Embree's own worker threads for the build, as many as the render uses.
  const std::string config = "threads=" + std::to_string(threads ? threads : 1) + ",set_affinity=0";
  s->device = rtcNewDevice(config.c_str());
  if (!s->device) {
    error = "Embree: cannot create a device (" + std::to_string(int(rtcGetDeviceError(nullptr))) + ")";
    return nullptr;
  }
  s->scene = rtcNewScene(s->device);
  // Robust: rays through shared edges and vertices never slip between triangles.
  rtcSetSceneFlags(s->scene, RTC_SCENE_FLAG_ROBUST);
  const RTCBuildQuality q = quality == BuildQuality::low ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_MEDIUM;
  rtcSetSceneBuildQuality(s->scene, q);
  for (std::size_t i = 0; i < count; ++i) {
    const MeshView& m = meshes[i];
    RTCGeometry g = rtcNewGeometry(s->device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // The scene's quality alone leaves the SAH builder on: the geometry's picks Morton's.
    rtcSetGeometryBuildQuality(g, q);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, m.positions, 0,
                               3 * sizeof(float), m.vertex_count);
    rtcSetSharedGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, m.indices, 0,
                               3 * sizeof(std::uint32_t), m.triangle_count);
    rtcCommitGeometry(g);
    // Geometry ids follow the order of attachment in a new scene: mesh i gets id i.
    rtcAttachGeometryByID(s->scene, g, unsigned(i));
    rtcReleaseGeometry(g);
  }
  rtcCommitScene(s->scene);
  if (rtcGetDeviceError(s->device) != RTC_ERROR_NONE) {
    error = device_error(s->device, "building the BVH");
    return nullptr;
  }
  return s.release();
}

void release(void* scene) { delete static_cast<Scene*>(scene); }

// The library's rays are Embree's, field for field: handed over without a copy.
static_assert(sizeof(Ray) == sizeof(RTCRay) && alignof(Ray) == alignof(RTCRay));
static_assert(offsetof(Ray, tnear) == offsetof(RTCRay, tnear) && offsetof(Ray, dir) == offsetof(RTCRay, dir_x) &&
              offsetof(Ray, tfar) == offsetof(RTCRay, tfar) && offsetof(Ray, flags) == offsetof(RTCRay, flags));
static_assert(sizeof(RayHit) == sizeof(RTCRayHit) && offsetof(RayHit, u) == offsetof(RTCRayHit, hit.u) &&
              offsetof(RayHit, triangle) == offsetof(RTCRayHit, hit.primID) &&
              offsetof(RayHit, mesh) == offsetof(RTCRayHit, hit.geomID) &&
              offsetof(RayHit, instance) == offsetof(RTCRayHit, hit.instID));

void intersect(const void* scene, RayHit* rays, std::size_t count) {
  const RTCScene s = static_cast<const Scene*>(scene)->scene;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  auto* rh = reinterpret_cast<RTCRayHit*>(rays);
  if (count == 1) {
    rtcIntersect1(s, &context, rh);
    return;
  }
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcIntersect1M(s, &context, rh, unsigned(count), sizeof(RTCRayHit));
}

void occluded(const void* scene, Ray* rays, std::size_t count) {
  const RTCScene s = static_cast<const Scene*>(scene)->scene;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  auto* r = reinterpret_cast<RTCRay*>(rays);
  if (count == 1) {
    rtcOccluded1(s, &context, r);
    return;
  }
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  rtcOccluded1M(s, &context, r, unsigned(count), sizeof(RTCRay));
}

const Api api{abi_version, build, release, intersect, occluded};

}  // namespace
}  // namespace r3d::embree

extern "C" __attribute__((visibility("default"))) const r3d::embree::Api* r3d_embree_plugin_api() {
  return &r3d::embree::api;
}
