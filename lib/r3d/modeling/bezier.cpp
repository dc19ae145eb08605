#include "r3d/modeling/bezier.h"

#include "r3d/math/saturate.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <unordered_map>

namespace r3d {
namespace {

// de Casteljau in place; a + t*(b - a) keeps coincident control points exactly coincident,
// so a pole of a patch tessellates to one point.
vec3 casteljau(std::vector<vec3> p, double t) {
  if (p.empty()) return vec3(0);
  for (std::size_t n = p.size(); n > 1; --n)
    for (std::size_t i = 0; i + 1 < n; ++i) p[i] = p[i] + t * (p[i + 1] - p[i]);
  return p[0];
}

// Control points of the derivative curve: degree * (P[i+1] - P[i]).
std::vector<vec3> hodograph(const std::vector<vec3>& p) {
  std::vector<vec3> d;
  const double n = double(p.size()) - 1;
  for (std::size_t i = 0; i + 1 < p.size(); ++i) d.push_back(n * (p[i + 1] - p[i]));
  return d;
}

}  // namespace

vec3 bezier_point(const std::vector<vec3>& control, double t) { return casteljau(control, t); }

vec3 bezier_derivative(const std::vector<vec3>& control, double t) {
  return control.size() < 2 ? vec3(0) : casteljau(hodograph(control), t);
}

vec3 bezier_second_derivative(const std::vector<vec3>& control, double t) {
  return control.size() < 3 ? vec3(0) : casteljau(hodograph(hodograph(control)), t);
}

std::vector<vec3> bezier_curve(const std::vector<vec3>& control, int steps) {
  std::vector<vec3> out;
  if (control.empty()) return out;
  if (steps < 1) steps = 1;
  for (int i = 0; i <= steps; ++i) out.push_back(casteljau(control, double(i) / steps));
  // Exact end points whatever the rounding inside.
  out.front() = control.front();
  out.back() = control.back();
  return out;
}

std::vector<vec3> bezier_spline_controls(const std::vector<vec3>& control, int degree, int continuity) {
  if (degree < 1) throw std::invalid_argument("degree must be at least 1");
  if (control.size() < std::size_t(degree) + 1 || (control.size() - 1) % degree != 0)
    throw std::invalid_argument("a chain of degree-" + std::to_string(degree) + " segments needs " +
                                std::to_string(degree) + "*k+1 points, not " + std::to_string(control.size()));
  if (continuity < 0 || continuity > 2) throw std::invalid_argument("continuity must be 0, 1 or 2");
  std::vector<vec3> c = control;
  const std::size_t segments = (c.size() - 1) / degree, d = std::size_t(degree);
  if (continuity == 1) {
    if (degree < 2) throw std::invalid_argument("continuity=1 needs degree 2 or more (straight segments have no handles)");
    for (std::size_t k = 1; k < segments; ++k) {
      const std::size_t j = k * d;
      if (degree == 2) {
        c[j + 1] = 2.0 * c[j] - c[j - 1];  // the only handle of the next segment
      } else {
        const vec3 half = (c[j + 1] - c[j - 1]) * 0.5;
        c[j - 1] = c[j] - half;
        c[j + 1] = c[j] + half;
      }
    }
  } else if (continuity == 2) {
    if (degree != 3) throw std::invalid_argument("continuity=2 needs degree=3 (cubic segments)");
    // Tangents D_i at the joins of a cubic spline with unit parameter steps:
    // D_{i-1} + 4 D_i + D_{i+1} = 3 (J_{i+1} - J_{i-1}), D_0 and D_K from the end handles.
    const std::size_t k = segments;
    std::vector<vec3> D(k + 1), rhs(k + 1);
    std::vector<double> diag(k + 1, 4.0);
    D[0] = 3.0 * (c[1] - c[0]);
    D[k] = 3.0 * (c[3 * k] - c[3 * k - 1]);
    if (k >= 2) {
      for (std::size_t i = 1; i < k; ++i) rhs[i] = 3.0 * (c[3 * (i + 1)] - c[3 * (i - 1)]);
      rhs[1] -= D[0];
      rhs[k - 1] -= D[k];
      // Thomas algorithm (sub- and super-diagonal 1): forward elimination, back substitution.
      for (std::size_t i = 2; i < k; ++i) {
        const double w = 1.0 / diag[i - 1];
        diag[i] -= w;
        rhs[i] -= w * rhs[i - 1];
      }
      D[k - 1] = rhs[k - 1] / diag[k - 1];
      for (std::size_t i = k - 1; i-- > 1;) D[i] = (rhs[i] - D[i + 1]) / diag[i];
    }
    for (std::size_t i = 1; i < k; ++i) {
      c[3 * i - 1] = c[3 * i] - D[i] / 3.0;
      c[3 * i + 1] = c[3 * i] + D[i] / 3.0;
    }
  }
  return c;
}

std::vector<vec3> bezier_spline(const std::vector<vec3>& control, int degree, int continuity, int steps) {
  const std::vector<vec3> c = bezier_spline_controls(control, degree, continuity);
  std::vector<vec3> out;
  for (std::size_t s = 0; s + 1 < c.size(); s += std::size_t(degree)) {
    const std::vector<vec3> seg(c.begin() + s, c.begin() + s + degree + 1);
    const std::vector<vec3> pts = bezier_curve(seg, steps);
    out.insert(out.end(), pts.begin() + (out.empty() ? 0 : 1), pts.end());
  }
  return out;
}

// ---- patches ----

namespace {

// The curve in u at parameter v: each row evaluated at v.
std::vector<vec3> curve_in_u(const BezierPatch& p, double v) {
  std::vector<vec3> c;
  for (const auto& row : p.grid) c.push_back(casteljau(row, v));
  return c;
}

std::vector<vec3> curve_in_v(const BezierPatch& p, double u) {
  std::vector<vec3> c;
  const std::size_t n = p.grid.empty() ? 0 : p.grid[0].size();
  std::vector<vec3> column(p.grid.size());
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < p.grid.size(); ++i) column[i] = p.grid[i][j];
    c.push_back(casteljau(column, u));
  }
  return c;
}

double patch_size(const BezierPatch& p) {
  Bounds b;
  for (const auto& row : p.grid)
    for (const auto& q : row) b.add(q);
  return b.empty() ? 0.0 : glm::length(b.size());
}

}  // namespace

vec3 BezierPatch::point(double u, double v) const { return casteljau(curve_in_u(*this, v), u); }
vec3 BezierPatch::du(double u, double v) const { return bezier_derivative(curve_in_u(*this, v), u); }
vec3 BezierPatch::dv(double u, double v) const { return bezier_derivative(curve_in_v(*this, u), v); }

vec3 BezierPatch::normal(double u, double v) const {
  const double size = patch_size(*this);
  vec3 n = glm::cross(du(u, v), dv(u, v));
  // At a pole one partial derivative vanishes; the normal there is the limit from inside,
  // taken a tiny step towards the patch's centre (the tangent plane turns continuously).
  for (double step = 1e-6; glm::length(n) <= 1e-10 * size * size && step < 0.1; step *= 10) {
    const double u2 = u + (0.5 - u) * step, v2 = v + (0.5 - v) * step;
    n = glm::cross(du(u2, v2), dv(u2, v2));
  }
  const double len = glm::length(n);
  return len > 0 ? n / len : vec3(0, 0, 1);
}

Mesh tessellate_patch(const BezierPatch& patch, int steps_u, int steps_v) {
  Mesh m;
  if (patch.grid.size() < 2 || patch.grid[0].size() < 2) return m;
  steps_u = std::max(1, steps_u);
  steps_v = std::max(1, steps_v);
  for (int i = 0; i <= steps_u; ++i)
    for (int j = 0; j <= steps_v; ++j) {
      const double u = double(i) / steps_u, v = double(j) / steps_v;
      m.positions.push_back(patch.point(u, v));
      m.normals.push_back(patch.normal(u, v));
    }
  const double size = patch_size(patch), tiny = 1e-12 * size * size;
  auto id = [&](int i, int j) { return std::uint32_t(i * (steps_v + 1) + j); };
  auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const vec3 n = glm::cross(m.positions[b] - m.positions[a], m.positions[c] - m.positions[a]);
    if (glm::length(n) > tiny) m.triangles.push_back({a, b, c});
  };
  for (int i = 0; i < steps_u; ++i)
    for (int j = 0; j < steps_v; ++j) {
      // (u, v) is right-handed about dS/du x dS/dv: +u, then +v is counter-clockwise.
      const std::uint32_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      add(a, b, c);
      add(a, c, d);
    }
  return m;
}

Mesh weld_vertices(const Mesh& mesh, double tolerance) {
  struct CellHash {
    std::size_t operator()(const glm::i64vec3& c) const {
      return std::size_t(c.x) * 73856093u ^ std::size_t(c.y) * 19349663u ^ std::size_t(c.z) * 83492791u;
    }
  };
  const bool normals = mesh.has_normals();
  const double same_normal = std::cos(radians(2.5));
  std::unordered_map<glm::i64vec3, std::vector<std::uint32_t>, CellHash> cells;  // -> output vertices
  Mesh out;
  std::vector<std::uint32_t> remap(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const vec3& p = mesh.positions[i];
    const glm::i64vec3 cell(grid_cell(p.x / tolerance), grid_cell(p.y / tolerance), grid_cell(p.z / tolerance));
    // The first earlier vertex within the tolerance gives the position; a normal match the vertex.
    long at = -1, same = -1;
    for (int dx = -1; dx <= 1 && same < 0; ++dx)
      for (int dy = -1; dy <= 1 && same < 0; ++dy)
        for (int dz = -1; dz <= 1 && same < 0; ++dz) {
          auto it = cells.find(cell + glm::i64vec3(dx, dy, dz));
          if (it == cells.end()) continue;
          for (std::uint32_t k : it->second) {
            if (glm::length(out.positions[k] - p) > tolerance) continue;
            if (at < 0) at = k;
            if (!normals || glm::dot(out.normals[k], mesh.normals[i]) >= same_normal) {
              same = k;
              break;
            }
          }
        }
    if (same >= 0) {
      remap[i] = std::uint32_t(same);
      continue;
    }
    remap[i] = std::uint32_t(out.positions.size());
    out.positions.push_back(at >= 0 ? out.positions[std::size_t(at)] : p);
    if (normals) out.normals.push_back(mesh.normals[i]);
    cells[cell].push_back(remap[i]);
  }
  for (const auto& t : mesh.triangles) {
    const uvec3 r(remap[t.x], remap[t.y], remap[t.z]);
    if (r.x != r.y && r.y != r.z && r.x != r.z) out.triangles.push_back(r);
  }
  return out;
}

}  // namespace r3d
