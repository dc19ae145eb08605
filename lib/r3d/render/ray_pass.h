// The ray-traced render (RenderOptions::renderer = raytrace), internal to lib/r3d/render.
#pragma once

#include "r3d/core/progress.h"
#include "r3d/raytrace/ray_tracer.h"
#include "r3d/render/renderer.h"

#include <memory>
#include <vector>

namespace r3d::detail {

constexpr int kRayBandRows = 4;  // output rows per work item: small, as rows vary in cost

// The ray tracer for the scene as the options draw it (the camera it uses goes to `cam`;
// `extra` keeps the axes' objects alive). Throws UsageError for options out of range and for
// line drawings (wireframe, hidden-line), which it does not draw.
std::unique_ptr<RayTracer> prepare_ray_tracer(const Scene& scene, const RenderOptions& opt, unsigned threads,
                                              Camera& cam, std::vector<std::unique_ptr<Object>>& extra);

// Output rows [first_row, first_row + rows) into out's images from their row 0, in parallel
// bands (a progress step per band).
void trace_bands(const RayTracer& tracer, const RenderOptions& opt, int first_row, int rows, RenderResult& out,
                 unsigned threads, Progress* progress);

}  // namespace r3d::detail
