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

// The same path whatever its first point and direction: begins at its least point, and goes
// on towards the lesser of that point's two neighbours.
ClipperLib::Path canonical(const ClipperLib::Path& p) {
  auto less = [](const ClipperLib::IntPoint& a, const ClipperLib::IntPoint& b) {
    return a.X < b.X || (a.X == b.X && a.Y < b.Y);
  };
  const std::size_t n = p.size();
  const std::size_t first = std::size_t(std::min_element(p.begin(), p.end(), less) - p.begin());
  const bool forward = !less(p[(first + n - 1) % n], p[(first + 1) % n]);
  ClipperLib::Path out;
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.push_back(p[forward ? (first + k) % n : (first + n - k) % n]);
  return out;
}

// Under the even-odd rule two copies of one outline cancel. Dropping them before Clipper
// matters: 1024 copies of one circle (a polygon() whose paths all list the same points) took
// Clipper 42 s and 6 GB, all of it on edges lying on each other.
void cancel_equal_pairs(ClipperLib::Paths& paths) {
  std::vector<std::pair<ClipperLib::Path, std::size_t>> keyed;
  keyed.reserve(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i)
    if (!paths[i].empty()) keyed.emplace_back(canonical(paths[i]), i);
  auto less_path = [](const auto& a, const auto& b) {
    return std::lexicographical_compare(a.first.begin(), a.first.end(), b.first.begin(), b.first.end(),
                                        [](const ClipperLib::IntPoint& p, const ClipperLib::IntPoint& q) {
                                          return p.X < q.X || (p.X == q.X && p.Y < q.Y);
                                        }) ||
           (a.first == b.first && a.second < b.second);
  };
  std::sort(keyed.begin(), keyed.end(), less_path);
  std::vector<bool> drop(paths.size(), false);
  for (std::size_t i = 0; i + 1 < keyed.size();) {
    if (keyed[i].first == keyed[i + 1].first) {
      drop[keyed[i].second] = drop[keyed[i + 1].second] = true;
      i += 2;
    } else {
      ++i;
    }
  }
  std::size_t kept = 0;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (drop[i]) continue;
    if (kept != i) paths[kept] = std::move(paths[i]);  // a vector moved onto itself is emptied
    ++kept;
  }
  paths.resize(kept);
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
  ClipperLib::Paths paths = to_paths(shape, loc);
  cancel_equal_pairs(paths);
  try {
    c.AddPaths(paths, ClipperLib::ptSubject, true);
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
