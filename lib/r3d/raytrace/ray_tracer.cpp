// The ray tracer's passes: camera rays through the rasterizer's sample positions, the nearest
// hit from Embree's BVH, the hit lit by the rasterizer's lighting with each light weighted by
// its visibility, then reflected and transmitted rays, recursively, as POV-Ray combines them
// (docs/pipeline.md, "Ray tracing"): so an exported scene renders alike in POV-Ray.
#include "r3d/raytrace/ray_tracer.h"

#include "r3d/core/error.h"
#include "r3d/core/simd_clones.h"
#include "r3d/core/thread_pool.h"
#include "r3d/raytrace/embree_api.h"
#include "r3d/raytrace/ray_sampling.h"
#include "r3d/raytrace/shadow_cull.h"
#include "r3d/shading/texture_mapping.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace r3d {

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();

// A mesh in Embree's layout: float positions (padded) and the mesh's own triangles (three
// uint32 each, Embree's index layout, so shared rather than copied).
struct MeshData {
  std::vector<float> pos;
  std::vector<float> nrm;  // the vertex normals in float, when smooth shaded (else empty)
  const uvec3* tri = nullptr;
  glm::vec3 position(std::uint32_t i) const { return {pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]}; }
  glm::vec3 normal(std::uint32_t i) const { return {nrm[3 * i], nrm[3 * i + 1], nrm[3 * i + 2]}; }
};
static_assert(sizeof(uvec3) == 3 * sizeof(std::uint32_t), "Embree reads the triangles in place");

// Vertices converted per chunk, in parallel (a 1M-triangle mesh has 500k).
constexpr std::size_t kConvertChunk = 65536;

embree::BuildQuality build_quality(BvhBuild b) {
  return b == BvhBuild::thorough ? embree::BuildQuality::medium : embree::BuildQuality::low;
}

// Where the shaded point is seen from: the eye for camera rays (as the rasterizer, per point),
// else the origin of the ray that found it.
struct Viewer {
  bool at_point = true;
  glm::vec3 point{0};
  glm::vec3 to_viewer{0, 0, 1};  // unit, when not at a point (parallel views)
  glm::vec3 view(const glm::vec3& p) const { return at_point ? glm::normalize(point - p) : to_viewer; }
};

// A ray differential in finite-difference form (Igehy's, as PBRT keeps it): the rays of the
// neighbouring samples, one to the right and one below, carried along the path as if each met
// the same surfaces' planes. Only textures read them (their filter's footprint).
struct OffsetRay {
  glm::vec3 org{0}, dir{0};
};

struct TraceRay {
  glm::vec3 org, dir;  // dir unit
  float tnear = 0, tfar = kInf;
  bool has_offsets = false;
  OffsetRay dx, dy;
  TraceRay(const glm::vec3& o, const glm::vec3& d, float near = 0, float far = kInf)
      : org(o), dir(d), tnear(near), tfar(far) {}
  TraceRay() = default;
};

// The hit's surface: what shading needs.
struct Surface {
  std::uint32_t object = 0;
  uvec3 tri{0};
  glm::vec3 bary{0};
  glm::vec3 p{0};
  glm::vec3 outward{0};  // unit geometric normal as the triangle is wound (outside of a closed mesh)
  glm::vec3 face{0};     // unit geometric normal facing the ray's origin
  glm::vec3 n{0};        // unit shading normal facing the ray's origin
  float t = 0;
  // Where the ray's offset rays meet the triangle's plane (with offsets only): points and
  // barycentrics (outside the triangle, possibly).
  bool has_offsets = false;
  glm::vec3 px{0}, py{0}, bx{0}, by{0};
};

}  // namespace

struct RayTracer::Impl {
  TraceSetup s;
  const embree::Api* api = nullptr;
  void* scene = nullptr;
  std::vector<MeshData> meshes;
  std::vector<PlacedTexture> textures;  // per object; texture null: untextured
  bool any_textured = false;            // camera rays carry offsets (ray differentials)
  // Some object is see-through (alpha < 1) or casts no shadows: shadow rays go surface by surface.
  bool see_through = false;
  float eps = 1e-5f;         // world units: secondary rays start this far off the surface
  // Area lights' shadow rays culled by the objects' boxes (shadow_cull.h): in opaque scenes
  // of few objects, where testing every box costs less than the rays it spares.
  bool cull = false;
  std::vector<detail::CullBox> cull_boxes;
  float ao_distance = 1;
  mat4 clip_to_world{1.0};

  embree::RayHit intersect(const TraceRay& r) const {
    embree::RayHit q = embree::make_query(query(r));
    api->intersect(scene, &q, 1);
    return q;
  }

  bool occluded(const TraceRay& r) const {
    embree::Ray q = query(r);
    api->occluded(scene, &q, 1);
    return embree::blocked(q);
  }

  static embree::Ray query(const TraceRay& r) {
    return embree::make_ray(r.org.x, r.org.y, r.org.z, r.dir.x, r.dir.y, r.dir.z, r.tnear, r.tfar);
  }
  // A light whose shadow at a point is one ray (a point or directional light, shadowed): the
  // camera hits' shadow rays are then traced together (in a see-through scene, their first
  // crossings).
  bool one_shadow_ray(const TraceLight& l) const {
    return l.light.shadows &&
           (l.light.directional || l.samples <= 1 || (l.axis1 == glm::vec3(0) && l.axis2 == glm::vec3(0)));
  }

  Surface surface(const TraceRay& r, const embree::RayHit& h) const {
    Surface sf;
    surface_into(r, h, sf);
    return sf;
  }
  // Sets every field of sf that shading reads (sf reused: no copy of a whole Surface).
  void surface_into(const TraceRay& r, const embree::RayHit& h, Surface& sf) const;
  glm::vec3 shading_normal(const Surface& sf, const glm::vec3& bary, float side) const;
  void meet_offsets(const TraceRay& r, Surface& sf) const;
  glm::vec3 surface_color(const Surface& sf) const;
  void offsets_reflected(const TraceRay& r, const Surface& sf, TraceRay& out) const;
  void offsets_through(const TraceRay& r, const Surface& sf, float eta, TraceRay& out) const;
  // `first`: the ray's nearest hit when already found.
  float transmittance(TraceRay r, const embree::RayHit* first = nullptr) const;
  bool shadow_ray(const TraceLight& l, const Surface& sf, TraceRay& out) const;
  bool grid_open(const TraceLight& l, const Surface& sf) const;
  float light_visibility(const TraceLight& l, const Surface& sf) const;
  void occluded_grid(const TraceLight& l, const Surface& sf, int n, float* grid) const;
  float ambient_visibility(const Surface& sf, std::uint32_t sx, std::uint32_t sy) const;
  template <class AddLight>
  void light_terms(const Surface& sf, const Material& m, const glm::vec3& c, const Viewer& viewer, bool ao,
                   std::uint32_t sx, std::uint32_t sy, glm::vec3& out, AddLight&& add) const;
  glm::vec3 shade(const Surface& sf, const Material& m, const glm::vec3& c, const Viewer& viewer, bool ao,
                  std::uint32_t sx, std::uint32_t sy) const;
  // `known`: r's nearest hit when already found (rays traced in batches).
  glm::vec4 trace(const TraceRay& r, const Viewer& viewer, int depth, float weight, std::uint32_t sx,
                  std::uint32_t sy, const embree::RayHit* known = nullptr) const;
  // The rays a hit spawns (transmitted and reflected), with their weights, before tracing.
  struct Spawned {
    float reflect = 0, transmit = 0;
    bool trace_through = false, trace_mirror = false;
    bool straight = false;  // the transmitted ray goes on unbent: seen from the same viewer
    TraceRay through, mirror;
  };
  // Sets sp's weights and flags, and the rays that are traced (sp reused: no copy).
  void spawn(const TraceRay& r, const Surface& sf, const Material& m, int depth, float weight, Spawned& sp) const;
  // The hit's colour from its own and what its rays found (`behind` unused unless traced).
  static glm::vec4 combine(const glm::vec3& own, const Spawned& sp, const glm::vec4& behind, const glm::vec4& seen);
  // What follows a hit lit `own`: the rays it reflects and transmits, traced.
  glm::vec4 onward(const TraceRay& r, const Surface& sf, const Material& m, const glm::vec3& own,
                   const Viewer& viewer, int depth, float weight, std::uint32_t sx, std::uint32_t sy) const;
  struct CameraChunk;
  void camera_samples(CameraChunk& c) const;
};

void RayTracer::Impl::surface_into(const TraceRay& r, const embree::RayHit& h, Surface& sf) const {
  sf.object = h.mesh;
  sf.t = h.ray.tfar;
  const MeshData& md = meshes[h.mesh];
  sf.tri = md.tri[h.triangle];
  sf.bary = glm::vec3(1.0f - h.u - h.v, h.u, h.v);
  const glm::vec3 p0 = md.position(sf.tri.x), p1 = md.position(sf.tri.y), p2 = md.position(sf.tri.z);
  // Interpolated as the rasterizer interpolates, not org + t * dir.
  sf.p = sf.bary.x * p0 + sf.bary.y * p1 + sf.bary.z * p2;
  const glm::vec3 nn = glm::cross(p1 - p0, p2 - p0);
  const float len = glm::length(nn);
  sf.outward = len > 0 ? nn / len : -r.dir;
  const float side = glm::dot(sf.outward, r.dir) > 0 ? -1.0f : 1.0f;
  sf.face = side * sf.outward;
  sf.n = shading_normal(sf, sf.bary, side);
  sf.has_offsets = false;
  if (r.has_offsets) meet_offsets(r, sf);
}

// The unit shading normal at barycentrics `bary` of the hit's triangle, turned by `side`
// (the face normal where the mesh's normals are not drawn).
glm::vec3 RayTracer::Impl::shading_normal(const Surface& sf, const glm::vec3& bary, float side) const {
  const MeshData& md = meshes[sf.object];
  if (!md.nrm.empty()) {
    const glm::vec3 sn = bary.x * md.normal(sf.tri.x) + bary.y * md.normal(sf.tri.y) + bary.z * md.normal(sf.tri.z);
    const float sl = glm::length(sn);
    if (sl > 0) return side * sn / sl;
  }
  return sf.face;
}

// The offset rays' points on the hit triangle's plane and their barycentrics there. An offset
// ray (nearly) parallel to the plane leaves the footprint without offsets (a point look-up).
void RayTracer::Impl::meet_offsets(const TraceRay& r, Surface& sf) const {
  const MeshData& md = meshes[sf.object];
  const glm::vec3 p0 = md.position(sf.tri.x), e1 = md.position(sf.tri.y) - p0, e2 = md.position(sf.tri.z) - p0;
  const glm::vec3 nn = glm::cross(e1, e2);
  const float nn2 = glm::dot(nn, nn);
  if (!(nn2 > 0)) return;
  auto meet = [&](const OffsetRay& o, glm::vec3& p, glm::vec3& b) {
    const float along = glm::dot(o.dir, nn);
    if (std::abs(along) <= 1e-6f * std::sqrt(nn2) * glm::length(o.dir)) return false;
    p = o.org + (glm::dot(p0 - o.org, nn) / along) * o.dir;
    const glm::vec3 q = p - p0;
    const float b1 = glm::dot(glm::cross(q, e2), nn) / nn2, b2 = glm::dot(glm::cross(e1, q), nn) / nn2;
    b = glm::vec3(1.0f - b1 - b2, b1, b2);
    return std::isfinite(p.x + p.y + p.z);
  };
  sf.has_offsets = meet(r.dx, sf.px, sf.bx) && meet(r.dy, sf.py, sf.by);
}

// The hit's surface colour C before see-through weighting: its texture's at the point, over
// the footprint between the offset rays' points, or the material's colour.
glm::vec3 RayTracer::Impl::surface_color(const Surface& sf) const {
  const PlacedTexture& t = textures[sf.object];
  const Material& m = s.objects[sf.object].material;
  if (!t.texture) return glm::vec3(m.color) * m.color.a;
  const MeshData& md = meshes[sf.object];
  const glm::vec3 corner[3] = {md.position(sf.tri.x), md.position(sf.tri.y), md.position(sf.tri.z)};
  const glm::vec3 at = t.place(corner, sf.tri, sf.bary);
  const glm::vec3 right = sf.has_offsets ? t.place(corner, sf.tri, sf.bx) : at;
  const glm::vec3 below = sf.has_offsets ? t.place(corner, sf.tri, sf.by) : at;
  glm::vec3 c;
  texture_colors(t, 1, &at, &right, &below, &c.r, &c.g, &c.b);
  return c;
}

// The light that passes along r: 0 behind an opaque surface, else the product of (1 - alpha)
// over the see-through surfaces crossed (POV-Ray's transmit; rays are not bent).
float RayTracer::Impl::transmittance(TraceRay r, const embree::RayHit* first) const {
  if (!see_through) return occluded(r) ? 0.0f : 1.0f;
  float t = 1.0f;
  for (int crossed = 0; crossed < 4096; ++crossed) {
    const embree::RayHit h = crossed == 0 && first ? *first : intersect(r);
    if (!h.hit()) return t;
    const TraceObject& o = s.objects[h.mesh];
    const float a = o.casts_shadows ? o.material.color.a : 0.0f;
    if (a >= 1.0f) return 0.0f;
    t *= 1.0f - a;
    if (t <= 0.0f) return 0.0f;
    r.tnear = h.ray.tfar + eps;
  }
  return t;
}

// Starts a secondary ray off the surface, on the side it leaves to.
TraceRay ray_from(const Surface& sf, const glm::vec3& dir, float eps, float tfar = kInf) {
  const glm::vec3 off = glm::dot(dir, sf.outward) >= 0 ? sf.outward : -sf.outward;
  return TraceRay(sf.p + eps * off, dir, 0.0f, tfar);
}

// The visibility (0 or 1) of each of an area light's n x n points from the surface, in an
// opaque scene: one batch of coherent shadow rays. The rays are set up a component at a time
// in loops the compiler vectorizes; each value is the same IEEE operation as toward()'s
// (no contraction), so the bytes are those of one ray at a time.
void RayTracer::Impl::occluded_grid(const TraceLight& l, const Surface& sf, int n, float* grid) const {
  const std::size_t count = std::size_t(n) * n;
  thread_local std::vector<float> fu, fv, d[3], len;
  thread_local std::vector<embree::Ray> rays;
  thread_local std::vector<char> on_light;
  thread_local int table_n = 0;
  if (table_n != n) {  // each point's fractions of the square's sides
    fu.resize(count);
    fv.resize(count);
    for (int u = 0; u < n; ++u)
      for (int v = 0; v < n; ++v) {
        fu[std::size_t(u) * n + v] = float(u) / float(n - 1) - 0.5f;
        fv[std::size_t(u) * n + v] = float(v) / float(n - 1) - 0.5f;
      }
    table_n = n;
  }
  for (auto* a : {&d[0], &d[1], &d[2], &len}) a->resize(count);
  rays.resize(count);
  on_light.resize(count);
  const float* const pu = fu.data();
  const float* const pv = fv.data();
  for (int c = 0; c < 3; ++c) {
    const float centre = l.light.position[c], a1 = l.axis1[c], a2 = l.axis2[c], p = sf.p[c];
    float* const dc = d[c].data();
    for (std::size_t k = 0; k < count; ++k) dc[k] = ((centre + pu[k] * a1) + pv[k] * a2) - p;
  }
  const float *const dx = d[0].data(), *const dy = d[1].data(), *const dz = d[2].data();
  float* const dist = len.data();
  for (std::size_t k = 0; k < count; ++k) dist[k] = std::sqrt((dx[k] * dx[k] + dy[k] * dy[k]) + dz[k] * dz[k]);
  // The unit directions, in place (a point on the light gives a NaN, not used).
  for (int c = 0; c < 3; ++c) {
    float* const dc = d[c].data();
    for (std::size_t k = 0; k < count; ++k) dc[k] = dc[k] / dist[k];
  }
  const glm::vec3 o = sf.outward, off = eps * o;
  const float two_eps = 2 * eps;
  for (std::size_t k = 0; k < count; ++k) {
    embree::Ray& r = rays[k];
    on_light[k] = !(dist[k] > two_eps);
    if (on_light[k]) {  // the point is on the light: lit, whatever the ray meets
      r = embree::make_ray(sf.p.x, sf.p.y, sf.p.z, 0, 0, 1, 0.0f, 0.0f);
      continue;
    }
    const float x = dx[k], y = dy[k], z = dz[k];
    const bool out = (x * o.x + y * o.y) + z * o.z >= 0;  // ray_from's side
    r.org[0] = sf.p.x + (out ? off.x : -off.x);
    r.org[1] = sf.p.y + (out ? off.y : -off.y);
    r.org[2] = sf.p.z + (out ? off.z : -off.z);
    r.dir[0] = x;
    r.dir[1] = y;
    r.dir[2] = z;
    r.tnear = 0.0f;
    r.tfar = dist[k] - two_eps;
    r.time = 0.0f;
    r.mask = ~0u;
    r.id = r.flags = 0;
  }
  api->occluded(scene, rays.data(), count);
  for (std::size_t k = 0; k < count; ++k) grid[k] = on_light[k] || !embree::blocked(rays[k]) ? 1.0f : 0.0f;
}

// The shadow ray from the surface to point q, stopping short of it; false when the surface
// is at q (lit, no ray).
bool ray_toward(const Surface& sf, const glm::vec3& q, float eps, TraceRay& out) {
  const glm::vec3 d = q - sf.p;
  const float dist = glm::length(d);
  if (!(dist > 2 * eps)) return false;
  out = ray_from(sf, d / dist, eps, dist - 2 * eps);
  return true;
}

// Slack of the culling test, in eps: the rays' float ends lie within this of the hull's points.
constexpr double kCullSlack = 0.25;  // at the surface (where the rays start, eps off it)
constexpr double kCullFar = 4;       // at an area light's corners (rays stop 2 eps short)
// Objects' boxes are tested when there are at most this many (each hit tests all). Only area
// lights' rays are culled so: for a single shadow ray the test costs about what Embree does.
constexpr std::size_t kCullMaxObjects = 16;

// Whether all of an area light's rays from the surface (to its n x n points, occluded_grid's)
// meet no object's box: the pyramid from where they start to the light's square.
bool RayTracer::Impl::grid_open(const TraceLight& l, const Surface& sf) const {
  if (!cull) return false;
  const glm::dvec3 p(sf.p), o(sf.outward), c(l.light.position), a1(l.axis1), a2(l.axis2);
  const glm::dvec3 corner[4] = {c - 0.5 * a1 - 0.5 * a2, c + 0.5 * a1 - 0.5 * a2, c + 0.5 * a1 + 0.5 * a2,
                                c - 0.5 * a1 + 0.5 * a2};
  // Rays start eps off the surface on the side they leave to: all on the outward side when
  // the whole square is clearly there, else either side.
  bool all_out = true;
  for (const glm::dvec3& q : corner) all_out = all_out && glm::dot(q - p, o) > 1e-4 * glm::length(q - p);
  detail::HullPoint hull[6];
  int n = 0;
  const glm::dvec3 off = double(eps) * o;
  hull[n++] = {p + off, kCullSlack * eps};
  if (!all_out) hull[n++] = {p - off, kCullSlack * eps};
  for (const glm::dvec3& q : corner) hull[n++] = {q, kCullFar * eps};
  glm::dvec3 axes[5];
  for (int i = 0; i < 4; ++i) axes[i] = glm::cross(corner[i] - p, corner[(i + 1) % 4] - p);
  axes[4] = glm::cross(a1, a2);
  return detail::hull_apart(hull, n, axes, 5, cull_boxes);
}

// The one shadow ray of a point or directional light (one_shadow_ray); false: lit, no ray.
bool RayTracer::Impl::shadow_ray(const TraceLight& l, const Surface& sf, TraceRay& out) const {
  if (l.light.directional) {
    out = ray_from(sf, l.light.direction, eps);
    return true;
  }
  return ray_toward(sf, l.light.position, eps, out);
}

float RayTracer::Impl::light_visibility(const TraceLight& l, const Surface& sf) const {
  if (!l.light.shadows) return 1.0f;
  if (l.light.directional) return transmittance(ray_from(sf, l.light.direction, eps));
  auto toward = [&](const glm::vec3& q) {
    TraceRay r;
    return ray_toward(sf, q, eps, r) ? transmittance(r) : 1.0f;
  };
  const int n = l.samples;
  if (n <= 1 || (l.axis1 == glm::vec3(0) && l.axis2 == glm::vec3(0))) return toward(l.light.position);
  // POV-Ray's area light with jitter off and full subdivision: the grid's region is split in
  // four (shared middle lines) down to single cells, and each level averages its four parts;
  // a cell is the mean of its corners. Every grid point is some cell's corner, so all are
  // traced first, once each: opaque scenes in one batch of coherent rays.
  thread_local std::vector<float> grid;
  const std::size_t count = std::size_t(n) * n;
  grid.resize(count);
  auto point = [&](int u, int v) {
    const float fu = float(u) / float(n - 1) - 0.5f, fv = float(v) / float(n - 1) - 0.5f;
    return l.light.position + fu * l.axis1 + fv * l.axis2;
  };
  if (see_through) {
    for (int u = 0; u < n; ++u)
      for (int v = 0; v < n; ++v) grid[std::size_t(u) * n + v] = toward(point(u, v));
  } else if (grid_open(l, sf)) {
    std::fill(grid.begin(), grid.end(), 1.0f);
  } else {
    occluded_grid(l, sf, n, grid.data());
  }
  auto at = [&](int u, int v) { return grid[std::size_t(u) * n + v]; };
  if (n >= 2 && ((n - 1) & (n - 2)) == 0) {
    // n - 1 cells a side, a power of two: the recursion below is a quadtree, evaluated
    // bottom-up level by level (the same sums in the same order, without the calls).
    thread_local std::vector<float> level;
    int m = n - 1;
    level.resize(std::size_t(m) * m);
    for (int u = 0; u < m; ++u)
      for (int v = 0; v < m; ++v)
        level[std::size_t(u) * m + v] = 0.25f * (at(u, v) + at(u + 1, v) + at(u, v + 1) + at(u + 1, v + 1));
    for (; m > 1; m /= 2) {
      const int h = m / 2;  // in place: each parent's index precedes its children's
      for (int u = 0; u < h; ++u)
        for (int v = 0; v < h; ++v) {
          const float* c0 = &level[std::size_t(2 * u) * m + 2 * v];
          const float* c1 = c0 + m;  // u + 1
          level[std::size_t(u) * h + v] = 0.25f * (c0[0] + c1[0] + c0[1] + c1[1]);
        }
    }
    return level[0];
  }
  auto region = [&](auto&& self, int u1, int v1, int u2, int v2) -> float {
    if (u2 - u1 > 1 || v2 - v1 > 1) {
      const int ul = (u1 + u2) / 2, uh = (u1 + u2 + 1) / 2, vl = (v1 + v2) / 2, vh = (v1 + v2 + 1) / 2;
      return 0.25f * (self(self, u1, v1, ul, vl) + self(self, uh, v1, u2, vl) + self(self, u1, vh, ul, v2) +
                      self(self, uh, vh, u2, v2));
    }
    return 0.25f * (at(u1, v1) + at(u2, v1) + at(u1, v2) + at(u2, v2));
  };
  return region(region, 0, 0, n - 1, n - 1);
}

// The fraction of the hemisphere above the point open to the sky within ao_distance,
// cosine-weighted: the ambient term's weight with ambient occlusion on.
float RayTracer::Impl::ambient_visibility(const Surface& sf, std::uint32_t sx, std::uint32_t sy) const {
  const std::uint32_t h = detail::hash2(sx, sy);
  const glm::vec2 shift(detail::unit_float(h), detail::unit_float(detail::hash2(h, 0x51ED270Bu)));
  int open = 0;
  for (int k = 0; k < s.ao_samples; ++k) {
    const glm::vec3 d = detail::hemisphere_direction(sf.n, k, s.ao_samples, shift);
    if (glm::dot(d, sf.face) <= 0) continue;  // under the geometric surface: blocked by it
    if (transmittance(ray_from(sf, d, eps, ao_distance)) > 0.0f) ++open;
  }
  return float(open) / float(s.ao_samples);
}

// Calls add(out, light index, term) for each light's non-zero term, in the lights' order,
// after setting out to the ambient term: add weighs the term by the light's visibility.
template <class AddLight>
void RayTracer::Impl::light_terms(const Surface& sf, const Material& m, const glm::vec3& c, const Viewer& viewer,
                                  bool ao, std::uint32_t sx, std::uint32_t sy, glm::vec3& out, AddLight&& add) const {
  const float ambient = ao && s.ao_samples > 0 ? ambient_visibility(sf, sx, sy) : 1.0f;
  // Textured surfaces are lit per point, as the rasterizer lights them (Phong for Gouraud).
  const bool textured = textures[sf.object].texture != nullptr;
  const MeshData& md = meshes[sf.object];
  if (m.lighting == Lighting::gouraud && !textured && !md.nrm.empty()) {
    // Gouraud: each light's term lit at the vertices (their own normals, as the rasterizer's
    // vertex stage) and interpolated, then weighed by the light's visibility at the point.
    glm::vec3 vp[3], vn[3], vv[3];
    for (int i = 0; i < 3; ++i) {
      vp[i] = md.position(sf.tri[i]);
      vn[i] = md.normal(sf.tri[i]);
      vv[i] = viewer.view(vp[i]);
    }
    out = ambient * m.ambient * c;
    for (std::size_t li = 0; li < s.lights.size(); ++li) {
      glm::vec3 term(0);
      for (int i = 0; i < 3; ++i) term += sf.bary[i] * light_term(m, c, s.lights[li].light, vp[i], vn[i], vv[i]);
      if (term == glm::vec3(0)) continue;
      add(out, li, term);
    }
    return;
  }
  const glm::vec3 v = viewer.view(sf.p);
  out = ambient * m.ambient * c;
  for (std::size_t li = 0; li < s.lights.size(); ++li) {
    const glm::vec3 term = light_term(m, c, s.lights[li].light, sf.p, sf.n, v);
    if (term == glm::vec3(0)) continue;  // the light does not reach this side: no shadow ray
    add(out, li, term);
  }
}

// The surface's own colour at the hit: the rasterizer's lighting model with each light weighed
// by its visibility. A see-through surface is lit with its colour times alpha (so ambient and
// diffuse are weighted by the opacity, highlights not: POV-Ray's transmit).
glm::vec3 RayTracer::Impl::shade(const Surface& sf, const Material& m, const glm::vec3& c, const Viewer& viewer,
                                 bool ao, std::uint32_t sx, std::uint32_t sy) const {
  glm::vec3 out;
  light_terms(sf, m, c, viewer, ao, sx, sy, out, [&](glm::vec3& o, std::size_t li, const glm::vec3& term) {
    o += light_visibility(s.lights[li], sf) * term;
  });
  return out;
}

// The mirrored direction about the shading normal, kept on the viewer's side of the geometric
// surface (POV-Ray's fix for interpolated normals: mirrored about the face normal when the
// shading normal would send it inside).
glm::vec3 reflected(const glm::vec3& d, const glm::vec3& n, const glm::vec3& face) {
  glm::vec3 r = d - 2.0f * glm::dot(d, n) * n;
  const float below = glm::dot(r, face);
  if (below < 0) {
    if (glm::dot(r, n) < 0) r = d - 2.0f * glm::dot(d, face) * face;
    else r -= 2.0f * below * face;
  }
  return glm::normalize(r);
}

// Snell's law in Heckbert's form: d refracted at normal n (facing d's origin), eta the near
// side's index over the far side's; false past the critical angle.
bool refracted(const glm::vec3& d, const glm::vec3& n, float eta, glm::vec3& out) {
  const float c = -glm::dot(d, n);
  const float k = 1.0f + eta * eta * (c * c - 1.0f);
  if (k < 0.0f) return false;
  out = glm::normalize(eta * d + (eta * c - std::sqrt(k)) * n);
  return true;
}

// Fresnel's reflectance for unpolarised light at a surface with relative index `rel` (the
// far side's over the near side's), `c` the cosine of the angle of incidence, as POV-Ray
// evaluates it; 1 past the critical angle.
float fresnel(float c, float rel) {
  const float sq = rel * rel + c * c - 1.0f;
  if (sq <= 0.0f) return 1.0f;
  const float g = std::sqrt(sq);
  const float a = (g - c) / (g + c), b = (c * (g + c) - 1.0f) / (c * (g - c) + 1.0f);
  return std::clamp(0.5f * a * a * (1.0f + b * b), 0.0f, 1.0f);
}

// The offset rays of the mirrored ray: each offset ray mirrored at its own point on the
// plane about the normal interpolated there, so the footprint widens on a curved mirror.
void RayTracer::Impl::offsets_reflected(const TraceRay& r, const Surface& sf, TraceRay& out) const {
  const float side = glm::dot(sf.face, sf.outward);
  out.has_offsets = true;
  out.dx = {sf.px, reflected(r.dx.dir, shading_normal(sf, sf.bx, side), sf.face)};
  out.dy = {sf.py, reflected(r.dy.dir, shading_normal(sf, sf.by, side), sf.face)};
}

// The offset rays of the transmitted ray: straight on (eta 0), or each refracted at its own
// point (an offset past the critical angle takes the main ray's direction).
void RayTracer::Impl::offsets_through(const TraceRay& r, const Surface& sf, float eta, TraceRay& out) const {
  const float side = glm::dot(sf.face, sf.outward);
  auto bend = [&](const OffsetRay& o, const glm::vec3& at, const glm::vec3& bary) {
    OffsetRay next{at, o.dir};
    if (eta > 0 && !refracted(o.dir, shading_normal(sf, bary, side), eta, next.dir)) next.dir = out.dir;
    return next;
  };
  out.has_offsets = true;
  out.dx = bend(r.dx, sf.px, sf.bx);
  out.dy = bend(r.dy, sf.py, sf.by);
}

// The colour along r (premultiplied; alpha is the coverage seen through see-through surfaces).
glm::vec4 RayTracer::Impl::trace(const TraceRay& r, const Viewer& viewer, int depth, float weight, std::uint32_t sx,
                                 std::uint32_t sy, const embree::RayHit* known) const {
  const embree::RayHit h = known ? *known : intersect(r);
  if (!h.hit()) return s.background;
  const Surface sf = surface(r, h);
  const Material& m = s.objects[sf.object].material;
  return onward(r, sf, m, shade(sf, m, surface_color(sf), viewer, depth == 0, sx, sy), viewer, depth, weight, sx, sy);
}

void RayTracer::Impl::spawn(const TraceRay& r, const Surface& sf, const Material& m, int depth, float weight,
                            Spawned& sp) const {
  const float a = m.color.a;
  sp.reflect = std::clamp(m.reflect, 0.0f, 1.0f);
  sp.transmit = 1.0f - std::clamp(a, 0.0f, 1.0f);
  glm::vec3 through = r.dir;
  float bent_eta = 0;  // refracted: the near side's index over the far side's
  if (sp.transmit > 0 && m.ior != 1.0f) {
    // A dielectric (POV-Ray: reflection { reflect, 1 fresnel on } conserve_energy, interior
    // { ior }): the reflected fraction rises from `reflect` to 1 by Fresnel's law, and what
    // is reflected is not transmitted. Entering where the ray meets the outside of the mesh.
    const bool entering = glm::dot(r.dir, sf.outward) < 0;
    const float eta = entering ? 1.0f / m.ior : m.ior;  // near side's index over far side's
    const float c = -glm::dot(r.dir, sf.n);
    const float f = fresnel(c, 1.0f / eta);
    sp.reflect = f + (1.0f - f) * sp.reflect;
    sp.transmit *= 1.0f - sp.reflect;
    if (!refracted(r.dir, sf.n, eta, through)) sp.transmit = 0.0f;
    bent_eta = eta;
  }
  // Past the depth bound or the bailout a ray is not traced (black behind, as POV-Ray).
  sp.trace_through = sp.transmit > 0 && depth < s.max_depth && weight * sp.transmit >= kRayBailout;
  if (sp.trace_through) {
    sp.straight = through == r.dir;
    sp.through = ray_from(sf, through, eps);
    if (sf.has_offsets) offsets_through(r, sf, bent_eta, sp.through);
  }
  sp.trace_mirror = sp.reflect > 0 && depth < s.max_depth && weight * sp.reflect >= kRayBailout;
  if (sp.trace_mirror) {
    sp.mirror = ray_from(sf, reflected(r.dir, sf.n, sf.face), eps);
    if (sf.has_offsets) offsets_reflected(r, sf, sp.mirror);
  }
}

glm::vec4 RayTracer::Impl::combine(const glm::vec3& own, const Spawned& sp, const glm::vec4& behind,
                                   const glm::vec4& seen) {
  glm::vec4 out(own, 1.0f);
  if (sp.transmit > 0) {
    out += glm::vec4(sp.transmit * glm::vec3(behind), 0.0f);
    out.a = 1.0f - sp.transmit * (1.0f - behind.a);
  }
  if (sp.trace_mirror) out += glm::vec4(sp.reflect * glm::vec3(seen), 0.0f);
  return out;
}

glm::vec4 RayTracer::Impl::onward(const TraceRay& r, const Surface& sf, const Material& m, const glm::vec3& own,
                                  const Viewer& viewer, int depth, float weight, std::uint32_t sx,
                                  std::uint32_t sy) const {
  Spawned sp;
  spawn(r, sf, m, depth, weight, sp);
  // What a secondary ray finds is seen from this hit (straight on, from where this ray was).
  const Viewer from_hit{true, sf.p, {}};
  glm::vec4 behind(0, 0, 0, 1), seen(0);
  if (sp.trace_through)
    behind = trace(sp.through, sp.straight ? viewer : from_hit, depth + 1, weight * sp.transmit, sx, sy);
  if (sp.trace_mirror) seen = trace(sp.mirror, from_hit, depth + 1, weight * sp.reflect, sx, sy);
  return combine(own, sp, behind, seen);
}

RayTracer::RayTracer(TraceSetup setup) : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.s = std::move(setup);
  I.api = &embree::load("cannot ray trace");
  Bounds bounds;
  std::vector<embree::MeshView> views;
  I.meshes.resize(I.s.objects.size());
  for (std::size_t k = 0; k < I.s.objects.size(); ++k) {
    const Mesh& m = *I.s.objects[k].mesh;
    MeshData& md = I.meshes[k];
    md.pos.resize(3 * m.positions.size() + 4, 0.0f);  // Embree's padding
    const std::size_t n = m.positions.size();
    parallel_for((n + kConvertChunk - 1) / kConvertChunk, I.s.threads, [&](std::size_t c) {
      for (std::size_t i = c * kConvertChunk, e = std::min(n, i + kConvertChunk); i < e; ++i)
        for (int j = 0; j < 3; ++j) md.pos[3 * i + j] = float(m.positions[i][j]);
    });
    if (smooth_shaded(I.s.objects[k].material) && m.has_normals()) {
      md.nrm.resize(3 * n);
      for (std::size_t i = 0; i < n; ++i)
        for (int j = 0; j < 3; ++j) md.nrm[3 * i + j] = float(m.normals[i][j]);
    }
    md.tri = m.triangles.data();
    views.push_back({md.pos.data(), n, reinterpret_cast<const std::uint32_t*>(md.tri), m.triangles.size()});
    bounds.add(m.bounds());
    const Material& mat = I.s.objects[k].material;
    if (mat.color.a < 1.0f || !I.s.objects[k].casts_shadows) I.see_through = true;
    if (mat.texture) {
      // Weighted by alpha when see-through (premultiplied, as the colour is).
      I.textures.push_back(place_texture(*mat.texture, m, mat.color.a < 1.0f ? std::max(mat.color.a, 0.0f) : 1.0f));
      I.any_textured = true;
    } else {
      I.textures.emplace_back();
    }
  }
  const float radius = bounds.empty() ? 1.0f : float(std::max(bounds.radius(), 1e-6));
  // Well above float rounding of positions (about 1e-7 of the scene's size), well below a pixel.
  I.eps = 1e-5f * std::max(radius, float(glm::length(glm::max(glm::abs(bounds.min), glm::abs(bounds.max)))));
  I.ao_distance = I.s.ao_distance > 0 ? I.s.ao_distance : 0.2f * radius;
  I.cull = !I.see_through && I.meshes.size() <= kCullMaxObjects;
  if (I.cull)
    for (const MeshData& md : I.meshes) {
      const std::size_t n = (md.pos.size() - 4) / 3;  // without Embree's padding
      if (n == 0) continue;
      glm::dvec3 lo(INFINITY), hi(-INFINITY);
      for (std::size_t i = 0; i < n; ++i) {
        const glm::dvec3 q(md.position(std::uint32_t(i)));
        lo = glm::min(lo, q);
        hi = glm::max(hi, q);
      }
      I.cull_boxes.push_back({0.5 * (lo + hi), 0.5 * (hi - lo)});
    }
  I.clip_to_world = glm::inverse(I.s.world_to_clip);
  std::string error;
  I.scene = I.api->build(views.data(), views.size(), I.s.threads, build_quality(I.s.bvh), error);
  if (!I.scene) throw IoError("cannot ray trace: " + error);
}

RayTracer::~RayTracer() {
  if (impl_ && impl_->scene) impl_->api->release(impl_->scene);
}

namespace {

// Camera rays, a component per array: origins on the near plane, unit directions, lengths to
// the far plane.
struct CameraRays {
  std::vector<float> ox, oy, oz, dx, dy, dz, len;
  void resize(std::size_t n) {
    for (auto* v : {&ox, &oy, &oz, &dx, &dy, &dz, &len}) v->resize(n);
  }
  glm::vec3 org(std::size_t i) const { return {ox[i], oy[i], oz[i]}; }
  glm::vec3 dir(std::size_t i) const { return {dx[i], dy[i], dz[i]}; }
};

// The rays through the rasterizer's sample centres of one sample row, columns [0, cols), into
// out from index `at`: the unprojected near and far points (homogeneous, linear in the
// sample's x: base + x * step), divided out, their difference normalised. In double, a
// component at a time in a loop the compiler vectorizes (the divisions dominate; the same
// IEEE operations as one ray at a time).
// Kept out of line, with locals and unaliased outputs, so that the loop vectorizes (an AVX2
// clone where the CPU has it: 4 doubles a division instead of 2).
[[gnu::noinline]] R3D_CLONES void camera_row_into(double n0x, double n0y, double n0z, double n0w, double f0x, double f0y,
                                       double f0z, double f0w, double sx, double sy, double sz, double sw,
                                       double samples, int cols, float* __restrict ox, float* __restrict oy,
                                       float* __restrict oz, float* __restrict dx, float* __restrict dy,
                                       float* __restrict dz, float* __restrict len) {
  for (int col = 0; col < cols; ++col) {
    const double nx = (col + 0.5) / samples * 2.0 - 1.0;
    const double aw = n0w + nx * sw, bw = f0w + nx * sw;
    const double px = (n0x + nx * sx) / aw, py = (n0y + nx * sy) / aw, pz = (n0z + nx * sz) / aw;
    const double ex = (f0x + nx * sx) / bw - px, ey = (f0y + nx * sy) / bw - py, ez = (f0z + nx * sz) / bw - pz;
    const double l = std::sqrt((ex * ex + ey * ey) + ez * ez);
    ox[col] = float(px);
    oy[col] = float(py);
    oz[col] = float(pz);
    dx[col] = float(ex / l);
    dy[col] = float(ey / l);
    dz[col] = float(ez / l);
    len[col] = float(l);
  }
}

void camera_row(const vec4& near0, const vec4& far0, const vec4& step, int sw, int cols, CameraRays& out,
                std::size_t at) {
  camera_row_into(near0.x, near0.y, near0.z, near0.w, far0.x, far0.y, far0.z, far0.w, step.x, step.y, step.z, step.w,
                  double(sw), cols, out.ox.data() + at, out.oy.data() + at, out.oz.data() + at, out.dx.data() + at,
                  out.dy.data() + at, out.dz.data() + at, out.len.data() + at);
}

}  // namespace

// A run of camera samples of one row, shaded together: their hits' shadow rays toward
// one-ray lights go to Embree as one batch of neighbouring (coherent) rays. Each sample's
// colour is the same as one at a time (the same operations in the same order).
struct RayTracer::Impl::CameraChunk {
  // In: the samples [first, first + count) of the row (index sy * sw + column).
  std::size_t first = 0, count = 0;
  int row = 0, out_row = 0, sw = 0, cols = 0;
  const CameraRays* cam = nullptr;
  const embree::RayHit* hits = nullptr;
  const TraceImages* out = nullptr;
  Viewer viewer;
  glm::vec4* colors = nullptr;  // out: per sample
  // Scratch, per sample of the chunk.
  std::vector<int> sample_cols, sample_rows;  // column and row in samples
  std::vector<char> aov;               // the sample nearest its pixel's centre, AOVs wanted
  std::vector<TraceRay> rays;
  std::vector<Surface> surfaces;
  std::vector<glm::vec3> own;
  // A light's term at a sample, weighed by `visibility` or, when shadow >= 0, by that ray's.
  struct Term {
    std::uint32_t sample;
    int shadow;
    float visibility;
    glm::vec3 term;
  };
  std::vector<Term> terms;
  std::vector<embree::Ray> shadows;          // opaque scenes: whether blocked
  std::vector<TraceRay> crossing_rays;       // see-through scenes: what they cross first
  std::vector<embree::RayHit> crossings;
  std::vector<Spawned> spawned;
  std::vector<embree::RayHit> next;  // the spawned rays of the chunk, in order, traced together
};

void RayTracer::Impl::camera_samples(CameraChunk& c) const {
  const int aa = s.aa, centre = aa / 2;
  const bool aovs = c.out->depth || c.out->id || c.out->normal;
  c.rays.resize(c.count);
  c.surfaces.resize(c.count);
  c.own.resize(c.count);
  c.terms.clear();
  c.shadows.clear();
  c.crossing_rays.clear();
  c.crossings.clear();
  // Each sample's column, sample row and whether it gives its pixel's AOVs, by counting
  // (not a division per sample).
  c.sample_cols.resize(c.count);
  c.sample_rows.resize(c.count);
  c.aov.resize(c.count);
  {
    int sy = int(c.first / std::size_t(c.sw)), col = int(c.first % std::size_t(c.sw)), sxi = col % aa;
    for (std::size_t i = 0; i < c.count; ++i) {
      c.sample_cols[i] = col;
      c.sample_rows[i] = c.row * aa + sy;
      c.aov[i] = aovs && sy == centre && sxi == centre;
      if (++sxi == aa) sxi = 0;
      if (++col == c.sw) {
        col = sxi = 0;
        ++sy;
      }
    }
  }
  for (std::size_t i = 0; i < c.count; ++i) {
    const std::size_t k = c.first + i;
    const int col = c.sample_cols[i], sy = c.sample_rows[i] - c.row * aa, srow = c.sample_rows[i];
    const bool aov = c.aov[i];
    const embree::RayHit& h = c.hits[k];
    if (!h.hit()) {
      c.colors[k] = s.background;
      if (aov) {
        const int px = col / aa;
        if (c.out->depth) c.out->depth->at(px, c.out_row, 0) = kInf;
        if (c.out->id) c.out->id->at(px, c.out_row, 0) = 0.0f;
        if (c.out->normal)
          for (int k3 = 0; k3 < 3; ++k3) c.out->normal->at(px, c.out_row, k3) = 0.0f;
      }
      continue;
    }
    const std::size_t ci = std::size_t(sy) * c.cols + col;
    TraceRay& r = c.rays[i];  // set field by field: the offsets only with textures
    r.org = c.cam->org(ci);
    r.dir = c.cam->dir(ci);
    r.tnear = 0.0f;
    r.tfar = c.cam->len[ci];
    r.has_offsets = false;
    if (any_textured) {
      // The ray differential: the next sample's rays to the right and below.
      r.has_offsets = true;
      r.dx = {c.cam->org(ci + 1), c.cam->dir(ci + 1)};
      r.dy = {c.cam->org(ci + c.cols), c.cam->dir(ci + c.cols)};
    }
    Surface& sf = c.surfaces[i];
    surface_into(r, h, sf);
    if (aov) {
      const int px = col / aa;
      if (c.out->depth) c.out->depth->at(px, c.out_row, 0) = glm::dot(sf.p - s.eye, s.forward);
      if (c.out->id) c.out->id->at(px, c.out_row, 0) = float(sf.object + 1);
      if (c.out->normal)
        for (int k3 = 0; k3 < 3; ++k3) c.out->normal->at(px, c.out_row, k3) = sf.n[k3];
    }
    const Material& m = s.objects[sf.object].material;
    light_terms(sf, m, surface_color(sf), c.viewer, true, std::uint32_t(col), std::uint32_t(srow), c.own[i],
                [&](glm::vec3&, std::size_t li, const glm::vec3& term) {
                  const TraceLight& l = s.lights[li];
                  CameraChunk::Term t{std::uint32_t(i), -1, 1.0f, term};
                  TraceRay shadow;
                  if (!one_shadow_ray(l)) {
                    t.visibility = light_visibility(l, sf);
                  } else if (!shadow_ray(l, sf, shadow)) {
                  } else if (see_through) {
                    t.shadow = int(c.crossings.size());
                    c.crossing_rays.push_back(shadow);
                    c.crossings.push_back(embree::make_query(query(shadow)));
                  } else {
                    t.shadow = int(c.shadows.size());
                    c.shadows.push_back(query(shadow));
                  }
                  c.terms.push_back(t);
                });
  }
  if (!c.shadows.empty()) api->occluded(scene, c.shadows.data(), c.shadows.size());
  if (!c.crossings.empty()) api->intersect(scene, c.crossings.data(), c.crossings.size());
  auto visibility = [&](const CameraChunk::Term& term) {
    if (term.shadow < 0) return term.visibility;
    if (see_through) return transmittance(c.crossing_rays[term.shadow], &c.crossings[term.shadow]);
    return embree::blocked(c.shadows[term.shadow]) ? 0.0f : 1.0f;
  };
  // The hits' reflected and transmitted rays, found together too (neighbouring samples'
  // rays off one mirror or through one glass are coherent); deeper ones one at a time.
  c.spawned.resize(c.count);
  c.next.clear();
  std::size_t t = 0;
  for (std::size_t i = 0; i < c.count; ++i) {
    const std::size_t k = c.first + i;
    if (!c.hits[k].hit()) continue;
    glm::vec3& own = c.own[i];
    for (; t < c.terms.size() && c.terms[t].sample == i; ++t) {
      own += visibility(c.terms[t]) * c.terms[t].term;
    }
    const Surface& sf = c.surfaces[i];
    Spawned& sp = c.spawned[i];
    spawn(c.rays[i], sf, s.objects[sf.object].material, 0, 1.0f, sp);
    if (sp.trace_through) c.next.push_back(embree::make_query(query(sp.through)));
    if (sp.trace_mirror) c.next.push_back(embree::make_query(query(sp.mirror)));
  }
  if (!c.next.empty()) api->intersect(scene, c.next.data(), c.next.size());
  std::size_t q = 0;
  for (std::size_t i = 0; i < c.count; ++i) {
    const std::size_t k = c.first + i;
    if (!c.hits[k].hit()) continue;
    const Spawned& sp = c.spawned[i];
    const std::uint32_t col = std::uint32_t(c.sample_cols[i]), srow = std::uint32_t(c.sample_rows[i]);
    const Viewer from_hit{true, c.surfaces[i].p, {}};
    glm::vec4 behind(0, 0, 0, 1), seen(0);
    if (sp.trace_through)
      behind = trace(sp.through, sp.straight ? c.viewer : from_hit, 1, sp.transmit, col, srow, &c.next[q++]);
    if (sp.trace_mirror) seen = trace(sp.mirror, from_hit, 1, sp.reflect, col, srow, &c.next[q++]);
    c.colors[k] = combine(c.own[i], sp, behind, seen);
  }
}

// Camera samples shaded together (CameraChunk): enough for Embree's packets, few enough that
// the chunk's surfaces stay in the cache.
constexpr std::size_t kCameraChunk = 128;

void RayTracer::trace_row(int row, int out_row, const TraceImages& out) const {
  const Impl& I = *impl_;
  const int aa = I.s.aa;
  const int sw = I.s.width * aa, sh = I.s.height * aa;
  const float inv = 1.0f / float(aa * aa);
  // The near and far points of the sample rays, unprojected: homogeneous points linear in the
  // sample's x, so per sample row a base and a step (x = 0 and the first column of the matrix);
  // one sample row more for the offset rays below the last.
  std::vector<vec4> near0(aa + 1), far0(aa + 1);
  const vec4 step_x = I.clip_to_world[0];
  for (int sy = 0; sy <= aa; ++sy) {
    const double ny = 1.0 - (row * aa + sy + 0.5) / sh * 2.0;
    near0[sy] = I.clip_to_world * vec4(0.0, ny, 0.0, 1.0);
    far0[sy] = I.clip_to_world * vec4(0.0, ny, 1.0, 1.0);
  }
  // The camera rays of the row's samples, found together (coherent rays, Embree's packets);
  // with textures one sample column and row more, for the offset rays.
  const int rows = I.any_textured ? aa + 1 : aa, cols = I.any_textured ? sw + 1 : sw;
  thread_local CameraRays cam;
  cam.resize(std::size_t(rows) * cols);
  for (int sy = 0; sy < rows; ++sy) camera_row(near0[sy], far0[sy], step_x, sw, cols, cam, std::size_t(sy) * cols);
  thread_local std::vector<embree::RayHit> queries;
  thread_local std::vector<glm::vec4> colors;
  const std::size_t n = std::size_t(sw) * aa;
  queries.resize(n);
  colors.resize(n);
  for (int sy = 0; sy < aa; ++sy)
    for (int col = 0; col < sw; ++col) {
      const std::size_t c = std::size_t(sy) * cols + col;
      queries[std::size_t(sy) * sw + col] = embree::make_query(
          embree::make_ray(cam.ox[c], cam.oy[c], cam.oz[c], cam.dx[c], cam.dy[c], cam.dz[c], 0.0f, cam.len[c]));
    }
  I.api->intersect(I.scene, queries.data(), n);
  thread_local Impl::CameraChunk chunk;
  chunk.row = row;
  chunk.out_row = out_row;
  chunk.sw = sw;
  chunk.cols = cols;
  chunk.cam = &cam;
  chunk.hits = queries.data();
  chunk.out = &out;
  chunk.viewer = Viewer{I.s.perspective, I.s.eye, -I.s.forward};
  chunk.colors = colors.data();
  for (std::size_t first = 0; first < n; first += kCameraChunk) {
    chunk.first = first;
    chunk.count = std::min(kCameraChunk, n - first);
    I.camera_samples(chunk);
  }
  for (int px = 0; px < I.s.width; ++px) {
    glm::vec4 sum(0);
    for (int sy = 0; sy < aa; ++sy)
      for (int sxi = 0; sxi < aa; ++sxi) sum += colors[std::size_t(sy) * sw + px * aa + sxi];
    float* rgba = out.color->pixel(px, out_row);
    for (int k = 0; k < 4; ++k) rgba[k] = aa > 1 ? sum[k] * inv : sum[k];
  }
}

void RayTracer::trace_rows(int first, int count, const TraceImages& out, unsigned threads) const {
  parallel_for(std::size_t(count), threads, [&](std::size_t i) { trace_row(first + int(i), int(i), out); });
}

}  // namespace r3d
