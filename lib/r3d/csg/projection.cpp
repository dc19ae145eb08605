#include "r3d/csg/projection.h"

#include "r3d/csg/clipper_paths.h"
#include "r3d/csg/plane_section.h"

#include <algorithm>
#include <cmath>

namespace r3d::csg {
namespace {

ClipperLib::Path triangle_path(const vec3& a, const vec3& b, const vec3& c, const SourceLoc& loc) {
  Polygon2d t;
  t.outlines.push_back({vec2(a), vec2(b), vec2(c)});
  ClipperLib::Path p = to_paths(t, loc).front();
  if (!ClipperLib::Orientation(p)) std::reverse(p.begin(), p.end());  // shadows count upward
  return p;
}

Polygon2d union_of(const ClipperLib::Paths& paths, ClipperLib::PolyFillType fill, const SourceLoc& loc) {
  ClipperLib::Clipper c;
  c.StrictlySimple(true);
  ClipperLib::PolyTree tree;
  try {
    c.AddPaths(paths, ClipperLib::ptSubject, true);
    c.Execute(ClipperLib::ctUnion, tree, fill, fill);
  } catch (...) {
    throw GeometryError("coordinates too large for projection()", loc);
  }
  return from_tree(tree);
}

// The section's geometry on doubles: collinear up to rounding.
struct DoubleGeom {
  using Point3 = vec3;
  using Point2 = vec2;
  struct Less {
    bool operator()(const vec2& a, const vec2& b) const { return a.x < b.x || (a.x == b.x && a.y < b.y); }
  };
  static bool on_plane(const vec3& p) { return p.z == 0; }
  static bool above(const vec3& p) { return p.z >= 0; }
  static vec2 crossing(const vec3& p, const vec3& q) {  // p below, q above
    if (q.z == 0) return vec2(q);
    const double t = p.z / (p.z - q.z);
    return vec2(p.x + (q.x - p.x) * t, p.y + (q.y - p.y) * t);
  }
  static bool strictly_between(const vec2& a, const vec2& b, const vec2& c) {
    const vec2 u = b - a, w = c - a;
    const double cross = u.x * w.y - u.y * w.x;
    return std::fabs(cross) <= 1e-10 * glm::dot(w, w) && glm::dot(u, w) > 0 && glm::dot(u, u) < glm::dot(w, w);
  }
  static vec2 rounded(const vec3& p) { return vec2(p); }
  static vec2 rounded(const vec2& p) { return p; }
};

}  // namespace

Polygon2d project_shadow(const Mesh& solid, const SourceLoc& loc) {
  // The shadow of a closed solid is the union of its upward-facing triangles' shadows. One
  // Clipper union of thousands of triangles is quadratic in its output bookkeeping, so the
  // triangles are merged in small batches, then the batches pairwise.
  std::vector<ClipperLib::Paths> pieces;
  ClipperLib::Paths batch;
  auto flush = [&] {
    if (batch.empty()) return;
    ClipperLib::Clipper c;
    c.AddPaths(batch, ClipperLib::ptSubject, true);
    pieces.emplace_back();
    c.Execute(ClipperLib::ctUnion, pieces.back(), ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    batch.clear();
  };
  try {
    for (const auto& t : solid.triangles) {
      const vec3 &a = solid.positions[t.x], &b = solid.positions[t.y], &c = solid.positions[t.z];
      if ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x) <= 0) continue;  // facing down or edge-on
      batch.push_back(triangle_path(a, b, c, loc));
      if (batch.size() == 64) flush();
    }
    flush();
    while (pieces.size() > 2) {
      std::vector<ClipperLib::Paths> merged;
      for (std::size_t i = 0; i < pieces.size(); i += 2) {
        if (i + 1 == pieces.size()) {
          merged.push_back(std::move(pieces[i]));
          break;
        }
        ClipperLib::Clipper c;
        c.AddPaths(pieces[i], ClipperLib::ptSubject, true);
        c.AddPaths(pieces[i + 1], ClipperLib::ptSubject, true);
        merged.emplace_back();
        c.Execute(ClipperLib::ctUnion, merged.back(), ClipperLib::pftNonZero, ClipperLib::pftNonZero);
      }
      pieces = std::move(merged);
    }
  } catch (...) {
    throw GeometryError("coordinates too large for projection()", loc);
  }
  ClipperLib::Paths all;
  for (auto& p : pieces) all.insert(all.end(), p.begin(), p.end());
  {
    // A plain union first: the strictly simple one below is slow on thousands of pieces.
    ClipperLib::Clipper c;
    c.AddPaths(all, ClipperLib::ptSubject, true);
    ClipperLib::Paths merged;
    c.Execute(ClipperLib::ctUnion, merged, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    // The triangles' shared edges leave points along straight edges and hair-thin slivers
    // where rounding to the grid met; OpenSCAD (whose faces are whole polygons) has neither.
    ClipperLib::CleanPolygons(merged);
    all = std::move(merged);
  }
  return union_of(all, ClipperLib::pftNonZero, loc);
}

CutPieces cut_pieces(const Mesh& solid) {
  PlaneSection<DoubleGeom> section;
  for (const auto& t : solid.triangles) section.add(solid.positions[t.x], solid.positions[t.y], solid.positions[t.z]);
  return std::move(section).take();
}

Polygon2d assemble_cut(const CutPieces& pieces, const SourceLoc& loc) {
  // The loops of a closed, outward solid wind clockwise around material and counter-clockwise
  // around holes (or all the other way for an inside-out one): the total area says which.
  // Kept off Clipper's grid: OpenSCAD's cut is exact (CGAL) too.
  Polygon2d section;
  double total = 0;
  for (const auto& o : pieces.loops) {
    if (o.size() < 3) continue;
    total += signed_area(o);
    section.outlines.push_back(o);
  }
  if (total < 0)
    for (auto& o : section.outlines) std::reverse(o.begin(), o.end());
  section.sanitized = true;
  if (pieces.flat.empty()) return section;
  ClipperLib::Paths paths = to_paths(section, loc);
  for (const auto& f : pieces.flat) paths.push_back(triangle_path(vec3(f[0], 0.0), vec3(f[1], 0.0), vec3(f[2], 0.0), loc));
  return union_of(paths, ClipperLib::pftNonZero, loc);
}

Polygon2d project_cut(const Mesh& solid, const SourceLoc& loc) { return assemble_cut(cut_pieces(solid), loc); }

}  // namespace r3d::csg
