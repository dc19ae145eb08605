#include "r3d/csg/clipper_paths.h"

#include <algorithm>
#include <cmath>

namespace r3d::csg {
namespace {

// Clipper throws (a clipperException, or a plain string in old versions) for coordinates
// outside its range.
[[noreturn]] void out_of_range(const SourceLoc& loc) {
  throw GeometryError("2D coordinates too large for polygon clipping (beyond 7e13)", loc);
}

}  // namespace

ClipperLib::Paths to_paths(const Polygon2d& shape, const SourceLoc& loc) {
  auto grid = [&](double x) {
    const double g = x * kClipperScale;
    // Checked here, not left to Clipper: converting a larger double is undefined.
    if (!(std::fabs(g) <= kClipperMax)) out_of_range(loc);
    return ClipperLib::cInt(g);  // truncates toward zero, as OpenSCAD's conversion does
  };
  ClipperLib::Paths paths;
  paths.reserve(shape.outlines.size());
  for (const auto& o : shape.outlines) {
    ClipperLib::Path p;
    p.reserve(o.size());
    for (const vec2& v : o) p.emplace_back(grid(v.x), grid(v.y));
    paths.push_back(std::move(p));
  }
  return paths;
}

Polygon2d from_tree(const ClipperLib::PolyTree& tree) {
  Polygon2d out;
  for (const ClipperLib::PolyNode* n = tree.GetFirst(); n; n = n->GetNext()) {
    if (n->Contour.size() < 3) continue;
    Outline2d o;
    o.reserve(n->Contour.size());
    for (const auto& p : n->Contour) o.emplace_back(double(p.X) / kClipperScale, double(p.Y) / kClipperScale);
    // Clipper gives outers positive and holes negative area; make sure of it either way.
    if ((signed_area(o) < 0) != n->IsHole()) std::reverse(o.begin(), o.end());
    out.outlines.push_back(std::move(o));
  }
  out.sanitized = true;
  return out;
}

Polygon2d sanitize(const Polygon2d& shape, const SourceLoc& loc) {
  ClipperLib::Clipper c;
  ClipperLib::PolyTree tree;
  try {
    c.AddPaths(to_paths(shape, loc), ClipperLib::ptSubject, true);
    c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftEvenOdd, ClipperLib::pftEvenOdd);
  } catch (...) {
    out_of_range(loc);
  }
  return from_tree(tree);
}

Polygon2d clip(const std::vector<ClipperLib::Paths>& shapes, Clip op, const SourceLoc& loc) {
  if (shapes.empty()) return Polygon2d{{}, true};
  ClipperLib::PolyTree tree;
  try {
    if (op == Clip::intersection) {
      // Pairwise, left to right: one Execute would intersect all clip paths' union instead.
      ClipperLib::Paths acc = shapes[0];
      for (std::size_t i = 1; i < shapes.size(); ++i) {
        ClipperLib::Clipper c;
        c.AddPaths(acc, ClipperLib::ptSubject, true);
        c.AddPaths(shapes[i], ClipperLib::ptClip, true);
        c.Execute(ClipperLib::ctIntersection, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
        if (i + 1 < shapes.size()) ClipperLib::PolyTreeToPaths(tree, acc);
      }
      if (shapes.size() == 1) {
        ClipperLib::Clipper c;
        c.AddPaths(acc, ClipperLib::ptSubject, true);
        c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
      }
    } else {
      ClipperLib::Clipper c;
      for (std::size_t i = 0; i < shapes.size(); ++i)
        c.AddPaths(shapes[i], i == 0 ? ClipperLib::ptSubject : ClipperLib::ptClip, true);
      c.Execute(op == Clip::union_op ? ClipperLib::ctUnion : ClipperLib::ctDifference, tree,
                ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    }
  } catch (...) {
    out_of_range(loc);
  }
  return from_tree(tree);
}

}  // namespace r3d::csg
