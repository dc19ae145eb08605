// The render passes: vertices -> clip -> triangle setup and binning into bands -> per band:
// scanline Z-buffer into a visibility buffer, one shading evaluation per visible sample,
// box-filter resolve. Bands are independent, so they run in parallel and the bytes never
// depend on the thread count.
#include "r3d/render/renderer.h"

#include "r3d/core/thread_pool.h"
#include "r3d/geometry/edges.h"
#include "r3d/raster/clip.h"
#include "r3d/raster/lines.h"
#include "r3d/shading/lighting.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace r3d {
namespace {

constexpr std::size_t kChunkTriangles = 16384;
constexpr int kBandPixelRows = 16;

struct PreparedObject {
  const Object* object = nullptr;
  std::shared_ptr<const Mesh> mesh;  // with vertex normals when the shading needs them
  Material material;
  CullMode cull = CullMode::back;
  std::uint32_t first_prim = 0;
  std::vector<glm::vec4> clip;   // per vertex, clip space
  std::vector<glm::vec3> pos;    // per vertex, world space
  std::vector<glm::vec3> nrm;    // per vertex, world space (phong, gouraud)
  std::vector<glm::vec3> lit;    // per vertex colour (gouraud)
  std::vector<std::uint8_t> edges;  // per triangle feature-edge bits (hidden-line, wireframe)
};

struct Chunk {
  std::vector<ScreenTriangle> tris;
  std::vector<std::uint32_t> band_start;  // band b's indices: order[band_start[b] .. band_start[b+1])
  std::vector<std::uint32_t> order;
};

struct Frame {
  int width = 0, height = 0;  // samples
  int aa = 1;
  float guard = 1;
  int band_rows = 0;  // sample rows per band
  int bands = 0;
  mat4 view_proj{1.0};
  glm::vec3 eye{0}, forward{0, 0, -1};
  bool perspective = true;
  std::vector<ShadingLight> lights;
  std::vector<PreparedObject> objects;
  std::vector<Chunk> chunks;
  std::uint32_t prim_count = 0;
  // Wireframe edges, drawn over everything; tag = index into line_colors + 1.
  std::vector<ScreenSegment> segments;
  std::vector<glm::vec4> line_colors;  // premultiplied
};

constexpr float kLineDarkening = 0.15f;  // lines are the material colour, darkened

void prepare_objects(const Scene& scene, const RenderOptions& opt, Frame& f) {
  std::uint32_t prim = 0;
  for (const auto& obj : scene.objects) {
    if (!obj.mesh || obj.mesh->triangles.empty()) continue;
    PreparedObject p;
    p.object = &obj;
    p.material = obj.material;
    if (opt.shading) p.material.shading = *opt.shading;
    p.cull = obj.two_sided ? CullMode::none : CullMode::back;
    const Shading s = p.material.shading;
    p.mesh = shading_mesh(obj, s);
    if (s == Shading::hidden_line || s == Shading::wireframe) p.edges = feature_edges(*p.mesh, 1.0);
    p.first_prim = prim;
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
    p.pos.resize(n);
    const bool smooth = m.has_normals() && (p.material.shading == Shading::phong ||
                                            p.material.shading == Shading::gouraud);
    if (smooth) p.nrm.resize(n);
    const bool gouraud = smooth && p.material.shading == Shading::gouraud;
    if (gouraud) p.lit.resize(n);
    const std::size_t chunk = 65536, count = (n + chunk - 1) / chunk;
    parallel_for(count, threads, [&](std::size_t c) {
      for (std::size_t i = c * chunk, e = std::min(n, i + chunk); i < e; ++i) {
        p.clip[i] = glm::vec4(f.view_proj * vec4(m.positions[i], 1.0));
        p.pos[i] = glm::vec3(m.positions[i]);
        if (smooth) p.nrm[i] = glm::vec3(m.normals[i]);
        if (gouraud) {
          const glm::vec3 v = f.perspective ? glm::normalize(f.eye - p.pos[i]) : -f.forward;
          p.lit[i] = shade_point(p.material, f.lights, p.pos[i], p.nrm[i], v);
        }
      }
    });
  }
}

// Clips, culls and sets up the triangles of one chunk of the primitive range, and sorts them
// into the bands they touch.
void setup_chunk(Frame& f, std::size_t c) {
  Chunk& chunk = f.chunks[c];
  const std::uint32_t begin = std::uint32_t(c * kChunkTriangles);
  const std::uint32_t end = std::min<std::uint32_t>(f.prim_count, begin + kChunkTriangles);
  chunk.tris.reserve(end - begin);
  auto obj = std::upper_bound(f.objects.begin(), f.objects.end(), begin,
                              [](std::uint32_t v, const PreparedObject& o) { return v < o.first_prim; }) - 1;
  for (std::uint32_t prim = begin; prim < end; ++prim) {
    while (prim >= obj->first_prim + obj->mesh->triangles.size()) ++obj;
    if (obj->material.shading == Shading::wireframe) continue;  // drawn as lines only
    const uvec3 t = obj->mesh->triangles[prim - obj->first_prim];
    const glm::vec4 &a = obj->clip[t.x], &b = obj->clip[t.y], &cc = obj->clip[t.z];
    const unsigned oa = outcode(a, f.guard), ob = outcode(b, f.guard), oc = outcode(cc, f.guard);
    if (oa & ob & oc) continue;  // wholly outside one plane
    ScreenTriangle st;
    if (!(oa | ob | oc)) {
      if (setup_triangle(a, b, cc, f.width, f.height, obj->cull, prim, st)) chunk.tris.push_back(st);
      continue;
    }
    glm::vec4 poly[kMaxClipVertices];
    const int n = clip_triangle(a, b, cc, oa | ob | oc, f.guard, poly);
    for (int i = 1; i + 1 < n; ++i)
      if (setup_triangle(poly[0], poly[i], poly[i + 1], f.width, f.height, obj->cull, prim, st))
        chunk.tris.push_back(st);
  }
  // Counting sort into bands, keeping submission order within each band.
  chunk.band_start.assign(f.bands + 1, 0);
  for (const auto& st : chunk.tris)
    for (int b = st.row_min / f.band_rows; b <= st.row_max / f.band_rows; ++b) ++chunk.band_start[b + 1];
  for (int b = 0; b < f.bands; ++b) chunk.band_start[b + 1] += chunk.band_start[b];
  chunk.order.resize(chunk.band_start[f.bands]);
  std::vector<std::uint32_t> fill(chunk.band_start.begin(), chunk.band_start.end() - 1);
  for (std::uint32_t i = 0; i < chunk.tris.size(); ++i) {
    const auto& st = chunk.tris[i];
    for (int b = st.row_min / f.band_rows; b <= st.row_max / f.band_rows; ++b) chunk.order[fill[b]++] = i;
  }
}

// Perspective-correct barycentrics of the sample at NDC (sx, sy) in the triangle with clip
// vertices a, b, c: with homogeneous 2D points (x, y, w), the edge determinants against the
// sample are proportional to the true barycentrics, even for triangles crossing the eye plane.
glm::vec3 barycentrics(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, float sx, float sy) {
  const glm::vec3 p(sx, sy, 1.0f);
  const glm::vec3 va(a.x, a.y, a.w), vb(b.x, b.y, b.w), vc(c.x, c.y, c.w);
  const glm::vec3 e(glm::dot(p, glm::cross(vb, vc)), glm::dot(p, glm::cross(vc, va)),
                    glm::dot(p, glm::cross(va, vb)));
  const float sum = e.x + e.y + e.z;
  return sum != 0.0f ? e / sum : glm::vec3(1.0f / 3);
}

// Distance in samples from sample (px, py) to the nearest feature edge of the triangle, from
// the triangle's edge lines in homogeneous sample coordinates (exact under perspective).
float edge_distance(const glm::vec4 v[3], std::uint8_t edge_bits, float px, float py, int w, int h) {
  glm::vec3 s[3];
  for (int i = 0; i < 3; ++i)
    s[i] = {(v[i].x * 0.5f + 0.5f * v[i].w) * w, (0.5f * v[i].w - 0.5f * v[i].y) * h, v[i].w};
  float best = std::numeric_limits<float>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (!(edge_bits & (1u << i))) continue;
    const glm::vec3 line = glm::cross(s[i], s[(i + 1) % 3]);
    const float len = std::hypot(line.x, line.y);
    if (len > 0) best = std::min(best, std::abs(line.x * px + line.y * py + line.z) / len);
  }
  return best;
}

struct SampleOut {
  glm::vec4 color;  // premultiplied
  float depth;
  float id;
  glm::vec3 normal;
};

// The background as a premultiplied sample.
glm::vec4 background_color(const RenderOptions& opt) {
  if (opt.transparent) return glm::vec4(0);
  return glm::vec4(glm::vec3(opt.background) * opt.background.a, opt.background.a);
}

// Shades the visible surface of one covered sample (key != kEmptyKey).
SampleOut shade_sample(const Frame& f, const glm::vec4& bg, VisKey key, int col, int row) {
  const std::uint32_t prim = key_prim(key);
  auto it = f.objects.begin();
  if (f.objects.size() > 1)
    it = std::upper_bound(f.objects.begin(), f.objects.end(), prim,
                          [](std::uint32_t v, const PreparedObject& o) { return v < o.first_prim; }) - 1;
  const PreparedObject& o = *it;
  const uvec3 t = o.mesh->triangles[prim - o.first_prim];
  const glm::vec4 clip[3] = {o.clip[t.x], o.clip[t.y], o.clip[t.z]};
  const float px = col + 0.5f, py = row + 0.5f;
  const float sx = px / f.width * 2.0f - 1.0f, sy = 1.0f - py / f.height * 2.0f;
  const glm::vec3 b = barycentrics(clip[0], clip[1], clip[2], sx, sy);
  const glm::vec3 p = b.x * o.pos[t.x] + b.y * o.pos[t.y] + b.z * o.pos[t.z];
  const glm::vec3 v = f.perspective ? glm::normalize(f.eye - p) : -f.forward;
  const glm::vec3 face = glm::cross(o.pos[t.y] - o.pos[t.x], o.pos[t.z] - o.pos[t.x]);
  // Seen from behind (a two-sided surface): light the side that faces the viewer.
  const float side = glm::dot(face, v) < 0 ? -1.0f : 1.0f;
  const Material& m = o.material;
  glm::vec3 n, rgb;
  auto face_normal = [&] {
    const float len = glm::length(face);
    return len > 0 ? side * face / len : -f.forward;
  };
  auto smooth_normal = [&] {
    const glm::vec3 s = b.x * o.nrm[t.x] + b.y * o.nrm[t.y] + b.z * o.nrm[t.z];
    const float len = glm::length(s);
    return len > 0 ? side * s / len : face_normal();
  };
  switch (m.shading) {
    case Shading::gouraud:
      if (!o.lit.empty()) {
        rgb = b.x * o.lit[t.x] + b.y * o.lit[t.y] + b.z * o.lit[t.z];
        n = smooth_normal();
        break;
      }
      [[fallthrough]];
    case Shading::phong:
      n = o.nrm.empty() ? face_normal() : smooth_normal();
      rgb = shade_point(m, f.lights, p, n, v);
      break;
    case Shading::hidden_line:
    case Shading::wireframe: {  // (wireframe objects never reach here; see line_stage)
      n = face_normal();
      const float d = edge_distance(clip, o.edges[prim - o.first_prim], px, py, f.width, f.height);
      // Lines one output pixel wide, in the material's colour darkened, on the background.
      if (d > 0.5f * f.aa) return {bg, glm::dot(p - f.eye, f.forward), float(it - f.objects.begin() + 1), n};
      rgb = glm::vec3(m.color) * kLineDarkening;
      break;
    }
    default:
      n = face_normal();
      rgb = shade_point(m, f.lights, p, n, v);
  }
  const float a = m.color.a;
  return {glm::vec4(rgb * a, a) + bg * (1.0f - a), glm::dot(p - f.eye, f.forward),
          float(it - f.objects.begin() + 1), n};
}

// Projects the feature edges of wireframe objects into screen segments.
void line_stage(Frame& f) {
  for (const auto& o : f.objects) {
    if (o.material.shading != Shading::wireframe) continue;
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

std::shared_ptr<const Mesh> shading_mesh(const Object& object, Shading shading) {
  const bool smooth = shading == Shading::phong || shading == Shading::gouraud;
  if (smooth && !object.mesh->has_normals())
    return std::make_shared<const Mesh>(with_vertex_normals(*object.mesh, 30.0));
  return object.mesh;
}

RenderResult render(const Scene& scene, const RenderOptions& opt) {
  if (opt.width <= 0 || opt.height <= 0 || opt.aa <= 0)
    throw UsageError("image size and anti-aliasing must be positive");
  if (std::int64_t(opt.width) * opt.aa > (1 << 16) || std::int64_t(opt.height) * opt.aa > (1 << 16))
    throw UsageError("image too large: at most 65536 samples per side");
  const unsigned threads = resolve_threads(opt.threads);
  RenderResult result;
  const double aspect = double(opt.width) / opt.height;
  result.camera = resolve_camera(scene, opt.view, aspect);
  const Camera& cam = result.camera;

  Frame f;
  f.aa = opt.aa;
  f.width = opt.width * opt.aa;
  f.height = opt.height * opt.aa;
  // Keep fixed-point sample coordinates well inside 32 bits (see rasterizer.cpp).
  f.guard = float(std::max(1.0, double(1 << 18) / std::max(f.width, f.height)));
  f.band_rows = kBandPixelRows * opt.aa;
  f.bands = (f.height + f.band_rows - 1) / f.band_rows;
  f.view_proj = projection_matrix(cam, aspect, cam.near_plane, cam.far_plane) * view_matrix(cam);
  f.eye = glm::vec3(cam.eye);
  f.forward = glm::vec3(glm::normalize(cam.center - cam.eye));
  f.perspective = cam.projection == Projection::perspective;
  f.lights = shading_lights(resolve_lights(scene, cam));
  prepare_objects(scene, opt, f);
  vertex_stage(f, threads);
  f.chunks.resize((f.prim_count + kChunkTriangles - 1) / kChunkTriangles);
  parallel_for(f.chunks.size(), threads, [&](std::size_t c) { setup_chunk(f, c); });
  line_stage(f);

  result.color = Image(opt.width, opt.height, 4);
  if (opt.want_depth) result.depth = Image(opt.width, opt.height, 1);
  if (opt.want_id) result.id = Image(opt.width, opt.height, 1);
  if (opt.want_normal) result.normal = Image(opt.width, opt.height, 3);
  // The whole-frame visibility buffer, unless bands are rendered one at a time.
  std::unique_ptr<VisKey[]> frame_keys;  // left uninitialised: each band clears its own rows
  if (!opt.scanline) frame_keys.reset(new VisKey[std::size_t(f.width) * f.height]);
  const glm::vec4 bg = background_color(opt);
  const SampleOut empty{bg, std::numeric_limits<float>::infinity(), 0.0f, glm::vec3(0)};

  const int centre = opt.aa / 2;  // the sample nearest the pixel centre, for AOVs
  const float inv_samples = 1.0f / float(opt.aa * opt.aa);
  parallel_for(std::size_t(f.bands), threads, [&](std::size_t b) {
    const int y0 = int(b) * f.band_rows, y1 = std::min(f.height, y0 + f.band_rows);
    std::vector<VisKey> local;
    VisKey* keys;
    if (opt.scanline) {
      local.resize(std::size_t(y1 - y0) * f.width);
      keys = local.data();
    } else {
      keys = frame_keys.get() + std::size_t(y0) * f.width;
    }
    std::fill(keys, keys + std::size_t(y1 - y0) * f.width, kEmptyKey);
    const VisBand band{keys, f.width, y0, y1};
    for (const Chunk& chunk : f.chunks)
      for (std::uint32_t i = chunk.band_start[b]; i < chunk.band_start[b + 1]; ++i)
        rasterize(chunk.tris[chunk.order[i]], band);
    std::vector<std::uint16_t> lines;
    if (!f.segments.empty()) {
      lines.assign(std::size_t(y1 - y0) * f.width, 0);
      for (const auto& seg : f.segments)
        rasterize_segment(seg, 0.5f * opt.aa, lines.data(), f.width, y0, y1);
    }
    // Shade and resolve the band's pixel rows.
    for (int py = y0 / opt.aa; py < y1 / opt.aa; ++py) {
      for (int px = 0; px < opt.width; ++px) {
        glm::vec4 sum(0);
        for (int sy = 0; sy < opt.aa; ++sy) {
          for (int sx = 0; sx < opt.aa; ++sx) {
            const int row = py * opt.aa + sy, col = px * opt.aa + sx;
            const std::size_t i = std::size_t(row - y0) * f.width + col;
            const VisKey key = keys[i];
            SampleOut s = key == kEmptyKey ? empty : shade_sample(f, bg, key, col, row);
            if (!lines.empty() && lines[i]) s.color = f.line_colors[lines[i] - 1];
            sum += s.color;
            if (sx == centre && sy == centre) {
              if (opt.want_depth) result.depth.at(px, py, 0) = s.depth;
              if (opt.want_id) result.id.at(px, py, 0) = s.id;
              if (opt.want_normal)
                for (int k = 0; k < 3; ++k) result.normal.at(px, py, k) = s.normal[k];
            }
          }
        }
        float* out = result.color.pixel(px, py);
        for (int k = 0; k < 4; ++k) out[k] = sum[k] * inv_samples;
      }
    }
  });
  return result;
}

}  // namespace r3d
