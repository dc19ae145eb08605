// 2D Minkowski sums through Clipper on OpenSCAD's 1/65536 grid. For shapes A and B (each a
// clean set of outlines), A + B is the union of the sums of their boundaries (Clipper's
// MinkowskiSum of each pair of outlines) with A moved to a vertex of every outline of B and
// B moved to a vertex of every outline of A (which fills the parts the boundary sums enclose).
#include "r3d/csg/clipper_paths.h"
#include "r3d/csg/solids.h"

namespace r3d::csg {
namespace {

ClipperLib::Paths moved(const ClipperLib::Paths& paths, const ClipperLib::IntPoint& by) {
  ClipperLib::Paths out = paths;
  for (auto& p : out)
    for (auto& q : p) {
      q.X += by.X;
      q.Y += by.Y;
    }
  return out;
}

ClipperLib::Paths sum(const ClipperLib::Paths& a, const ClipperLib::Paths& b) {
  ClipperLib::Paths terms;
  for (const auto& pa : a)
    for (const auto& pb : b) {
      if (pa.empty() || pb.empty()) continue;
      ClipperLib::Paths band;
      ClipperLib::MinkowskiSum(pa, pb, band, true);
      terms.insert(terms.end(), band.begin(), band.end());
    }
  for (const auto& pb : b)
    if (!pb.empty()) {
      const ClipperLib::Paths t = moved(a, pb.front());
      terms.insert(terms.end(), t.begin(), t.end());
    }
  for (const auto& pa : a)
    if (!pa.empty()) {
      const ClipperLib::Paths t = moved(b, pa.front());
      terms.insert(terms.end(), t.begin(), t.end());
    }
  ClipperLib::Clipper c;
  c.AddPaths(terms, ClipperLib::ptSubject, true);
  ClipperLib::Paths out;
  c.Execute(ClipperLib::ctUnion, out, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
  return out;
}

}  // namespace

Polygon2d minkowski_2d(const std::vector<Polygon2d>& operands, const SourceLoc& loc) {
  if (operands.empty()) return Polygon2d{{}, true};
  try {
    ClipperLib::Paths acc = to_paths(operands[0], loc);
    for (std::size_t i = 1; i < operands.size(); ++i) acc = sum(acc, to_paths(operands[i], loc));
    ClipperLib::Clipper c;
    c.AddPaths(acc, ClipperLib::ptSubject, true);
    ClipperLib::PolyTree tree;
    c.Execute(ClipperLib::ctUnion, tree, ClipperLib::pftNonZero, ClipperLib::pftNonZero);
    return from_tree(tree);
  } catch (const Error&) {
    throw;
  } catch (...) {
    throw GeometryError("minkowski: 2D coordinates too large for polygon clipping", loc);
  }
}

}  // namespace r3d::csg
