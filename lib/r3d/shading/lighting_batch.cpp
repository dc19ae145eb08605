#include "r3d/shading/lighting_batch.h"

#include <cmath>

namespace r3d {

void LightingBatch::reserve(std::size_t n) {
  for (auto* v : {&px, &py, &pz, &pw, &nx, &ny, &nz, &cr, &cg, &cb, &ka, &kd, &ks, &shininess, &r, &g, &b,
                  &vx, &vy, &vz, &spec_base, &spec, &squares})
    if (v->size() < n) v->resize(n);
}

namespace {

// Each loop below is a plain element-wise loop over restrict pointers, which GCC vectorizes.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define R3D_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define R3D_CLONES
#endif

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

R3D_CLONES void ambient(std::size_t n, const float* __restrict ka, const float* __restrict cr,
                        const float* __restrict cg, const float* __restrict cb, float* __restrict r,
                        float* __restrict g, float* __restrict b) {
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = ka[i] * cr[i];
    g[i] = ka[i] * cg[i];
    b[i] = ka[i] * cb[i];
  }
}

// Diffuse term added; spec_base gets N.H where the light reaches the surface, else 0.
R3D_CLONES void directional(std::size_t n, const float* __restrict nx, const float* __restrict ny,
                            const float* __restrict nz, const float* __restrict vx,
                            const float* __restrict vy, const float* __restrict vz,
                            const float* __restrict kd, const float* __restrict cr,
                            const float* __restrict cg, const float* __restrict cb,
                            float* __restrict r, float* __restrict g, float* __restrict b,
                            float* __restrict spec_base, float lx, float ly, float lz, float er,
                            float eg, float eb) {
  for (std::size_t i = 0; i < n; ++i) {
    const float ndotl = nx[i] * lx + ny[i] * ly + nz[i] * lz;
    const float lit = ndotl > 0.0f ? ndotl : 0.0f;
    const float d = kd[i] * lit;
    r[i] += er * (d * cr[i]);
    g[i] += eg * (d * cg[i]);
    b[i] += eb * (d * cb[i]);
    const float hx = lx + vx[i], hy = ly + vy[i], hz = lz + vz[i];
    const float inv = 1.0f / std::sqrt(hx * hx + hy * hy + hz * hz);
    const float ndoth = (nx[i] * hx + ny[i] * hy + nz[i] * hz) * inv;
    spec_base[i] = (ndotl > 0.0f && ndoth > 0.0f) ? ndoth : 0.0f;
  }
}

// spec = base^e by repeated squaring over the exponent's bits (whole exponents only).
R3D_CLONES void power(std::size_t n, const float* __restrict base, const float* __restrict e,
                      float* __restrict out, float* __restrict s, int max_exponent) {
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = 1.0f;
    s[i] = base[i];
  }
  for (int bit = 1; bit <= max_exponent; bit <<= 1) {
    for (std::size_t i = 0; i < n; ++i) {
      const bool on = (int(e[i]) & bit) != 0;
      out[i] = on ? out[i] * s[i] : out[i];
      s[i] = s[i] * s[i];
    }
  }
}

R3D_CLONES void add_specular(std::size_t n, const float* __restrict ks, const float* __restrict spec,
                             float* __restrict r, float* __restrict g, float* __restrict b, float er,
                             float eg, float eb) {
  for (std::size_t i = 0; i < n; ++i) {
    const float s = ks[i] * spec[i];
    r[i] += er * s;
    g[i] += eg * s;
    b[i] += eb * s;
  }
}

}  // namespace

void light_batch(LightingBatch& bt, const std::vector<ShadingLight>& lights, bool perspective,
                 const glm::vec3& eye, const glm::vec3& view_dir) {
  const std::size_t n = bt.size;
  if (n == 0) return;
  finish_inputs(n, bt.px.data(), bt.py.data(), bt.pz.data(), bt.pw.data(), bt.nx.data(), bt.ny.data(), bt.nz.data());
  if (perspective) {
    view_vectors(n, bt.px.data(), bt.py.data(), bt.pz.data(), bt.vx.data(), bt.vy.data(), bt.vz.data(),
                 eye.x, eye.y, eye.z);
  } else {
    for (std::size_t i = 0; i < n; ++i) { bt.vx[i] = view_dir.x; bt.vy[i] = view_dir.y; bt.vz[i] = view_dir.z; }
  }
  ambient(n, bt.ka.data(), bt.cr.data(), bt.cg.data(), bt.cb.data(), bt.r.data(), bt.g.data(), bt.b.data());
  int max_exponent = 0;
  bool whole = true;
  for (std::size_t i = 0; i < n; ++i) {
    const float e = bt.shininess[i];
    whole = whole && e == float(int(e)) && e >= 0 && e <= 1024;
    if (e > max_exponent) max_exponent = int(e);
  }
  for (const auto& l : lights) {
    const glm::vec3 e = l.radiance;
    if (l.directional) {
      directional(n, bt.nx.data(), bt.ny.data(), bt.nz.data(), bt.vx.data(), bt.vy.data(), bt.vz.data(),
                  bt.kd.data(), bt.cr.data(), bt.cg.data(), bt.cb.data(), bt.r.data(), bt.g.data(),
                  bt.b.data(), bt.spec_base.data(), l.direction.x, l.direction.y, l.direction.z, e.r, e.g, e.b);
      if (whole) power(n, bt.spec_base.data(), bt.shininess.data(), bt.spec.data(), bt.squares.data(), max_exponent);
      else for (std::size_t i = 0; i < n; ++i) bt.spec[i] = specular_power(bt.spec_base[i], bt.shininess[i]);
      add_specular(n, bt.ks.data(), bt.spec.data(), bt.r.data(), bt.g.data(), bt.b.data(), e.r, e.g, e.b);
    } else {
      // Point lights: the light direction varies per point; the scalar model is exact enough.
      for (std::size_t i = 0; i < n; ++i) {
        Material m;
        m.color = glm::vec4(bt.cr[i], bt.cg[i], bt.cb[i], 1.0f);
        m.ambient = 0.0f;
        m.diffuse = bt.kd[i];
        m.specular = bt.ks[i];
        m.shininess = bt.shininess[i];
        const glm::vec3 c = shade_point(m, {l}, {bt.px[i], bt.py[i], bt.pz[i]}, {bt.nx[i], bt.ny[i], bt.nz[i]},
                                        {bt.vx[i], bt.vy[i], bt.vz[i]});
        bt.r[i] += c.r;
        bt.g[i] += c.g;
        bt.b[i] += c.b;
      }
    }
  }
}

}  // namespace r3d
