#include "r3d/shading/shadow_map.h"

#include "r3d/core/thread_pool.h"
#include "r3d/raster/clip.h"
#include "r3d/raster/rasterizer.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace r3d {
namespace {

constexpr std::size_t kChunk = 16384;  // triangles set up per task
constexpr int kBandRows = 16;

// Any up vector not parallel to the view direction.
glm::dvec3 up_for(const glm::dvec3& dir) {
  return std::abs(dir.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
}

struct Caster {
  const Mesh* mesh;
  std::uint32_t first;  // first primitive number
  float transmittance;  // 0: opaque
};

// Setup output of one chunk of triangles, sorted into bands (as the renderer bins them).
struct Binned {
  BinnedTriangles opaque, see_through;
};

struct TexelLayer {
  std::uint32_t texel;
  ShadowLayer layer;
};

// Renders the casters' depth into face.depth through the visibility-buffer rasterizer: the
// nearest key per texel wins whatever the drawing order, so the map is the same for any
// number of threads. See-through casters go into per-texel fragment lists, sorted by key.
void draw_face(ShadowFace& face, const std::vector<Caster>& casters, std::uint32_t prims, int size,
               unsigned threads) {
  const float guard = float(std::max(1.0, double(1 << 18) / size));
  const int bands = (size + kBandRows - 1) / kBandRows;
  // Vertices to clip space, per caster.
  std::vector<std::vector<glm::vec4>> clip(casters.size());
  std::vector<std::vector<std::uint8_t>> codes(casters.size());
  for (std::size_t k = 0; k < casters.size(); ++k) {
    const auto& pos = casters[k].mesh->positions;
    clip[k].resize(pos.size());
    codes[k].resize(pos.size());
    parallel_for((pos.size() + 65535) / 65536, threads, [&](std::size_t c) {
      for (std::size_t i = c * 65536, e = std::min(pos.size(), i + 65536); i < e; ++i) {
        clip[k][i] = glm::vec4(face.view_proj * vec4(pos[i], 1.0));
        codes[k][i] = std::uint8_t(outcode(clip[k][i], guard));
      }
    });
  }
  bool any_see_through = false;
  for (const auto& c : casters) any_see_through |= c.transmittance > 0.0f;
  std::vector<Binned> chunks((prims + kChunk - 1) / kChunk);
  parallel_for(chunks.size(), threads, [&](std::size_t c) {
    Binned& b = chunks[c];
    const std::uint32_t begin = std::uint32_t(c * kChunk), end = std::min<std::uint32_t>(prims, begin + std::uint32_t(kChunk));
    std::size_t k = 0;
    while (k + 1 < casters.size() && casters[k + 1].first <= begin) ++k;
    for (std::uint32_t prim = begin; prim < end; ++prim) {
      while (prim >= casters[k].first + casters[k].mesh->triangles.size()) ++k;
      auto& tris = casters[k].transmittance > 0.0f ? b.see_through.tris : b.opaque.tris;
      const uvec3 t = casters[k].mesh->triangles[prim - casters[k].first];
      const unsigned oa = codes[k][t.x], ob = codes[k][t.y], oc = codes[k][t.z];
      if (oa & ob & oc) continue;
      glm::vec4 poly[kMaxClipVertices];
      int n = 3;
      poly[0] = clip[k][t.x];
      poly[1] = clip[k][t.y];
      poly[2] = clip[k][t.z];
      if (oa | ob | oc) n = clip_triangle(poly[0], poly[1], poly[2], oa | ob | oc, guard, poly);
      ScreenTriangle st;
      for (int i = 1; i + 1 < n; ++i)
        if (setup_triangle(poly[0], poly[i], poly[i + 1], size, size, CullMode::none, prim, st)) tris.push_back(st);
    }
    b.opaque.bin(bands, kBandRows);
    b.see_through.bin(bands, kBandRows);
  });
  clip.clear();
  face.depth.assign(std::size_t(size) * size, std::numeric_limits<float>::infinity());
  const double n = face.near_plane, f = face.far_plane;
  const bool perspective = face.tan_half > 0;
  // Clip depth back to the distance along the light's axis (linear for orthographic).
  const auto distance = [&](VisKey key) {
    const double z = key_depth(key);
    return float(perspective ? f * n / (f - z * (f - n)) : n + z * (f - n));
  };
  std::vector<std::vector<TexelLayer>> band_layers(any_see_through ? bands : 0);
  parallel_for(std::size_t(bands), threads, [&](std::size_t band) {
    const int y0 = int(band) * kBandRows, y1 = std::min(size, y0 + kBandRows);
    thread_local std::vector<VisKey> keys;
    keys.assign(std::size_t(y1 - y0) * size, kEmptyKey);
    const VisBand vb{keys.data(), size, y0, y1};
    for (const Binned& b : chunks) b.opaque.for_band(int(band), [&](const ScreenTriangle& t) { rasterize(t, vb); });
    float* out = face.depth.data() + std::size_t(y0) * size;
    for (std::size_t i = 0; i < keys.size(); ++i)
      if (keys[i] != kEmptyKey) out[i] = distance(keys[i]);
    if (!any_see_through) return;
    thread_local std::vector<Fragment> fragments;
    fragments.clear();
    for (const Binned& b : chunks)
      b.see_through.for_band(int(band), [&](const ScreenTriangle& t) { rasterize_fragments(t, vb, fragments); });
    std::sort(fragments.begin(), fragments.end());
    auto& layers = band_layers[band];
    layers.reserve(fragments.size());
    for (const Fragment& g : fragments) {
      const auto caster = std::upper_bound(casters.begin(), casters.end(), key_prim(g.key),
                                           [](std::uint32_t v, const Caster& c) { return v < c.first; }) - 1;
      layers.push_back({std::uint32_t(std::size_t(y0) * size + g.sample), {distance(g.key), caster->transmittance}});
    }
  });
  if (!any_see_through) return;
  // Bands in order hold the texels in order: one pass makes the per-texel ranges.
  face.layer_start.assign(std::size_t(size) * size + 1, 0);
  std::size_t total = 0;
  for (const auto& l : band_layers) total += l.size();
  face.layers.reserve(total);
  for (const auto& band : band_layers)
    for (const TexelLayer& l : band) {
      ++face.layer_start[l.texel + 1];
      face.layers.push_back(l.layer);
    }
  for (std::size_t i = 0; i + 1 < face.layer_start.size(); ++i) face.layer_start[i + 1] += face.layer_start[i];
}

// The light a texel's see-through layers let through to a point at distance `depth`.
float layers_transmittance(const ShadowFace& face, std::size_t texel, double depth) {
  float through = 1.0f;
  for (std::uint32_t i = face.layer_start[texel], e = face.layer_start[texel + 1]; i < e; ++i) {
    if (!(double(face.layers[i].depth) < depth)) break;
    through *= face.layers[i].transmittance;
  }
  return through;
}

}  // namespace

std::shared_ptr<const ShadowMap> ShadowMap::build(bool directional, const glm::dvec3& towards_light,
                                                  const glm::dvec3& position, const std::vector<const Mesh*>& meshes,
                                                  const Bounds& bounds, int size, unsigned threads,
                                                  const std::vector<float>& transmittance) {
  auto map = std::make_shared<ShadowMap>();
  map->directional_ = directional;
  map->towards_light_ = glm::normalize(towards_light);
  map->position_ = position;
  map->size_ = size;
  const glm::dvec3 c = bounds.empty() ? glm::dvec3(0) : bounds.center();
  const double r = std::max(bounds.empty() ? 1.0 : bounds.radius(), 1e-9);
  // Float positions carry a relative error of about 1e-7 of their magnitude.
  map->epsilon_ = 1e-5 * (r + glm::length(c));
  // A little more than the bounding sphere, so the 2 x 2 lookups near its rim stay inside.
  const double widen = 1.0 + 4.0 / size;
  if (directional) {
    ShadowFace face;
    const glm::dvec3 l = map->towards_light_;
    face.view = glm::lookAtRH(c + l * (2 * r), c, up_for(l));
    face.near_plane = 0.99 * r;
    face.far_plane = 3.01 * r;
    face.half_width = r * widen;
    const mat4 proj = glm::orthoRH_ZO(-face.half_width, face.half_width, -face.half_width, face.half_width,
                                      face.near_plane, face.far_plane);
    face.view_proj = proj * face.view;
    map->faces_.push_back(std::move(face));
  } else {
    const double d = glm::length(c - position);
    if (d > 1.25 * r) {
      // Outside the bounding sphere: one frustum just holding it.
      ShadowFace face;
      const glm::dvec3 dir = (c - position) / d;
      face.view = glm::lookAtRH(position, c, up_for(dir));
      face.tan_half = std::tan(std::asin(r / d)) * widen;
      face.near_plane = std::max(d - 1.01 * r, 1e-4 * d);
      face.far_plane = d + 1.01 * r;
      map->faces_.push_back(std::move(face));
    } else {
      // Inside or near: a cube map, faces +x -x +y -y +z -z (slightly wider than 90 degrees).
      const glm::dvec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
      for (const auto& a : axes) {
        ShadowFace face;
        face.view = glm::lookAtRH(position, position + a, up_for(a));
        face.tan_half = widen;
        face.near_plane = 1e-3 * r;
        face.far_plane = d + 1.01 * r;
        map->faces_.push_back(std::move(face));
      }
    }
    for (auto& face : map->faces_) {
      const mat4 proj = glm::perspectiveRH_ZO(2 * std::atan(face.tan_half), 1.0, face.near_plane, face.far_plane);
      face.view_proj = proj * face.view;
    }
  }
  std::vector<Caster> casters;
  std::uint32_t prims = 0;
  for (std::size_t i = 0; i < meshes.size(); ++i) {
    const Mesh* m = meshes[i];
    const float through = i < transmittance.size() ? transmittance[i] : 0.0f;
    if (!m || m->triangles.empty() || through >= 1.0f) continue;
    casters.push_back({m, prims, std::max(through, 0.0f)});
    prims += std::uint32_t(m->triangles.size());
  }
  for (auto& face : map->faces_) {
    if (casters.empty()) face.depth.assign(std::size_t(size) * size, std::numeric_limits<float>::infinity());
    else draw_face(face, casters, prims, size, threads);
  }
  return map;
}

float ShadowMap::visibility(const glm::vec3& pf, const glm::vec3& nf) const noexcept {
  const glm::dvec3 p(pf), n(nf);
  std::size_t k = 0;
  glm::dvec3 to_light = towards_light_;
  if (!directional_) {
    const glm::dvec3 d = p - position_;
    const double len = glm::length(d);
    if (!(len > 0)) return 1.0f;
    to_light = -d / len;
    if (faces_.size() == 6) {
      // The face of the cube the direction from the light falls on: its largest component.
      const glm::dvec3 a = glm::abs(d);
      k = a.x >= a.y && a.x >= a.z ? (d.x >= 0 ? 0 : 1) : a.y >= a.z ? (d.y >= 0 ? 2 : 3) : (d.z >= 0 ? 4 : 5);
    }
  }
  const ShadowFace& face = faces_[k];
  const glm::dvec3 v = glm::dvec3(face.view * glm::dvec4(p, 1.0));
  const double dist = -v.z;
  if (!(dist > 0)) return 1.0f;
  const bool perspective = face.tan_half > 0;
  const double half = perspective ? dist * face.tan_half : face.half_width;
  const double texel = 2 * half / size_;  // world size of a texel at p
  // Slope-scaled bias: a plane tilted by theta from the light changes depth by texel * tan(theta)
  // per texel, and the 2 x 2 lookup reaches up to sqrt(2) texels away; plus one texel for
  // curved surfaces between their vertices and the depth precision of the map.
  const double cos_t = std::max(0.1, std::abs(glm::dot(n, to_light)));
  const double tan_t = std::sqrt(std::max(0.0, 1 - cos_t * cos_t)) / cos_t;
  double precision = 0;
  if (perspective) precision = dist * dist * (face.far_plane - face.near_plane) / (face.far_plane * face.near_plane) * 2.4e-7;
  const double bias = epsilon_ + precision + texel * (1.0 + 1.5 * tan_t);
  const double depth = dist - bias;
  // Texel coordinates, centres at whole numbers.
  const double u = (v.x / half * 0.5 + 0.5) * size_ - 0.5;
  const double w = (0.5 - v.y / half * 0.5) * size_ - 0.5;
  const double fu = std::floor(u), fw = std::floor(w);
  const double au = u - fu, aw = w - fw;
  const int i0 = int(fu), j0 = int(fw);
  double lit = 0;
  int count = 0;
  float through = 1.0f;  // the texels' transmittance while they all agree
  bool same = true;
  const bool layered = !face.layer_start.empty();
  for (int dj = 0; dj < 2; ++dj)
    for (int di = 0; di < 2; ++di) {
      const int i = std::clamp(i0 + di, 0, size_ - 1), j = std::clamp(j0 + dj, 0, size_ - 1);
      const std::size_t texel = std::size_t(j) * size_ + i;
      if (double(face.depth[texel]) < depth) continue;
      const double weight = (di ? au : 1 - au) * (dj ? aw : 1 - aw);
      if (!layered) {
        lit += weight;
      } else {
        const float t = layers_transmittance(face, texel, depth);
        if (count == 0) through = t;
        same &= t == through;
        lit += weight * double(t);
      }
      ++count;
    }
  // Exactly 0 or the transmittance away from shadow edges, whatever the rounding of the weights.
  return count == 4 && same ? through : count == 0 ? 0.0f : float(lit);
}

}  // namespace r3d
