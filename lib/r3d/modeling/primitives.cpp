// OpenSCAD 2021.01's primitives, vertex for vertex (shared OPENSCAD.md). Matching the vertices
// exactly (not just the counts) is what lets volumes agree with OpenSCAD's to rounding.
#include "r3d/modeling/primitives.h"

#include "r3d/core/cancel.h"
#include "r3d/core/error.h"
#include "r3d/math/degree_trig.h"
#include "r3d/math/saturate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>

namespace r3d {
namespace {

// OpenSCAD's GRID_FINE: radii below it give the minimum of 3 fragments.
constexpr double kGridFine = 0.00000095367431640625;

// OpenSCAD's generate_circle: n points at 360*j/n degrees from +x, counter-clockwise.
std::vector<vec2> circle_points(double r, int n) {
  std::vector<vec2> pts(n);
  for (int j = 0; j < n; ++j) {
    const double phi = (360.0 * j) / n;
    pts[j] = vec2(r * cos_degrees(phi), r * sin_degrees(phi));
  }
  return pts;
}

}  // namespace

std::vector<vec2> circle_outline(double r, int n) { return circle_points(r, n); }

namespace {

std::uint32_t add_vertex(Mesh& m, const vec3& p) {
  m.positions.push_back(p);
  return static_cast<std::uint32_t>(m.positions.size() - 1);
}

// A convex polygon (counter-clockwise from outside) as a fan from its first corner.
void add_fan(Mesh& m, const std::vector<std::uint32_t>& poly) {
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) m.triangles.push_back({poly[0], poly[k], poly[k + 1]});
}

// ---- polygon triangulation for polyhedron faces ----

// Twice the signed area of a 2D polygon (positive when counter-clockwise).
double signed_area2(const std::vector<vec2>& p, const std::vector<int>& idx) {
  double a = 0;
  for (std::size_t i = 0, n = idx.size(); i < n; ++i) {
    const vec2& u = p[idx[i]];
    const vec2& v = p[idx[(i + 1) % n]];
    a += u.x * v.y - v.x * u.y;
  }
  return a;
}

double cross2(const vec2& o, const vec2& a, const vec2& b) {
  return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

// True when q lies inside or on the counter-clockwise triangle (a, b, c).
bool in_triangle(const vec2& q, const vec2& a, const vec2& b, const vec2& c) {
  return cross2(a, b, q) >= 0 && cross2(b, c, q) >= 0 && cross2(c, a, q) >= 0;
}

// Ear clipping of a simple polygon given counter-clockwise in 2D; appends triangles of local
// indices (counter-clockwise). Works for non-convex faces; collinear corners are clipped as
// zero-area ears only when nothing better is left, so they do not leave slivers behind.
void ear_clip(const std::vector<vec2>& p, std::vector<int> ring, std::vector<std::array<int, 3>>& out) {
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    int best = -1;
    for (int pass = 0; pass < 2 && best < 0; ++pass) {
      for (std::size_t i = 0; i < n; ++i) {
        const int a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
        const double turn = cross2(p[a], p[b], p[c]);
        // Pass 0: strictly convex ears only; pass 1 also accepts flat corners.
        if (pass == 0 ? !(turn > 0) : turn < 0) continue;
        bool empty = true;
        if (turn > 0) {
          for (std::size_t k = 0; k < n && empty; ++k) {
            const int q = ring[k];
            if (q == a || q == b || q == c) continue;
            if (p[q] == p[a] || p[q] == p[b] || p[q] == p[c]) continue;
            if (in_triangle(p[q], p[a], p[b], p[c])) empty = false;
          }
        }
        if (empty) {
          best = static_cast<int>(i);
          break;
        }
      }
    }
    // Numerically hopeless (self-overlapping outline): clip anything rather than loop forever.
    if (best < 0) best = 0;
    const std::size_t i = static_cast<std::size_t>(best);
    const int a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
    if (cross2(p[a], p[b], p[c]) != 0) out.push_back({a, b, c});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (ring.size() == 3 && cross2(p[ring[0]], p[ring[1]], p[ring[2]]) != 0) out.push_back({ring[0], ring[1], ring[2]});
}

}  // namespace

int circle_fragments(double r, const Resolution& res) {
  if (r < kGridFine || std::isinf(res.fn) || std::isnan(res.fn)) return 3;
  if (res.fn > 0.0) return saturate<int>(res.fn >= 3 ? res.fn : 3);
  // OpenSCAD clamps $fa and $fs to 0.01 (with a warning) before they get here.
  const double fa = std::max(res.fa, 0.01), fs = std::max(res.fs, 0.01);
  return saturate<int>(std::ceil(std::fmax(std::fmin(360.0 / fa, r * 2 * kPi / fs), 5)));
}

Mesh make_cube(const vec3& size, bool center) {
  Mesh m;
  if (!(size.x > 0 && size.y > 0 && size.z > 0) || std::isinf(size.x) || std::isinf(size.y) || std::isinf(size.z))
    return m;
  const vec3 lo = center ? -size / 2.0 : vec3(0), hi = center ? size / 2.0 : size;
  // Corner i: x = hi when bit 0 is set, y bit 1, z bit 2.
  for (int i = 0; i < 8; ++i)
    m.positions.push_back(vec3((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z));
  // OpenSCAD's six quads (top, bottom, y=lo, x=hi, y=hi, x=lo), counter-clockwise from outside.
  const std::vector<std::vector<std::uint32_t>> quads = {
      {4, 5, 7, 6}, {2, 3, 1, 0}, {0, 1, 5, 4}, {1, 3, 7, 5}, {3, 2, 6, 7}, {2, 0, 4, 6}};
  for (const auto& q : quads) add_fan(m, q);
  return m;
}

Mesh make_sphere(double r, const Resolution& res) {
  Mesh m;
  if (!(r > 0) || std::isinf(r)) return m;
  const int n = circle_fragments(r, res);
  const int rings = (n + 1) / 2;
  // Ring i at polar angle 180*(i+0.5)/rings from +z; no pole vertices. Vertex = i*n + j.
  for (int i = 0; i < rings; ++i) {
    const double phi = (180.0 * (i + 0.5)) / rings;
    const double rr = r * sin_degrees(phi), z = r * cos_degrees(phi);
    for (const vec2& p : circle_points(rr, n)) m.positions.push_back(vec3(p, z));
  }
  auto v = [n](int ring, int j) { return static_cast<std::uint32_t>(ring * n + (j % n)); };
  // Top cap: ring 0 seen from +z is counter-clockwise.
  std::vector<std::uint32_t> cap;
  for (int j = 0; j < n; ++j) cap.push_back(v(0, j));
  add_fan(m, cap);
  // Bands: OpenSCAD's merge walk between two rings of equal size alternates a triangle with
  // two lower-ring corners and one with two upper-ring corners, in this order.
  for (int i = 0; i + 1 < rings; ++i) {
    if (i % 64 == 0) check_cancelled();
    int a = 0, b = 0;  // positions on the upper ring (i) and the lower ring (i + 1)
    while (a < n || b < n) {
      const bool take_upper = b >= n || (a < n && static_cast<double>(a) / n < static_cast<double>(b) / n);
      if (take_upper) {
        m.triangles.push_back({v(i + 1, b), v(i, a + 1), v(i, a)});
        ++a;
      } else {
        m.triangles.push_back({v(i + 1, b), v(i + 1, b + 1), v(i, a)});
        ++b;
      }
    }
  }
  // Bottom cap: reversed so it is counter-clockwise seen from -z.
  cap.clear();
  for (int j = n - 1; j >= 0; --j) cap.push_back(v(rings - 1, j));
  add_fan(m, cap);
  return m;
}

Mesh make_cylinder(double h, double r1, double r2, bool center, const Resolution& res) {
  Mesh m;
  if (!(h > 0) || std::isinf(h) || !(r1 >= 0) || !(r2 >= 0) || !(r1 > 0 || r2 > 0) || std::isinf(r1) ||
      std::isinf(r2))
    return m;
  const int n = circle_fragments(std::fmax(r1, r2), res);
  const double z1 = center ? -h / 2 : 0.0, z2 = center ? h / 2 : h;
  // A zero radius is a single apex vertex (OpenSCAD emits n coincident points, merged later).
  std::vector<std::uint32_t> bottom, top;
  if (r1 > 0) {
    for (const vec2& p : circle_points(r1, n)) bottom.push_back(add_vertex(m, vec3(p, z1)));
  } else {
    bottom.assign(n, add_vertex(m, vec3(0, 0, z1)));
  }
  if (r2 > 0) {
    for (const vec2& p : circle_points(r2, n)) top.push_back(add_vertex(m, vec3(p, z2)));
  } else {
    top.assign(n, add_vertex(m, vec3(0, 0, z2)));
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    if (r1 == r2) {
      // The side quad (b[j], t[j], t[i], b[i]) as OpenSCAD orders it.
      add_fan(m, {bottom[j], top[j], top[i], bottom[i]});
    } else {
      if (r1 > 0) m.triangles.push_back({bottom[j], top[i], bottom[i]});
      if (r2 > 0) m.triangles.push_back({bottom[j], top[j], top[i]});
    }
  }
  if (r1 > 0) add_fan(m, std::vector<std::uint32_t>(bottom.rbegin(), bottom.rend()));
  if (r2 > 0) add_fan(m, top);
  return m;
}

Mesh make_polyhedron(const std::vector<vec3>& points, const std::vector<std::vector<int>>& faces) {
  Mesh m;
  m.positions = points;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    // Reverse OpenSCAD's clockwise winding, drop repeated corners (consecutive or closing).
    std::vector<int> poly;
    for (auto it = faces[f].rbegin(); it != faces[f].rend(); ++it) {
      const int i = *it;
      if (i < 0 || static_cast<std::size_t>(i) >= points.size())
        throw GeometryError("polyhedron: face " + std::to_string(f) + " refers to point " + std::to_string(i) +
                            ", but there are only " + std::to_string(points.size()) + " points");
      if (!poly.empty() && poly.back() == i) continue;
      poly.push_back(i);
    }
    while (poly.size() > 1 && poly.front() == poly.back()) poly.pop_back();
    if (poly.size() < 3) continue;
    if (poly.size() == 3) {
      m.triangles.push_back({uint32_t(poly[0]), uint32_t(poly[1]), uint32_t(poly[2])});
      continue;
    }
    // Newell's normal of the (now counter-clockwise) face; project along its largest component.
    vec3 normal(0);
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const vec3& a = points[poly[k]];
      const vec3& b = points[poly[(k + 1) % poly.size()]];
      normal += vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
    }
    const vec3 an = glm::abs(normal);
    const int axis = (an.x >= an.y && an.x >= an.z) ? 0 : (an.y >= an.z ? 1 : 2);
    std::vector<vec2> p2(poly.size());
    for (std::size_t k = 0; k < poly.size(); ++k) {
      const vec3& q = points[poly[k]];
      // Drop the axis; keep the remaining pair right-handed around +axis.
      p2[k] = axis == 0 ? vec2(q.y, q.z) : axis == 1 ? vec2(q.z, q.x) : vec2(q.x, q.y);
    }
    std::vector<int> ring(poly.size());
    for (std::size_t k = 0; k < ring.size(); ++k) ring[k] = static_cast<int>(k);
    // Seen along +axis the face must be counter-clockwise, or walk it the other way and flip back.
    const bool flipped = signed_area2(p2, ring) < 0;
    if (flipped) std::reverse(ring.begin(), ring.end());
    std::vector<std::array<int, 3>> tris;
    ear_clip(p2, ring, tris);
    for (auto t : tris) {
      if (flipped) std::swap(t[1], t[2]);
      m.triangles.push_back({uint32_t(poly[t[0]]), uint32_t(poly[t[1]]), uint32_t(poly[t[2]])});
    }
  }
  return m;
}

}  // namespace r3d
