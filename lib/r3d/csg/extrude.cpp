#include "r3d/csg/extrude.h"

#include "r3d/core/cancel.h"
#include "r3d/csg/triangulate_2d.h"
#include "r3d/math/degree_trig.h"
#include "r3d/math/saturate.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace r3d::csg {
namespace {

// OpenSCAD's GRID_FINE: shapes smaller than this get the minimum count.
constexpr double kGridFine = 0.00000095367431640625;

double max_radius_sqr(const Polygon2d& shape) {
  double r = 0;
  for (const auto& o : shape.outlines)
    for (const vec2& v : o) r = std::fmax(r, v.x * v.x + v.y * v.y);
  return r;
}

// Twist without scale: the length of the helix the farthest vertex follows, cut into $fs
// pieces, or the twist cut into $fa pieces, whichever is fewer; never over 120 degrees a slice.
int helix_slices(double r_sqr, double h, double twist, const Resolution& res) {
  twist = std::fabs(twist);
  const int min_slices = std::max(saturate<int>(std::ceil(twist / 120.0)), 1);
  if (std::sqrt(r_sqr) < kGridFine || !std::isfinite(res.fn)) return min_slices;
  if (res.fn > 0) return std::max(saturate<int>(std::ceil(twist / 360.0 * res.fn)), min_slices);
  const double arc = 2 * kPi * std::sqrt(r_sqr) * twist / 360.0;
  const int fa_slices = saturate<int>(std::ceil(twist / res.fa));
  const int fs_slices = saturate<int>(std::ceil(std::sqrt(h * h + arc * arc) / res.fs));
  return std::max(std::min(fa_slices, fs_slices), min_slices);
}

// Twist with uniform scale: as above along an Archimedean spiral. The spiral's coefficient is
// taken from the far end's angle for both shrinking and growing shapes, as OpenSCAD 2021.01
// does (for a growing shape that undercounts; kept so the slice counts agree).
int conical_helix_slices(double r_sqr, double h, double twist, double scale, const Resolution& res) {
  twist = std::fabs(twist);
  const int min_slices = std::max(saturate<int>(std::ceil(twist / 120.0)), 1);
  const double r = std::sqrt(r_sqr);
  if (r < kGridFine || !std::isfinite(res.fn)) return min_slices;
  if (res.fn > 0) return std::max(saturate<int>(std::ceil(twist * res.fn / 360.0)), min_slices);
  const double rads = twist * kPi / 180.0;
  const double end = scale > 1 ? rads * scale / (scale - 1) : rads / (1 - scale);
  const double start = end - rads;
  const double a = r / end;
  auto arc = [](double t) { return t * std::sqrt(1 + t * t) + std::asinh(t); };
  const double len = a / 2 * (arc(end) - arc(start));
  const int fa_slices = saturate<int>(std::ceil(twist / res.fa));
  const int fs_slices = saturate<int>(std::ceil(std::sqrt(h * h + len * len) / res.fs));
  return std::max(std::min(fa_slices, fs_slices), min_slices);
}

// Non-uniform scale without twist: the longest path a vertex takes, in $fs pieces ($fn pieces
// when $fn is set).
int diagonal_slices(double delta_sqr, double h, const Resolution& res) {
  if (std::sqrt(delta_sqr) < kGridFine || !std::isfinite(res.fn)) return 1;
  if (res.fn > 0) return std::max(saturate<int>(res.fn), 1);
  return std::max(saturate<int>(std::ceil(std::sqrt(delta_sqr + h * h) / res.fs)), 1);
}

using Key = std::array<double, 3>;

// Builds a mesh with exactly equal positions merged (apexes, points on the rotation axis) and
// the triangles that merging made degenerate dropped.
class Builder {
 public:
  std::uint32_t vertex(const vec3& p) {
    const Key k{p.x + 0.0, p.y + 0.0, p.z + 0.0};  // + 0.0: -0 and 0 are one point
    auto [it, inserted] = index_.emplace(k, std::uint32_t(mesh_.positions.size()));
    if (inserted) mesh_.positions.push_back(p);
    return it->second;
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    if (a == b || b == c || a == c) return;
    mesh_.triangles.emplace_back(a, b, c);
  }
  // Turns the mesh outward if it came out inside out (mirror-imaged inputs, negative angles).
  Mesh finish() {
    double v = 0;
    for (const auto& t : mesh_.triangles)
      v += glm::dot(mesh_.positions[t.x], glm::cross(mesh_.positions[t.y], mesh_.positions[t.z]));
    if (v < 0)
      for (auto& t : mesh_.triangles) std::swap(t.y, t.z);
    return std::move(mesh_);
  }

 private:
  Mesh mesh_;
  std::map<Key, std::uint32_t> index_;
};

// Splits the quad a-b-c-d (counter-clockwise from outside) into two triangles, along a-c or
// along b-d.
void split_quad(Builder& b, const vec3& pa, const vec3& pb, const vec3& pc, const vec3& pd, bool along_ac) {
  const std::uint32_t a = b.vertex(pa), bb = b.vertex(pb), c = b.vertex(pc), d = b.vertex(pd);
  if (along_ac) {
    b.triangle(a, bb, c);
    b.triangle(a, c, d);
  } else {
    b.triangle(a, bb, d);
    b.triangle(bb, c, d);
  }
}

// Splits the quad along its shorter diagonal; ties go to a-c.
void quad(Builder& b, const vec3& pa, const vec3& pb, const vec3& pc, const vec3& pd) {
  split_quad(b, pa, pb, pc, pd, glm::length(pc - pa) <= glm::length(pd - pb));
}

// OpenSCAD's sgn_vdiff: -1 when a is the shorter, 1 when b is, 0 when their lengths agree
// to 10 parts per million.
int compare_lengths(const vec2& a, const vec2& b) {
  const double la = glm::length(a), lb = glm::length(b);
  return 2 * std::fabs(la - lb) * 1e5 > la + lb ? (la < lb ? -1 : 1) : 0;
}

// The cap of the shape, every point mapped by `place`; up = counter-clockwise seen from +z.
template <class Place>
void cap(Builder& b, const Triangulation2d& t, bool up, Place&& place) {
  std::vector<std::uint32_t> idx(t.points.size());
  for (std::size_t i = 0; i < t.points.size(); ++i) idx[i] = b.vertex(place(t.points[i]));
  for (const auto& tri : t.triangles) {
    if (up) b.triangle(idx[tri[0]], idx[tri[1]], idx[tri[2]]);
    else b.triangle(idx[tri[0]], idx[tri[2]], idx[tri[1]]);
  }
}

}  // namespace

int linear_extrude_slices(const Polygon2d& shape, const LinearExtrude& p) {
  if (p.slices > 0) return p.slices;
  if (p.twist != 0) {
    const double r_sqr = max_radius_sqr(shape);
    // At most as many as slices= may ask for (the language caps it at a million).
    constexpr int kMost = 1000000;
    if (p.scale_x == p.scale_y && p.scale_x != 1)
      return std::min(conical_helix_slices(r_sqr, p.height, p.twist, p.scale_x, p.resolution), kMost);
    return std::min(helix_slices(r_sqr, p.height, p.twist, p.resolution), kMost);
  }
  if (p.scale_x != p.scale_y) {
    double d = 0;
    for (const auto& o : shape.outlines)
      for (const vec2& v : o) {
        const vec2 e(v.x - v.x * p.scale_x, v.y - v.y * p.scale_y);
        d = std::fmax(d, e.x * e.x + e.y * e.y);
      }
    return diagonal_slices(d, p.height, p.resolution);
  }
  return 1;
}

Mesh linear_extrude(const Polygon2d& shape, const LinearExtrude& p) {
  if (!(p.height > 0) || shape.empty()) return {};
  const int slices = linear_extrude_slices(shape, p);
  const double h1 = p.center ? -p.height / 2 : 0, h2 = p.center ? p.height / 2 : p.height;
  // Slice j: rotated by -twist*j/slices (OpenSCAD's twist is clockwise), then scaled.
  auto place = [&](const vec2& v, int j) {
    // In whole degrees where exact, as OpenSCAD's rotate_degrees() turns the slices.
    const double rot = p.twist * j / slices;
    const double c = cos_degrees(-rot), s = sin_degrees(-rot);
    const double sx = 1 - (1 - p.scale_x) * j / slices, sy = 1 - (1 - p.scale_y) * j / slices;
    const double z = j == slices ? h2 : h1 + (h2 - h1) * j / slices;
    return vec3(sx * (c * v.x - s * v.y), sy * (s * v.x + c * v.y), z);
  };
  Builder b;
  const Triangulation2d t = triangulate(shape);
  cap(b, t, false, [&](const vec2& v) { return place(v, 0); });
  // A scale with a zero component leaves no top (OpenSCAD skips it too).
  if (p.scale_x > 0 && p.scale_y > 0) cap(b, t, true, [&](const vec2& v) { return place(v, slices); });
  // The side quads are split as OpenSCAD 2021.01 splits them, so that non-planar ones (under
  // twist or a non-uniform scale) give its volume: along the diagonal shorter in the plane;
  // equal ones by the direction of the turn, mirrored for holes; the other diagonal in the top
  // slice of a scale with a zero component (where the shorter one would make zero-thickness
  // ears). Triangles that the merge of equal points makes degenerate are dropped.
  for (int j = 0; j < slices; ++j) {
    check_cancelled();
    const bool back_twist = p.twist * (j + 1) / slices <= p.twist * j / slices;
    const double top_sx = 1 - (1 - p.scale_x) * (j + 1) / slices, top_sy = 1 - (1 - p.scale_y) * (j + 1) / slices;
    const bool any_zero = top_sx == 0 || top_sy == 0;
    for (const auto& o : shape.outlines) {
      const bool flip = (signed_area(o) < 0) != back_twist;
      const std::size_t n = o.size();
      for (std::size_t i = 0; i < n; ++i) {
        const vec3 prev1 = place(o[i], j), curr1 = place(o[(i + 1) % n], j);
        const vec3 prev2 = place(o[i], j + 1), curr2 = place(o[(i + 1) % n], j + 1);
        const int shorter = compare_lengths(vec2(prev1 - curr2), vec2(curr1 - prev2));
        const bool along_prev1_curr2 = (shorter == -1 || (shorter == 0 && !flip)) != any_zero;
        split_quad(b, prev1, curr1, curr2, prev2, along_prev1_curr2);
      }
    }
  }
  return b.finish();
}

bool crosses_axis(const Polygon2d& shape, double& min_x, double& max_x) {
  min_x = 0;
  max_x = 0;
  for (const auto& o : shape.outlines)
    for (const vec2& v : o) {
      min_x = std::fmin(min_x, v.x);
      max_x = std::fmax(max_x, v.x);
    }
  return max_x - min_x > max_x && max_x - min_x > std::fabs(min_x);
}

int rotate_extrude_fragments(const Polygon2d& shape, double angle, const Resolution& res) {
  double min_x, max_x;
  crosses_axis(shape, min_x, max_x);
  return saturate<int>(std::fmax(circle_fragments(max_x - min_x, res) * std::fabs(angle) / 360.0, 1.0));
}

Mesh rotate_extrude(const Polygon2d& shape, double angle, const Resolution& res) {
  if (angle == 0 || shape.empty()) return {};
  const int n = rotate_extrude_fragments(shape, angle, res);
  const bool full = angle == 360;
  // Ring k at OpenSCAD's angle a: (x, y) -> (x sin a, x cos a, y).
  auto place = [&](const vec2& v, int k) {
    const double a = full ? -90 + (k % n) * 360.0 / n : 90 - k * angle / n;
    return vec3(v.x * sin_degrees(a), v.x * cos_degrees(a), v.y);
  };
  Builder b;
  if (!full) {
    const Triangulation2d t = triangulate(shape);
    // The start cap faces -y (clockwise in the shape's plane seen from outside), the end cap
    // the other way; finish() turns both if the angle is negative.
    cap(b, t, true, [&](const vec2& v) { return place(v, 0); });
    cap(b, t, false, [&](const vec2& v) { return place(v, n); });
  }
  for (const auto& o : shape.outlines) {
    const std::size_t m = o.size();
    for (int k = 0; k < n; ++k) {
      check_cancelled();
      for (std::size_t i = 0; i < m; ++i) {
        const vec2& u = o[i];
        const vec2& w = o[(i + 1) % m];
        // The shape's plane faces against the sweep here (unlike linear_extrude's).
        quad(b, place(u, k), place(u, k + 1), place(w, k + 1), place(w, k));
      }
    }
  }
  return b.finish();
}

}  // namespace r3d::csg
