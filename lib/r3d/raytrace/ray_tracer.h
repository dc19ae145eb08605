// The ray tracer: the rasterizer's peer (docs/pipeline.md, "Ray tracing"). It is given what
// render/ resolves for both (camera matrix, lights, objects with their drawn materials and
// shading meshes) and lights every hit with the rasterizer's lighting (shading/lighting.h),
// adding what rays can do: exact hard shadows, area lights (soft shadows), reflection,
// refraction with Fresnel's law, ambient occlusion. Every sample's rays are a fixed function
// of the sample's position, so the bytes never depend on the thread count.
#pragma once

#include "r3d/geometry/mesh.h"
#include "r3d/image/image.h"
#include "r3d/math/types.h"
#include "r3d/scene/material.h"
#include "r3d/shading/lighting.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace r3d {

struct TraceObject {
  std::shared_ptr<const Mesh> mesh;  // world space; with vertex normals when smooth shaded
  Material material;                 // as drawn (overrides applied)
  bool casts_shadows = true;         // false: shadow and occlusion rays pass through it (the axes)
};

struct TraceLight {
  ShadingLight light;                // its lighting; shadows: whether it casts them
  // An area light (point lights only): the square's two sides, world units; zero: a point.
  glm::vec3 axis1{0}, axis2{0};
  int samples = 1;                   // per side, edges included
};

// Limits on the rays a sample may spawn (also what the language and CLI check against).
inline constexpr int kMaxTraceDepth = 64;
inline constexpr int kDefaultTraceDepth = 16;
inline constexpr int kMaxAreaSamples = 64;    // per side: 4096 shadow rays per light and hit
inline constexpr int kMaxAoSamples = 1024;
// A secondary ray contributing less than this to its sample is not traced (POV-Ray's
// default adc_bailout, so exported scenes cut the same rays).
inline constexpr float kRayBailout = 1.0f / 255.0f;

// How the BVH is built: Embree's Morton-code builder (fast: about 4x quicker to build) or its
// SAH builder (thorough); automatic is fast: measured, its trees trace as fast or faster on
// the reference scenes (docs/pipeline.md, "Which BVH builder"). Thorough is kept for the
// benchmark and the tests, which compare the two.
enum class BvhBuild { automatic, fast, thorough };

struct TraceSetup {
  int width = 0, height = 0;   // output pixels
  int aa = 1;                  // aa x aa samples per pixel at the rasterizer's sample positions
  mat4 world_to_clip{1.0};     // the view's matrix, as the rasterizer's (depth 0 near, 1 far)
  glm::vec3 eye{0};            // the centre of projection (perspective views)
  glm::vec3 forward{0, 0, -1}; // unit viewing direction
  bool perspective = true;
  glm::vec4 background{0};     // premultiplied
  std::vector<TraceLight> lights;
  std::vector<TraceObject> objects;  // the id AOV is the index + 1
  int max_depth = kDefaultTraceDepth;  // secondary rays (reflection, refraction, see-through) per path
  int ao_samples = 0;          // ambient occlusion rays per hit; 0 = off
  float ao_distance = 0;       // world units; 0 = a fifth of the scene's bounding radius
  unsigned threads = 1;
  BvhBuild bvh = BvhBuild::automatic;
};

// Output images (any may be null: not wanted), sized width x rows by the caller: colour x 4
// (linear, premultiplied), depth x 1 (along the view direction; +inf on background), id x 1,
// normal x 3 (world-space shading normal), AOVs at the sample nearest the pixel centre.
struct TraceImages {
  Image* color = nullptr;
  Image* depth = nullptr;
  Image* id = nullptr;
  Image* normal = nullptr;
};

class RayTracer {
 public:
  // Builds the BVH (through the Embree plugin). Throws IoError when the plugin is missing.
  explicit RayTracer(TraceSetup setup);
  ~RayTracer();
  RayTracer(const RayTracer&) = delete;
  RayTracer& operator=(const RayTracer&) = delete;

  // Pixel rows [first, first + count) into the images' rows 0 .. count - 1, rows in parallel.
  void trace_rows(int first, int count, const TraceImages& out, unsigned threads) const;
  // One row of pixels (pixel row `row`) into row `out_row` of the images.
  void trace_row(int row, int out_row, const TraceImages& out) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace r3d
