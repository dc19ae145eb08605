#include "r3d/modeling/deform.h"

#include "r3d/math/saturate.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace r3d {
namespace {

using EdgeKey = std::pair<std::uint32_t, std::uint32_t>;
EdgeKey key(std::uint32_t a, std::uint32_t b) { return a < b ? EdgeKey{a, b} : EdgeKey{b, a}; }

// Cuts a triangle at its marked edges' midpoints, the longest marked edge first; each half keeps
// the other marked edges, so neighbours that share an edge cut it at the same vertex. The
// marking always includes a marked triangle's longest edge, which makes this Rivara's
// longest-edge bisection: angles stay bounded away from zero however often it is repeated.
void emit(std::uint32_t a, std::uint32_t b, std::uint32_t c, const Mesh& m,
          const std::map<EdgeKey, std::uint32_t>& mid, std::vector<uvec3>& out) {
  const std::uint32_t v[3] = {a, b, c};
  int best = -1;
  double longest = -1;
  std::uint32_t at = 0;
  for (int k = 0; k < 3; ++k) {
    auto it = mid.find(key(v[k], v[(k + 1) % 3]));
    if (it == mid.end()) continue;
    const double len = glm::length(m.positions[v[k]] - m.positions[v[(k + 1) % 3]]);
    if (len > longest) {
      longest = len;
      best = k;
      at = it->second;
    }
  }
  if (best < 0) {
    out.push_back({a, b, c});
    return;
  }
  const std::uint32_t p = v[best], q = v[(best + 1) % 3], r = v[(best + 2) % 3];
  emit(p, at, r, m, mid, out);
  emit(at, q, r, m, mid, out);
}

// The index (0..2) of the triangle's longest edge (k -> k+1).
int longest_edge(const Mesh& m, const uvec3& t) {
  int best = 0;
  double longest = -1;
  for (int k = 0; k < 3; ++k) {
    const double len = glm::length(m.positions[t[k]] - m.positions[t[(k + 1) % 3]]);
    if (len > longest) {
      longest = len;
      best = k;
    }
  }
  return best;
}

struct AxisFrame {
  int a, b, c;  // the axis and the two others in cyclic order (right-handed)
  double lo, hi;
};

vec3 apply(const Deformation& d, const AxisFrame& f, vec3 p) {
  const double length = f.hi - f.lo;
  const double t = length > 0 ? (p[f.a] - f.lo) / length : 0.0;
  switch (d.kind) {
    case Deformation::Kind::twist: {
      const double th = radians(d.angle) * t, cs = std::cos(th), sn = std::sin(th);
      const double x = p[f.b], y = p[f.c];
      p[f.b] = cs * x - sn * y;
      p[f.c] = sn * x + cs * y;
      return p;
    }
    case Deformation::Kind::taper:
      p[f.b] *= 1 + (d.scale.x - 1) * t;
      p[f.c] *= 1 + (d.scale.y - 1) * t;
      return p;
    case Deformation::Kind::bend: {
      const double total = radians(d.angle);
      if (total == 0 || length <= 0) return p;
      // The axis line becomes an arc of radius R about the line b = R at the bottom.
      const double r = length / total, phi = total * t, dist = r - p[f.b];
      p[f.b] = r - dist * std::cos(phi);
      p[f.a] = f.lo + dist * std::sin(phi);
      return p;
    }
  }
  return p;
}

}  // namespace

Mesh refine_along_axis(const Mesh& mesh, int axis, double max_extent, double max_length,
                       std::size_t max_triangles) {
  Mesh m = mesh;
  if (!(max_extent > 0)) return m;
  const bool normals = m.has_normals();
  for (int pass = 0; pass < 64; ++pass) {
    // Mark the longest edge of every triangle with an edge too long, then close the marking:
    // a triangle with any marked edge gets its longest edge marked too.
    std::set<EdgeKey> marked;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) {
        const vec3 &p = m.positions[t[k]], &q = m.positions[t[(k + 1) % 3]];
        if (std::fabs(p[axis] - q[axis]) > max_extent || glm::length(p - q) > max_length) {
          const int e = longest_edge(m, t);
          marked.insert(key(t[e], t[(e + 1) % 3]));
          break;
        }
      }
    if (marked.empty()) break;
    for (bool grew = true; grew;) {
      grew = false;
      for (const auto& t : m.triangles) {
        const int e = longest_edge(m, t);
        const EdgeKey l = key(t[e], t[(e + 1) % 3]);
        if (marked.count(l)) continue;
        for (int k = 0; k < 3; ++k)
          if (marked.count(key(t[k], t[(k + 1) % 3]))) {
            marked.insert(l);
            grew = true;
            break;
          }
      }
    }
    std::map<EdgeKey, std::uint32_t> mid;
    for (const EdgeKey& e : marked) {
      mid.emplace(e, std::uint32_t(m.positions.size()));
      m.positions.push_back((m.positions[e.first] + m.positions[e.second]) * 0.5);
      if (normals) {
        const vec3 n = m.normals[e.first] + m.normals[e.second];
        m.normals.push_back(glm::length(n) > 0 ? glm::normalize(n) : m.normals[e.first]);
      }
    }
    // Each split edge adds two triangles (one on each side); stop before memory runs out.
    if (m.triangles.size() + 2 * mid.size() > max_triangles)
      throw std::length_error("refining the mesh would make more than " + std::to_string(max_triangles) +
                              " triangles");
    std::vector<uvec3> out;
    for (const auto& t : m.triangles) emit(t.x, t.y, t.z, m, mid, out);
    m.triangles = std::move(out);
  }
  return m;
}

Mesh deform(const Mesh& mesh, const Deformation& d, std::size_t max_triangles) {
  if (mesh.positions.empty()) return mesh;
  AxisFrame f{d.axis, (d.axis + 1) % 3, (d.axis + 2) % 3, 0, 0};
  const Bounds b = mesh.bounds();
  f.lo = b.min[f.a];
  f.hi = b.max[f.a];
  int slices = d.slices;
  if (slices <= 0)
    slices = d.kind == Deformation::Kind::taper ? 16 : std::max(1, saturate<int>(std::ceil(std::fabs(d.angle) / 5.0)));
  const double slice = (f.hi - f.lo) / slices * (1 + 1e-9);
  Mesh m = refine_along_axis(mesh, f.a, slice, std::max(slice, glm::length(b.size()) / 64), max_triangles);
  const double eps = 1e-6 * (1 + glm::length(b.size()));
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const vec3 p = m.positions[i];
    if (m.has_normals()) {
      // Normals transform by the inverse transpose of the map's Jacobian (central differences).
      mat3 jac;
      for (int k = 0; k < 3; ++k) {
        vec3 e(0);
        e[k] = eps;
        jac[k] = (apply(d, f, p + e) - apply(d, f, p - e)) / (2 * eps);
      }
      const vec3 n = glm::transpose(glm::inverse(jac)) * m.normals[i];
      if (glm::length(n) > 0) m.normals[i] = glm::normalize(n);
    }
    m.positions[i] = apply(d, f, p);
  }
  return m;
}

}  // namespace r3d
