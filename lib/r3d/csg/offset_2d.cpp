#include "r3d/csg/offset_2d.h"

#include "r3d/csg/clipper_paths.h"
#include "r3d/math/degree_trig.h"

#include <cmath>

namespace r3d::csg {

Polygon2d offset_2d(const Polygon2d& shape, double delta, OffsetJoin join, const Resolution& res,
                    const SourceLoc& loc) {
  if (shape.empty()) return Polygon2d{{}, true};
  // Clipper puts pi / acos(1 - tol / |delta|) steps on a full circle: this tolerance makes
  // that OpenSCAD's fragment count.
  const double n = circle_fragments(std::fabs(delta), res);
  const double tolerance = std::fabs(delta) * (1 - cos_degrees(180.0 / n));
  // Miter joins are never cut back (OpenSCAD's limit is a million times the offset).
  ClipperLib::ClipperOffset co(1000000.0, tolerance * kClipperScale);
  const ClipperLib::JoinType jt = join == OffsetJoin::round   ? ClipperLib::jtRound
                                  : join == OffsetJoin::miter ? ClipperLib::jtMiter
                                                              : ClipperLib::jtSquare;
  ClipperLib::PolyTree tree;
  // Clipper rounds offset points to its integers inside the library, unchecked.
  if (!(std::fabs(delta) * kClipperScale <= 0.5 * kClipperMax))
    throw GeometryError("2D coordinates too large for offset()", loc);
  try {
    co.AddPaths(to_paths(shape, loc), jt, ClipperLib::etClosedPolygon);
    co.Execute(tree, delta * kClipperScale);
  } catch (...) {
    throw GeometryError("2D coordinates too large for offset()", loc);
  }
  return from_tree(tree);
}

}  // namespace r3d::csg
