// The renderer: passes from a Scene to images.
#pragma once

#include "r3d/image/image.h"
#include "r3d/render/view.h"
#include "r3d/scene/scene.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace r3d {

// Which renderer draws the image: the scanline rasterizer or the (Embree) ray tracer.
enum class RendererKind { raster, raytrace };

struct RenderOptions {
  int width = 800, height = 600;  // output pixels
  int aa = 1;                     // aa x aa samples per pixel, box filtered
  unsigned threads = 0;           // 0 = all hardware threads; never changes the result
  // render() goes through render_rows (scan-line mode) and assembles the blocks: the same
  // pixels, a check that the two modes agree. Streaming callers use render_rows directly.
  bool scanline = false;
  bool progress = false;          // a progress bar on stderr for renders over a second (tty only)
  // Override every scene material's lighting model and draw mode (the CLI's --shading).
  std::optional<Lighting> lighting;
  std::optional<DrawMode> draw;
  glm::vec4 background{1.0f, 1.0f, 0.7913f, 1.0f};  // linear RGBA; OpenSCAD's #ffffe5
  bool transparent = false;       // background alpha 0 (colour ignored)
  ViewOptions view;
  // Shadows: unset = as each light says (scene lights cast shadows unless shadows=false; the
  // default light and --light do not); true/false switches them for every light.
  std::optional<bool> shadows;
  int shadow_map_size = 0;        // texels per side; 0 = from the image size (1024..4096)
  bool axes = false;              // draw the coordinate axes (length fitted) when the scene has none
  // The axes' letters X, Y, Z as flat meshes (AxisLabel in axes.h; text::label_mesh draws them
  // in the default font); unset: the axes are unlabelled.
  std::function<Mesh(const std::string& letter)> axis_label;
  // Arbitrary output variables, taken at the sample nearest each pixel's centre.
  bool want_depth = false;   // distance along the view direction, world units; +inf on background
  bool want_id = false;      // object index + 1; 0 on background
  bool want_normal = false;  // world-space unit shading normal; 0 on background
  // The colour as 8-bit sRGB with straight alpha (RenderResult::srgb8), the very bytes
  // write_image puts in a PNG, instead of the linear float image: a quarter of the memory
  // written per frame. result.color is then left empty.
  bool srgb8 = false;
  // The ray tracer (renderer = raytrace, docs/pipeline.md "Ray tracing"): it also draws
  // materials' reflect and ior and area lights, and traces exact shadows (no shadow maps).
  RendererKind renderer = RendererKind::raster;
  int max_depth = 16;        // secondary rays per path (reflection, refraction, see-through), 0..64
  int ao_samples = 0;        // ambient occlusion rays per hit, 0 (off)..1024
  double ao_distance = 0;    // world units an occluder counts within; 0 = a fifth of the scene's radius
};

// "raster" or "raytrace" (the CLI's --renderer, Python's renderer=); throws UsageError
// "what: expected 'raster' or 'raytrace', got 'name'" otherwise.
RendererKind parse_renderer(std::string_view name, std::string_view what);

struct RenderResult {
  Image color;   // width x height x 4, linear, alpha premultiplied (empty with options.srgb8)
  // With options.srgb8: width x height x 4 bytes, sRGB, straight alpha (premultiplied_to_srgb8).
  std::vector<std::uint8_t> srgb8;
  Image depth;   // x 1, when asked for
  Image id;      // x 1
  Image normal;  // x 3
  Camera camera; // the camera used
};

RenderResult render(const Scene& scene, const RenderOptions& options);

// The same, reusing result's images when they have the right size (animation, benchmarks:
// no new memory per frame, like a GPU renderer's framebuffer).
void render_into(const Scene& scene, const RenderOptions& options, RenderResult& result);

// Scan-line mode: the same pixels, delivered top to bottom in blocks of rows so that no
// whole-frame buffer is ever held (memory bounded by a few bands per thread, whatever the
// image size). sink(first_row, rows, block) gets rows [first_row, first_row + rows) as the
// first `rows` rows of block's images; block is reused for the next call.
using RowSink = std::function<void(int first_row, int rows, const RenderResult& block)>;
void render_rows(const Scene& scene, const RenderOptions& options, const RowSink& sink);

// Sets the overrides as a shading name says (parse_shading): a lighting model for surfaces, or lines.
void set_shading(RenderOptions& options, const ShadingChoice& shading);

// The material a scene object is drawn with: its own, with the options' overrides.
Material drawn_material(const Object& object, const RenderOptions& options);

// The triangles and normals an object is drawn with in `drawn` (its drawn_material): its own
// mesh, or with OpenMesh vertex normals (split at 30-degree creases) when smooth shading needs
// them and the mesh has none. The POV-Ray exporter writes exactly these.
std::shared_ptr<const Mesh> shading_mesh(const Object& object, const Material& drawn);

}  // namespace r3d
