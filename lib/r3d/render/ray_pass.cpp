// The ray tracer fed from a Scene: the same camera, lights, drawn materials, shading meshes
// and axes as the rasterizer's passes (renderer.cpp), handed to raytrace/.
#include "r3d/render/ray_pass.h"

#include "r3d/render/axes.h"
#include "r3d/core/error.h"
#include "r3d/core/progress.h"
#include "r3d/core/thread_pool.h"
#include "r3d/raytrace/ray_tracer.h"
#include "r3d/scene/camera.h"
#include "r3d/shading/lighting.h"

#include <algorithm>
#include <string>

namespace r3d::detail {
namespace {

void check_options(const RenderOptions& opt) {
  if (opt.width <= 0 || opt.height <= 0 || opt.aa <= 0)
    throw UsageError("image size and anti-aliasing must be positive");
  if (std::int64_t(opt.width) * opt.aa > (1 << 16) || std::int64_t(opt.height) * opt.aa > (1 << 16))
    throw UsageError("image too large: at most 65536 samples per side");
  if (opt.max_depth < 0 || opt.max_depth > kMaxTraceDepth)
    throw UsageError("ray tracing depth must be 0.." + std::to_string(kMaxTraceDepth) + ", got " +
                     std::to_string(opt.max_depth));
  if (opt.ao_samples < 0 || opt.ao_samples > kMaxAoSamples)
    throw UsageError("ambient occlusion samples must be 0.." + std::to_string(kMaxAoSamples) + ", got " +
                     std::to_string(opt.ao_samples));
  if (!(opt.ao_distance >= 0) || !std::isfinite(opt.ao_distance))
    throw UsageError("ambient occlusion distance must be a finite number >= 0");
}

// The lights as the rasterizer resolves them, with area lights' squares.
std::vector<TraceLight> trace_lights(const Scene& scene, const RenderOptions& opt, const Camera& cam) {
  std::vector<TraceLight> out;
  const vec3 target = scene.bounds().empty() ? vec3(0) : scene.bounds().center();
  for (Light l : resolve_lights(scene, cam)) {
    if (opt.shadows) l.shadows = *opt.shadows;
    const std::vector<ShadingLight> s = shading_lights({l});
    if (s.empty()) continue;
    TraceLight t;
    t.light = s[0];
    const AreaLightAxes axes = area_light_axes(l, target);
    t.axis1 = glm::vec3(axes.axis1);
    t.axis2 = glm::vec3(axes.axis2);
    t.samples = std::clamp(l.samples, 1, kMaxAreaSamples);
    out.push_back(t);
  }
  return out;
}

}  // namespace

std::unique_ptr<RayTracer> prepare_ray_tracer(const Scene& scene, const RenderOptions& opt, unsigned threads,
                                              Camera& cam, std::vector<std::unique_ptr<Object>>& extra) {
  check_options(opt);
  const double aspect = double(opt.width) / opt.height;
  const Bounds bounds = scene.bounds(threads);
  const double axes = axes_length(scene, bounds, opt.axes);
  cam = resolve_camera(scene, bounds, view_with_axes(opt.view, axes), aspect);
  TraceSetup s;
  s.width = opt.width;
  s.height = opt.height;
  s.aa = opt.aa;
  s.world_to_clip = camera_matrix(cam, aspect);
  const CameraCentre centre = camera_centre(cam, aspect);
  s.eye = glm::vec3(centre.eye);
  s.forward = glm::vec3(centre.forward);
  s.perspective = centre.finite;
  s.background = opt.transparent ? glm::vec4(0)
                                 : glm::vec4(glm::vec3(opt.background) * opt.background.a, opt.background.a);
  s.lights = trace_lights(scene, opt, cam);
  s.max_depth = opt.max_depth;
  s.ao_samples = opt.ao_samples;
  s.ao_distance = float(opt.ao_distance);
  s.threads = threads;
  if (axes > 0)
    for (auto& o : axes_objects(axes, cam, aspect, opt.width * opt.aa, opt.height * opt.aa, opt.aa, opt.axis_label))
      extra.push_back(std::make_unique<Object>(std::move(o)));
  auto add = [&](const Object& obj, bool casts) {
    if (!obj.mesh || obj.mesh->triangles.empty()) return;
    const Material drawn = casts ? drawn_material(obj, opt) : obj.material;
    if (drawn.draw != DrawMode::surface)
      throw UsageError(std::string("the ray tracer draws surfaces only: shading '") + shading_name(drawn) +
                       "' needs --renderer raster");
    s.objects.push_back({shading_mesh(obj, drawn), drawn, casts});
  };
  for (const Object& obj : scene.objects) add(obj, true);
  for (const auto& obj : extra) add(*obj, false);
  return std::make_unique<RayTracer>(std::move(s));
}

TraceImages trace_images(RenderResult& r) {
  return {&r.color, r.depth.empty() ? nullptr : &r.depth, r.id.empty() ? nullptr : &r.id,
          r.normal.empty() ? nullptr : &r.normal};
}

void trace_bands(const RayTracer& tracer, const RenderOptions& opt, int first_row, int rows, RenderResult& out,
                 unsigned threads, Progress* progress) {
  const TraceImages images = trace_images(out);
  const int bands = (rows + kRayBandRows - 1) / kRayBandRows;
  parallel_for(std::size_t(bands), threads, [&](std::size_t b) {
    const int r0 = int(b) * kRayBandRows, r1 = std::min(rows, r0 + kRayBandRows);
    for (int r = r0; r < r1; ++r) tracer.trace_row(first_row + r, r, images);
    if (progress) progress->step();
  });
  (void)opt;
}

}  // namespace r3d::detail
