#include "r3d/shading/lighting_batch.h"

#include "r3d/core/simd_clones.h"

#include <algorithm>
#include <cmath>

namespace r3d {

void LightingBatch::reserve(std::size_t n) {
  for (auto* v : {&px, &py, &pz, &pw, &nx, &ny, &nz, &r, &g, &b,
                  &vx, &vy, &vz, &spec_base, &spec, &squares, &vis})
    if (v->size() < n) v->resize(n);
}

namespace {

// Each loop below is a plain element-wise loop over restrict pointers, which GCC vectorizes.

// Divides positions by their weight and normalises normals.
R3D_CLONES void finish_inputs(std::size_t n, float* __restrict px, float* __restrict py,
                              float* __restrict pz, const float* __restrict pw, float* __restrict nx,
                              float* __restrict ny, float* __restrict nz) {
  for (std::size_t i = 0; i < n; ++i) {
    const float inv_w = 1.0f / pw[i];
    px[i] *= inv_w;
    py[i] *= inv_w;
    pz[i] *= inv_w;
    const float inv = 1.0f / std::sqrt(nx[i] * nx[i] + ny[i] * ny[i] + nz[i] * nz[i]);
    nx[i] *= inv;
    ny[i] *= inv;
    nz[i] *= inv;
  }
}

R3D_CLONES void view_vectors(std::size_t n, const float* __restrict px, const float* __restrict py,
                             const float* __restrict pz, float* __restrict vx, float* __restrict vy,
                             float* __restrict vz, float ex, float ey, float ez) {
  for (std::size_t i = 0; i < n; ++i) {
    const float x = ex - px[i], y = ey - py[i], z = ez - pz[i];
    const float inv = 1.0f / std::sqrt(x * x + y * y + z * z);
    vx[i] = x * inv;
    vy[i] = y * inv;
    vz[i] = z * inv;
  }
}

R3D_CLONES void ambient(std::size_t n, float* __restrict r, float* __restrict g, float* __restrict b,
                        float ar, float ag, float ab) {
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = ar;
    g[i] = ag;
    b[i] = ab;
  }
}

// Diffuse term added; spec_base gets N.H where the light reaches the surface, else 0.
R3D_CLONES void directional(std::size_t n, const float* __restrict nx, const float* __restrict ny,
                            const float* __restrict nz, const float* __restrict vx,
                            const float* __restrict vy, const float* __restrict vz,
                            float* __restrict r, float* __restrict g, float* __restrict b,
                            float* __restrict spec_base, const float* __restrict vis, float lx, float ly,
                            float lz, float er, float eg, float eb, float kd, float cr, float cg, float cb) {
  for (std::size_t i = 0; i < n; ++i) {
    const float ndotl = nx[i] * lx + ny[i] * ly + nz[i] * lz;
    const float lit = ndotl > 0.0f ? ndotl : 0.0f;
    // vis is 1 without a shadow map, and x * 1 is exactly x: the same bytes as before.
    const float d = kd * lit * vis[i];
    r[i] += er * (d * cr);
    g[i] += eg * (d * cg);
    b[i] += eb * (d * cb);
    const float hx = lx + vx[i], hy = ly + vy[i], hz = lz + vz[i];
    const float inv = 1.0f / std::sqrt(hx * hx + hy * hy + hz * hz);
    const float ndoth = (nx[i] * hx + ny[i] * hy + nz[i] * hz) * inv;
    // `&` rather than `&&`: no branch, so the loop vectorizes.
    spec_base[i] = ((ndotl > 0.0f) & (ndoth > 0.0f)) ? ndoth : 0.0f;
  }
}

// spec = base^e by repeated squaring over the bits of the whole exponent e, in the same order
// of multiplications as specular_power (lighting.h).
R3D_CLONES void power(std::size_t n, const float* __restrict base, float* __restrict out,
                      float* __restrict s, int e) {
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = 1.0f;
    s[i] = base[i];
  }
  for (int bits = e; bits; bits >>= 1) {
    if (bits & 1)
      for (std::size_t i = 0; i < n; ++i) out[i] *= s[i];
    for (std::size_t i = 0; i < n; ++i) s[i] *= s[i];
  }
}

R3D_CLONES void add_specular(std::size_t n, const float* __restrict spec, const float* __restrict vis,
                             float* __restrict r, float* __restrict g, float* __restrict b, float er,
                             float eg, float eb, float ks) {
  for (std::size_t i = 0; i < n; ++i) {
    const float s = ks * spec[i] * vis[i];
    r[i] += er * s;
    g[i] += eg * s;
    b[i] += eb * s;
  }
}

}  // namespace

void light_batch(LightingBatch& bt, std::size_t begin, std::size_t end, const Material& m,
                 const std::vector<ShadingLight>& lights, bool perspective, const glm::vec3& eye,
                 const glm::vec3& view_dir) {
  if (end <= begin) return;
  const std::size_t n = end - begin;
  const auto at = [begin](std::vector<float>& v) { return v.data() + begin; };
  finish_inputs(n, at(bt.px), at(bt.py), at(bt.pz), at(bt.pw), at(bt.nx), at(bt.ny), at(bt.nz));
  if (perspective) {
    view_vectors(n, at(bt.px), at(bt.py), at(bt.pz), at(bt.vx), at(bt.vy), at(bt.vz), eye.x, eye.y, eye.z);
  } else {
    std::fill_n(at(bt.vx), n, view_dir.x);
    std::fill_n(at(bt.vy), n, view_dir.y);
    std::fill_n(at(bt.vz), n, view_dir.z);
  }
  const glm::vec3 c(m.color);
  ambient(n, at(bt.r), at(bt.g), at(bt.b), m.ambient * c.r, m.ambient * c.g, m.ambient * c.b);
  const int whole = int(m.shininess);
  const bool is_whole = float(whole) == m.shininess && whole >= 0 && whole <= 1024;
  for (const auto& l : lights) {
    const glm::vec3 e = l.radiance;
    float* vis = at(bt.vis);
    if (l.shadow) {
      for (std::size_t i = begin; i < end; ++i)
        bt.vis[i] = l.shadow->visibility({bt.px[i], bt.py[i], bt.pz[i]}, {bt.nx[i], bt.ny[i], bt.nz[i]});
    } else {
      std::fill_n(vis, n, 1.0f);
    }
    if (l.directional) {
      directional(n, at(bt.nx), at(bt.ny), at(bt.nz), at(bt.vx), at(bt.vy), at(bt.vz), at(bt.r), at(bt.g),
                  at(bt.b), at(bt.spec_base), vis, l.direction.x, l.direction.y, l.direction.z, e.r, e.g, e.b,
                  m.diffuse, c.r, c.g, c.b);
      if (m.specular <= 0.0f) continue;
      if (is_whole) power(n, at(bt.spec_base), at(bt.spec), at(bt.squares), whole);
      else for (std::size_t i = begin; i < end; ++i) bt.spec[i] = specular_power(bt.spec_base[i], m.shininess);
      add_specular(n, at(bt.spec), vis, at(bt.r), at(bt.g), at(bt.b), e.r, e.g, e.b, m.specular);
    } else {
      // Point lights: the light direction varies per point; the scalar model does it.
      Material diffuse_specular = m;
      diffuse_specular.ambient = 0.0f;
      const std::vector<ShadingLight> one{l};
      for (std::size_t i = begin; i < end; ++i) {
        const glm::vec3 rgb = bt.vis[i] * shade_point(diffuse_specular, one, {bt.px[i], bt.py[i], bt.pz[i]},
                                                      {bt.nx[i], bt.ny[i], bt.nz[i]}, {bt.vx[i], bt.vy[i], bt.vz[i]});
        bt.r[i] += rgb.r;
        bt.g[i] += rgb.g;
        bt.b[i] += rgb.b;
      }
    }
  }
}

}  // namespace r3d
