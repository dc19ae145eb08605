// The render passes: vertices -> clip -> triangle setup and binning into bands -> per band:
// scanline Z-buffer into a visibility buffer, one shading evaluation per visible sample,
// box-filter resolve. Bands are independent, so they run in parallel and the bytes never
// depend on the thread count.
#include "r3d/render/renderer.h"

#include "r3d/render/frame.h"
#include "r3d/render/axes.h"
#include "r3d/render/ray_pass.h"

#include "r3d/core/cancel.h"
#include "r3d/core/progress.h"
#include "r3d/core/thread_pool.h"
#include "r3d/geometry/edges.h"
#include "r3d/image/color.h"
#include "r3d/raster/clip.h"
#include "r3d/raster/lines.h"
#include "r3d/shading/lighting.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <utility>
#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace r3d {
namespace {

using namespace detail;

// A textured object's pattern space and texture coordinates.
void prepare_texture(PreparedObject& p) {
  p.texture = place_texture(*p.material.texture, *p.mesh, p.see_through ? p.material.color.a : 1.0f);
  // Textured surfaces are lit per sample: Gouraud's lit vertices have no texture.
  if (p.material.lighting == Lighting::gouraud) p.material.lighting = Lighting::phong;
}

void prepare_objects(const Scene& scene, const RenderOptions& opt, Frame& f) {
  std::uint32_t prim = 0;
  std::vector<const Object*> all;
  for (const auto& obj : scene.objects) all.push_back(&obj);
  for (const auto& obj : f.extra_objects) all.push_back(obj.get());
  for (const Object* op : all) {
    const Object& obj = *op;
    if (!obj.mesh || obj.mesh->triangles.empty()) continue;
    const bool extra = op < scene.objects.data() || op >= scene.objects.data() + scene.objects.size();
    PreparedObject p;
    p.object = &obj;
    p.material = obj.material;
    p.casts_shadows = !extra;
    if (!extra) p.material = drawn_material(obj, opt);
    p.cull = obj.two_sided ? CullMode::none : CullMode::back;
    p.mesh = shading_mesh(obj, p.material);
    if (p.material.draw != DrawMode::surface) p.edges = feature_edges(*p.mesh, 1.0);
    const float a = p.material.color.a;
    if (p.material.draw == DrawMode::surface && a < 1.0f) {
      // Both faces show through a see-through object, as in POV-Ray.
      p.see_through = true;
      p.cull = CullMode::none;
      const float clamped = std::max(a, 0.0f);
      p.material.color = glm::vec4(glm::vec3(p.material.color) * clamped, clamped);
      f.any_see_through = true;
    }
    if (p.material.draw == DrawMode::surface && p.material.texture) prepare_texture(p);
    p.first_prim = prim;
    p.triangles = p.mesh->triangles.data();
    prim += std::uint32_t(p.mesh->triangles.size());
    f.objects.push_back(std::move(p));
  }
  f.prim_count = prim;
}

// Transforms every vertex to clip space and, for Gouraud, lights it.
void vertex_stage(Frame& f, unsigned threads) {
  for (auto& p : f.objects) {
    const Mesh& m = *p.mesh;
    const std::size_t n = m.positions.size();
    p.clip.resize(n);
    p.outcode.resize(n);
    p.screen.resize(n);
    p.pos.resize(n);
    const bool smooth = m.has_normals() && smooth_shaded(p.material);
    if (smooth) p.nrm.resize(n);
    const bool gouraud = smooth && p.material.lighting == Lighting::gouraud;
    if (gouraud) p.lit.resize(n);
    if (gouraud) p.lit_shadowed.assign(f.shadowed.size(), std::vector<glm::vec3>(n));
    Material no_ambient = p.material;
    no_ambient.ambient = 0.0f;
    std::vector<ShadingLight> unshadowed;
    std::vector<std::vector<ShadingLight>> single;
    for (std::size_t k = 0; k < f.lights.size(); ++k)
      if (!f.lights[k].shadow) unshadowed.push_back(f.lights[k]);
    for (std::size_t k : f.shadowed) single.push_back({f.lights[k]});
    const std::size_t chunk = 65536, count = (n + chunk - 1) / chunk;
    parallel_for(count, threads, [&](std::size_t c) {
      for (std::size_t i = c * chunk, e = std::min(n, i + chunk); i < e; ++i) {
        p.clip[i] = glm::vec4(f.view_proj * vec4(m.positions[i], 1.0));
        // Each vertex is projected once here, not once per triangle using it.
        p.outcode[i] = std::uint8_t(outcode(p.clip[i], f.guard));
        p.screen[i] = p.outcode[i] ? ScreenVertex{0, 0, 0} : project_vertex(p.clip[i], f.width, f.height);
        p.pos[i] = glm::vec3(m.positions[i]);
        if (smooth) p.nrm[i] = glm::vec3(m.normals[i]);
        if (gouraud) {
          const glm::vec3 v = f.perspective ? glm::normalize(f.eye - p.pos[i]) : -f.forward;
          if (f.shadowed.empty()) {
            p.lit[i] = shade_point(p.material, f.lights, p.pos[i], p.nrm[i], v);
          } else {
            // Lights with shadows apart: the shade pass weighs them by their visibility per sample.
            p.lit[i] = shade_point(p.material, unshadowed, p.pos[i], p.nrm[i], v);
            for (std::size_t k = 0; k < f.shadowed.size(); ++k)
              p.lit_shadowed[k][i] = shade_point(no_ambient, single[k], p.pos[i], p.nrm[i], v);
          }
        }
      }
    });
  }
}

// Texels per side of a light's shadow map: about two per sample of the image's longer side,
// fewer per face for a cube map (six of them).
int shadow_map_size(const RenderOptions& opt, int width, int height) {
  if (opt.shadow_map_size > 0) return std::clamp(opt.shadow_map_size, 16, 16384);
  const int want = (2 * std::max(width, height) + 255) / 256 * 256;
  return std::clamp(want, 1024, 4096);
}

// The shadow pass: a depth map from each light that asks for shadows, drawn from the same
// triangles as the view (wireframes, which show no faces, cast nothing).
void shadow_pass(Frame& f, const RenderOptions& opt, unsigned threads) {
  if (opt.draw && *opt.draw != DrawMode::surface) return;
  if (std::none_of(f.lights.begin(), f.lights.end(), [](const ShadingLight& l) { return l.shadows; })) return;
  std::vector<const Mesh*> casters;
  std::vector<float> transmittance;  // per caster: the light it lets through, as POV-Ray's transmit
  bool any_see_through = false;
  Bounds bounds;
  for (const auto& p : f.objects) {
    if (!p.casts_shadows) continue;  // the axes: neither cast nor need the map to reach them
    bounds.add(p.mesh->bounds());
    if (p.material.draw == DrawMode::wireframe) continue;
    const float through = p.see_through ? 1.0f - p.material.color.a : 0.0f;
    if (through >= 1.0f) continue;  // wholly clear: casts nothing
    casters.push_back(p.mesh.get());
    transmittance.push_back(through);
    any_see_through |= p.see_through;
  }
  if (!any_see_through) transmittance.clear();
  if (casters.empty()) return;
  const int size = shadow_map_size(opt, f.width, f.height);
  for (std::size_t k = 0; k < f.lights.size(); ++k) {
    ShadingLight& l = f.lights[k];
    if (!l.shadows) continue;
    const bool cube = !l.directional && glm::length(bounds.center() - vec3(l.position)) <= 1.25 * bounds.radius();
    l.shadow = ShadowMap::build(l.directional, vec3(l.direction), vec3(l.position), casters, bounds,
                                cube ? std::min(size, 1024) : size, threads, transmittance);
    f.shadowed.push_back(k);
  }
}

// Clips, culls and sets up the triangles of one chunk of the primitive range, and sorts them
// into the bands they touch.
void setup_chunk(Frame& f, std::size_t c) {
  Chunk& chunk = f.chunks[c];
  const std::uint32_t begin = std::uint32_t(c * kChunkTriangles);
  const std::uint32_t end = std::min<std::uint32_t>(f.prim_count, begin + kChunkTriangles);
  chunk.opaque.tris.reserve(end - begin);
  auto obj = std::upper_bound(f.objects.begin(), f.objects.end(), begin,
                              [](std::uint32_t v, const PreparedObject& o) { return v < o.first_prim; }) - 1;
  for (std::uint32_t prim = begin; prim < end; ++prim) {
    while (prim >= obj->first_prim + obj->mesh->triangles.size()) ++obj;
    if (obj->material.draw == DrawMode::wireframe) continue;  // drawn as lines only
    auto& tris = obj->see_through ? chunk.see_through.tris : chunk.opaque.tris;
    const uvec3 t = obj->mesh->triangles[prim - obj->first_prim];
    const glm::vec4 &a = obj->clip[t.x], &b = obj->clip[t.y], &cc = obj->clip[t.z];
    const unsigned oa = obj->outcode[t.x], ob = obj->outcode[t.y], oc = obj->outcode[t.z];
    if (oa & ob & oc) continue;  // wholly outside one plane
    ScreenTriangle st;
    if (!(oa | ob | oc)) {
      if (setup_triangle(obj->screen[t.x], obj->screen[t.y], obj->screen[t.z], f.height, obj->cull, prim, st))
        tris.push_back(st);
      continue;
    }
    glm::vec4 poly[kMaxClipVertices];
    const int n = clip_triangle(a, b, cc, oa | ob | oc, f.guard, poly);
    for (int i = 1; i + 1 < n; ++i)
      if (setup_triangle(poly[0], poly[i], poly[i + 1], f.width, f.height, obj->cull, prim, st))
        tris.push_back(st);
  }
  // Sorted into bands, keeping submission order within each band.
  chunk.opaque.bin(f.bands, f.band_rows);
  chunk.see_through.bin(f.bands, f.band_rows);
}

// Projects the feature edges of wireframe objects into screen segments.
void line_stage(Frame& f) {
  for (const auto& o : f.objects) {
    if (o.material.draw != DrawMode::wireframe) continue;
    f.line_colors.push_back(glm::vec4(glm::vec3(o.material.color) * kLineDarkening, 1.0f));
    const auto tag = std::uint16_t(std::min<std::size_t>(f.line_colors.size(), 65535));
    const auto& tris = o.mesh->triangles;
    for (std::size_t t = 0; t < tris.size(); ++t)
      for (int k = 0; k < 3; ++k) {
        const std::uint32_t a = tris[t][k], b = tris[t][(k + 1) % 3];
        // An edge shared by two triangles is drawn twice; marking a mask is idempotent.
        if (!(o.edges[t] & (1u << k))) continue;
        ScreenSegment seg;
        if (setup_segment(o.clip[a], o.clip[b], f.width, f.height, tag, seg)) f.segments.push_back(seg);
      }
  }
}

}  // namespace

void set_shading(RenderOptions& options, const ShadingChoice& shading) {
  options.lighting = shading.lighting;
  options.draw = shading.draw;
}

Material drawn_material(const Object& object, const RenderOptions& options) {
  Material m = object.material;
  if (options.lighting) m.lighting = *options.lighting;
  if (options.draw) m.draw = *options.draw;
  return m;
}

std::shared_ptr<const Mesh> shading_mesh(const Object& object, const Material& drawn) {
  std::shared_ptr<const Mesh> mesh = object.mesh;
  // Texture coordinates only where an image is drawn on them: elsewhere the mesh is the one
  // surface it was before its texture seams split it (so its lines and normals are).
  const Texture* t = drawn.draw == DrawMode::surface ? drawn.texture.get() : nullptr;
  if (mesh->has_uvs() && !(t && !t->is_checker() && t->mapping == TextureMapping::uv))
    mesh = std::make_shared<const Mesh>(without_uvs(*mesh));
  if (smooth_shaded(drawn) && !mesh->has_normals()) return std::make_shared<const Mesh>(with_vertex_normals(*mesh, 30.0));
  return mesh;
}

RendererKind parse_renderer(std::string_view name, std::string_view what) {
  if (name == "raster") return RendererKind::raster;
  if (name == "raytrace") return RendererKind::raytrace;
  throw UsageError(std::string(what) + ": expected 'raster' or 'raytrace', got '" + std::string(name) + "'");
}

RenderResult render(const Scene& scene, const RenderOptions& options) {
  RenderResult result;
  render_into(scene, options, result);
  return result;
}

namespace {

// Everything up to the bands: the view, the vertices, triangle set-up and binning.
void prepare_frame(const Scene& scene, const RenderOptions& opt, unsigned threads, Camera& cam, Frame& f) {
  if (opt.width <= 0 || opt.height <= 0 || opt.aa <= 0)
    throw UsageError("image size and anti-aliasing must be positive");
  if (std::int64_t(opt.width) * opt.aa > (1 << 16) || std::int64_t(opt.height) * opt.aa > (1 << 16))
    throw UsageError("image too large: at most 65536 samples per side");
  const double aspect = double(opt.width) / opt.height;
  const Bounds bounds = scene.bounds(threads);
  const double axes = axes_length(scene, bounds, opt.axes);
  cam = resolve_camera(scene, bounds, view_with_axes(opt.view, axes), aspect);
  f.aa = opt.aa;
  f.width = opt.width * opt.aa;
  f.height = opt.height * opt.aa;
  // Keep fixed-point sample coordinates well inside 32 bits (see rasterizer.cpp).
  f.guard = float(std::max(1.0, double(1 << 18) / std::max(f.width, f.height)));
  f.band_rows = kBandPixelRows * opt.aa;
  f.bands = (f.height + f.band_rows - 1) / f.band_rows;
  f.view_proj = camera_matrix(cam, aspect);
  // Where the view is seen from: the eye, or a vanishing-point camera's centre of projection.
  const CameraCentre centre = camera_centre(cam, aspect);
  f.eye = glm::vec3(centre.eye);
  f.forward = glm::vec3(centre.forward);
  f.perspective = centre.finite;
  std::vector<Light> lights = resolve_lights(scene, cam);
  if (opt.shadows)
    for (auto& l : lights) l.shadows = *opt.shadows;
  f.lights = shading_lights(lights);
  f.background = opt.transparent ? glm::vec4(0)
                                 : glm::vec4(glm::vec3(opt.background) * opt.background.a, opt.background.a);
  if (axes > 0)
    for (auto& o : axes_objects(axes, cam, aspect, f.width, f.height, opt.aa, opt.axis_label))
      f.extra_objects.push_back(std::make_unique<Object>(std::move(o)));
  prepare_objects(scene, opt, f);
  shadow_pass(f, opt, threads);
  vertex_stage(f, threads);
  f.chunks.resize((f.prim_count + kChunkTriangles - 1) / kChunkTriangles);
  parallel_for(f.chunks.size(), threads, [&](std::size_t c) { setup_chunk(f, c); });
  line_stage(f);
}

// Makes im a width x rows image of `channels`, or empty when not wanted, reusing its memory.
void fit_image(Image& im, bool wanted, int width, int rows, int channels) {
  if (!wanted) im = Image();
  else if (im.width() != width || im.height() != rows || im.channels() != channels)
    im = Image::uninitialized(width, rows, channels);
}

// The output images of `rows` rows for opt, reusing their memory: the colour as floats or
// as sRGB bytes, and the AOVs asked for.
void fit_outputs(RenderResult& r, const RenderOptions& opt, int rows) {
  fit_image(r.color, !opt.srgb8, opt.width, rows, 4);
  if (opt.srgb8) r.srgb8.resize(std::size_t(opt.width) * rows * 4);
  else r.srgb8 = {};
  fit_image(r.depth, opt.want_depth, opt.width, rows, 1);
  fit_image(r.id, opt.want_id, opt.width, rows, 1);
  fit_image(r.normal, opt.want_normal, opt.width, rows, 3);
}

// Copies finished pixels to the output image with non-temporal stores where the CPU has
// them: the frame is written once and not read back, so it need not pass through the caches
// (which would first read every line of it from memory).
void stream_copy(void* dst, const void* src, std::size_t bytes) {
#if defined(__SSE2__)
  if ((reinterpret_cast<std::uintptr_t>(dst) & 15) == 0 && bytes % 16 == 0) {
    auto* d = static_cast<__m128i*>(dst);
    const auto* s = static_cast<const __m128i*>(src);
    for (std::size_t i = 0; i < bytes / 16; ++i) _mm_stream_si128(d + i, _mm_loadu_si128(s + i));
    return;
  }
#endif
  std::memcpy(dst, src, bytes);
}

// The ray tracer draws floats: with options.srgb8 its rows [0, rows) are encoded afterwards,
// in fixed pieces on the render's threads (each pixel's bytes are its own).
void encode_traced(RenderResult& r, const RenderOptions& opt, int rows, unsigned threads) {
  if (!opt.srgb8) return;
  r.srgb8.resize(std::size_t(opt.width) * rows * 4);
  parallel_ranges(std::size_t(opt.width) * rows, [&](std::size_t begin, std::size_t end) {
    premultiplied_to_srgb8(r.color.data() + 4 * begin, end - begin, r.srgb8.data() + 4 * begin);
  }, threads);
}

// Puts the see-through fragments [begin, end) of one sample row (sorted by column, nearest
// first) over the row's opaque colours, front to back with premultiplied alpha:
// C = L0 + (1 - a0) * (L1 + (1 - a1) * (... + opaque)). The AOVs become those of the nearest
// surface, see-through or not.
void composite_layers(const Frame& f, const VisKey* opaque_keys, int row, float* rgba, const RowAovs& aovs,
                      const Fragment* begin, const Fragment* end, std::uint32_t row_first_sample) {
  const RowSpan all{0, f.width - 1};
  thread_local std::vector<std::uint32_t> count;
  thread_local std::vector<VisKey> layer_keys;
  thread_local std::vector<float> layer_rgba;
  count.assign(f.width, 0);
  std::uint32_t layers = 0;
  for (const Fragment* g = begin; g != end; ++g) layers = std::max(layers, ++count[g->sample - row_first_sample]);
  const std::size_t w = std::size_t(f.width);
  layer_keys.assign(layers * w, kEmptyKey);
  layer_rgba.resize(layers * w * 4);
  std::fill(count.begin(), count.end(), 0u);
  for (const Fragment* g = begin; g != end; ++g) {
    const std::uint32_t col = g->sample - row_first_sample;
    layer_keys[count[col]++ * w + col] = g->key;
  }
  // Layer by layer, so each is lit as one vectorized batch like the opaque row.
  for (std::uint32_t k = 0; k < layers; ++k)
    shade_row(f, layer_keys.data() + k * w, row, all, layer_rgba.data() + k * w * 4, RowAovs{}, true);
  for (std::size_t col = 0; col < w; ++col) {
    if (!count[col]) continue;
    float sum[4] = {0, 0, 0, 0}, through = 1.0f;
    for (std::uint32_t k = 0; k < count[col]; ++k) {
      const float* l = layer_rgba.data() + (k * w + col) * 4;
      for (int c = 0; c < 4; ++c) sum[c] += through * l[c];
      through *= 1.0f - l[3];
    }
    float* out = rgba + 4 * col;
    for (int c = 0; c < 4; ++c) out[c] = sum[c] + through * out[c];
  }
  if (aovs.depth || aovs.id || aovs.normal) {
    // The nearest surface of each column: its first fragment where it has one.
    thread_local std::vector<VisKey> nearest;
    thread_local std::vector<float> unused;
    nearest.assign(opaque_keys, opaque_keys + w);
    for (std::size_t col = 0; col < w; ++col)
      if (count[col]) nearest[col] = layer_keys[col];
    unused.resize(w * 4);
    shade_row(f, nearest.data(), row, all, unused.data(), aovs);
  }
}

// A thread's visibility buffer, kept from band to band. Only the columns a band covered are
// reset after it, rather than the whole buffer before each band: most of a frame's samples
// are often background, written by no triangle.
class BandKeys {
 public:
  VisBand begin(int width, int y0, int y1) {
    const std::size_t n = std::size_t(y1 - y0) * width;
    if (!clean_) keys_.assign(std::max(n, keys_.size()), kEmptyKey);
    else if (keys_.size() < n) keys_.resize(n, kEmptyKey);
    clean_ = false;  // until end(): an exception in between leaves the buffer to be cleared
    covered_.assign(std::size_t(y1 - y0), kNoColumns);
    width_ = width;
    return {keys_.data(), width, y0, y1, covered_.data()};
  }
  void end() {
    for (std::size_t r = 0; r < covered_.size(); ++r)
      if (covered_[r].first <= covered_[r].last)
        std::fill(keys_.begin() + r * width_ + covered_[r].first, keys_.begin() + r * width_ + covered_[r].last + 1,
                  kEmptyKey);
    clean_ = true;
  }

 private:
  std::vector<VisKey> keys_;
  std::vector<RowSpan> covered_;
  std::size_t width_ = 0;
  bool clean_ = false;  // every key empty
};

// Band b: scanline Z-buffer, shading, resolve. Pixel row py goes to row py - first_row of
// out's images.
void render_band(const Frame& f, const RenderOptions& opt, std::size_t b, RenderResult& out, int first_row) {
  const int aa = opt.aa, centre = aa / 2;  // AOVs come from the sample nearest the pixel centre
  const float inv_samples = 1.0f / float(aa * aa);
  const int y0 = int(b) * f.band_rows, y1 = std::min(f.height, y0 + f.band_rows);
  // A band's visibility buffer is small enough to stay in cache while it is drawn and shaded.
  thread_local BandKeys band_keys;
  const VisBand band = band_keys.begin(f.width, y0, y1);
  std::uint32_t drawn = 0;
  for (const Chunk& chunk : f.chunks)
    chunk.opaque.for_band(int(b), [&](const ScreenTriangle& t) {
      if ((drawn++ & 16383) == 0) check_cancelled();
      rasterize(t, band);
    });
  // See-through samples nearer than the opaque surface, sample by sample nearest first.
  thread_local std::vector<Fragment> fragments;
  fragments.clear();
  if (f.any_see_through) {
    for (const Chunk& chunk : f.chunks)
      chunk.see_through.for_band(int(b), [&](const ScreenTriangle& t) {
        if ((drawn++ & 16383) == 0) check_cancelled();
        rasterize_fragments(t, band, fragments);
      });
    std::sort(fragments.begin(), fragments.end());
  }
  std::size_t next_fragment = 0;
  thread_local std::vector<std::uint16_t> lines;
  if (!f.segments.empty()) {
    lines.assign(std::size_t(y1 - y0) * f.width, 0);
    for (const auto& seg : f.segments) rasterize_segment(seg, 0.5f * aa, lines.data(), f.width, y0, y1);
  }
  thread_local std::vector<float> samples;  // aa rows of sample colours
  thread_local std::vector<float> pixels;   // one resolved row
  thread_local std::vector<float> depth, id;
  thread_local std::vector<glm::vec3> normal;
  samples.resize(std::size_t(aa) * f.width * 4);
  pixels.resize(std::size_t(opt.width) * 4);
  depth.resize(f.width);
  id.resize(f.width);
  normal.resize(f.width);
  for (int py = y0 / aa; py < y1 / aa; ++py) {
    check_cancelled();  // per pixel row: aa x aa samples each
    const int oy = py - first_row;
    for (int sy = 0; sy < aa; ++sy) {
      const int row = py * aa + sy;
      const bool aov_row = sy == centre;
      const RowAovs aovs{aov_row && opt.want_depth ? depth.data() : nullptr,
                         aov_row && opt.want_id ? id.data() : nullptr,
                         aov_row && opt.want_normal ? normal.data() : nullptr};
      float* row_rgba = samples.data() + std::size_t(sy) * f.width * 4;
      const VisKey* row_keys = band.keys + std::size_t(row - y0) * f.width;
      shade_row(f, row_keys, row, band.covered[row - y0], row_rgba, aovs);
      // This row's fragments.
      const std::size_t first_fragment = next_fragment;
      const auto row_end = std::uint32_t(row + 1 - y0) * std::uint32_t(f.width);
      while (next_fragment < fragments.size() && fragments[next_fragment].sample < row_end) ++next_fragment;
      if (next_fragment > first_fragment)
        composite_layers(f, row_keys, row, row_rgba, aovs, fragments.data() + first_fragment,
                         fragments.data() + next_fragment, std::uint32_t(row - y0) * std::uint32_t(f.width));
      if (!f.segments.empty()) {
        const std::uint16_t* mask = lines.data() + std::size_t(row - y0) * f.width;
        for (int col = 0; col < f.width; ++col)
          if (mask[col]) {
            const glm::vec4& c = f.line_colors[mask[col] - 1];
            for (int k = 0; k < 4; ++k) row_rgba[4 * col + k] = c[k];
          }
      }
    }
    if (aa > 1) {
      for (int px = 0; px < opt.width; ++px) {
        float sum[4] = {0, 0, 0, 0};
        for (int sy = 0; sy < aa; ++sy)
          for (int sx = 0; sx < aa; ++sx) {
            const float* s = samples.data() + (std::size_t(sy) * f.width + px * aa + sx) * 4;
            for (int k = 0; k < 4; ++k) sum[k] += s[k];
          }
        for (int k = 0; k < 4; ++k) pixels[4 * px + k] = sum[k] * inv_samples;
      }
    }
    // Without supersampling the samples are the pixels.
    const float* resolved = aa > 1 ? pixels.data() : samples.data();
    if (opt.srgb8) {
      thread_local std::vector<std::uint8_t> bytes;
      bytes.resize(std::size_t(opt.width) * 4);
      premultiplied_to_srgb8(resolved, std::size_t(opt.width), bytes.data());
      stream_copy(out.srgb8.data() + std::size_t(oy) * opt.width * 4, bytes.data(), bytes.size());
    } else {
      stream_copy(out.color.pixel(0, oy), resolved, std::size_t(opt.width) * 4 * sizeof(float));
    }
    if (opt.want_depth || opt.want_id || opt.want_normal)
      for (int px = 0; px < opt.width; ++px) {
        const int c = px * aa + centre;
        if (opt.want_depth) out.depth.at(px, oy, 0) = depth[c];
        if (opt.want_id) out.id.at(px, oy, 0) = id[c];
        if (opt.want_normal)
          for (int k = 0; k < 3; ++k) out.normal.at(px, oy, k) = normal[c][k];
      }
  }
  band_keys.end();
}

}  // namespace

void render_into(const Scene& scene, const RenderOptions& opt, RenderResult& result) {
  if (opt.scanline) {
    fit_outputs(result, opt, opt.height);
    render_rows(scene, opt, [&](int first_row, int rows, const RenderResult& block) {
      result.camera = block.camera;
      auto copy = [&](Image& dst, const Image& src) {
        if (dst.empty()) return;
        const std::size_t row_floats = std::size_t(dst.width()) * dst.channels();
        std::copy_n(src.data(), row_floats * rows, dst.data() + row_floats * first_row);
      };
      copy(result.color, block.color);
      copy(result.depth, block.depth);
      copy(result.id, block.id);
      copy(result.normal, block.normal);
      const std::size_t row_bytes = std::size_t(opt.width) * 4;
      if (opt.srgb8) std::copy_n(block.srgb8.data(), row_bytes * rows, result.srgb8.data() + row_bytes * first_row);
    });
    return;
  }
  const unsigned threads = resolve_threads(opt.threads);
  if (opt.renderer == RendererKind::raytrace) {
    std::vector<std::unique_ptr<Object>> extra;
    const auto tracer = prepare_ray_tracer(scene, opt, threads, result.camera, extra);
    fit_outputs(result, opt, opt.height);
    fit_image(result.color, true, opt.width, opt.height, 4);
    Progress progress(opt.progress, std::size_t((opt.height + kRayBandRows - 1) / kRayBandRows), "render", "bands");
    trace_bands(*tracer, opt, 0, opt.height, result, threads, &progress);
    encode_traced(result, opt, opt.height, threads);
    if (opt.srgb8) result.color = Image();
    return;
  }
  Frame f;
  prepare_frame(scene, opt, threads, result.camera, f);
  fit_outputs(result, opt, opt.height);
  Progress progress(opt.progress, std::size_t(f.bands), "render", "bands");
  parallel_for(std::size_t(f.bands), threads, [&](std::size_t b) {
    render_band(f, opt, b, result, 0);
    progress.step();
#if defined(__SSE2__)
    _mm_sfence();  // non-temporal stores are visible before the band counts as done
#endif
  });
}

void render_rows(const Scene& scene, const RenderOptions& opt, const RowSink& sink) {
  const unsigned threads = resolve_threads(opt.threads);
  if (opt.renderer == RendererKind::raytrace) {
    // Blocks of rows as the rasterizer's windows: memory bounded by the block, not the frame.
    std::vector<std::unique_ptr<Object>> extra;
    RenderResult block;
    const auto tracer = prepare_ray_tracer(scene, opt, threads, block.camera, extra);
    const int rows = int(2 * threads) * kBandPixelRows;
    fit_outputs(block, opt, rows);
    fit_image(block.color, true, opt.width, rows, 4);
    Progress progress(opt.progress, std::size_t((opt.height + rows - 1) / rows), "render", "blocks");
    for (int first = 0; first < opt.height; first += rows) {
      const int n = std::min(rows, opt.height - first);
      trace_bands(*tracer, opt, first, n, block, threads, nullptr);
      encode_traced(block, opt, n, threads);
      progress.step();
      sink(first, n, block);
    }
    return;
  }
  Frame f;
  RenderResult block;
  prepare_frame(scene, opt, threads, block.camera, f);
  // A window of two bands per thread at a time, emitted top to bottom.
  const int window = int(2 * threads);
  const int band_pixels = kBandPixelRows;
  fit_outputs(block, opt, window * band_pixels);
  Progress progress(opt.progress, std::size_t(f.bands), "render", "bands");
  for (int first = 0; first < f.bands; first += window) {
    const int last = std::min(f.bands, first + window);
    const int first_row = first * band_pixels;
    parallel_for(std::size_t(last - first), threads, [&](std::size_t i) {
      render_band(f, opt, first + i, block, first_row);
      progress.step();
#if defined(__SSE2__)
      _mm_sfence();
#endif
    });
    sink(first_row, std::min(opt.height, last * band_pixels) - first_row, block);
  }
}

}  // namespace r3d
