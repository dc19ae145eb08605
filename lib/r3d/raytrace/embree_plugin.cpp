// The Embree plugin (embree_api.h): a BVH over the ray tracer's triangles and ray queries,
// nothing else. Built as a module that only the ray tracer loads.
#include "r3d/raytrace/embree_api.h"

#include <embree3/rtcore.h>

#include <limits>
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

RTCRay to_rtc(const Ray& r) {
  RTCRay out;
  out.org_x = r.org[0];
  out.org_y = r.org[1];
  out.org_z = r.org[2];
  out.dir_x = r.dir[0];
  out.dir_y = r.dir[1];
  out.dir_z = r.dir[2];
  out.tnear = r.tnear;
  out.tfar = r.tfar;
  out.time = 0;
  out.mask = ~0u;
  out.id = 0;
  out.flags = 0;
  return out;
}

Hit to_hit(const RTCRayHit& rh) {
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return Hit{};
  return Hit{rh.ray.tfar, rh.hit.u, rh.hit.v, rh.hit.geomID, rh.hit.primID};
}

void intersect(const void* scene, const Ray* rays, Hit* hits, std::size_t count) {
  const RTCScene s = static_cast<const Scene*>(scene)->scene;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  auto setup = [](const Ray& r, RTCRayHit& rh) {
    rh.ray = to_rtc(r);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  };
  if (count == 1) {
    RTCRayHit rh;
    setup(rays[0], rh);
    rtcIntersect1(s, &context, &rh);
    hits[0] = to_hit(rh);
    return;
  }
  // Many rays at once are a row of camera rays: coherent, traced as packets.
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  thread_local std::vector<RTCRayHit> stream;
  stream.resize(count);
  for (std::size_t i = 0; i < count; ++i) setup(rays[i], stream[i]);
  rtcIntersect1M(s, &context, stream.data(), unsigned(count), sizeof(RTCRayHit));
  for (std::size_t i = 0; i < count; ++i) hits[i] = to_hit(stream[i]);
}

// Embree marks an occluded ray by setting tfar to -inf.
bool marked_occluded(const RTCRay& r) { return r.tfar == -std::numeric_limits<float>::infinity(); }

void occluded(const void* scene, const Ray* rays, bool* blocked, std::size_t count) {
  const RTCScene s = static_cast<const Scene*>(scene)->scene;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  if (count == 1) {
    RTCRay r = to_rtc(rays[0]);
    rtcOccluded1(s, &context, &r);
    blocked[0] = marked_occluded(r);
    return;
  }
  // Many rays at once are an area light's: from one point to a small square, so coherent,
  // which Embree's stream traversal turns into packets.
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  thread_local std::vector<RTCRay> stream;
  stream.resize(count);
  for (std::size_t i = 0; i < count; ++i) stream[i] = to_rtc(rays[i]);
  rtcOccluded1M(s, &context, stream.data(), unsigned(count), sizeof(RTCRay));
  for (std::size_t i = 0; i < count; ++i) blocked[i] = marked_occluded(stream[i]);
}

const Api api{abi_version, build, release, intersect, occluded};

}  // namespace
}  // namespace r3d::embree

extern "C" __attribute__((visibility("default"))) const r3d::embree::Api* r3d_embree_plugin_api() {
  return &r3d::embree::api;
}
