// projection(cut = true) of an exact solid: its section by z = 0 computed on the exact
// coordinates, as OpenSCAD's CGAL cut is. Sliced after rounding instead, a face's diagonals
// put points in the middle of straight pieces of the section that are collinear only up to
// rounding, and rounding-sized features can keep loops from closing. A CGAL file.
#include "r3d/csg/cgal/exact_mesh_impl.h"
#include "r3d/csg/plane_section.h"

#include <functional>

namespace r3d::csg::cgal {
namespace {

// The section's geometry on CGAL's exact points: exact crossings and collinearity, rounded
// to the nearest doubles at the end.
struct ExactGeom {
  using Point3 = Point;
  using Point2 = Kernel::Point_2;
  using Less = std::less<Point2>;
  static bool on_plane(const Point& p) { return CGAL::is_zero(p.z()); }
  static bool above(const Point& p) { return !CGAL::is_negative(p.z()); }
  static Point2 crossing(const Point& p, const Point& q) {  // p below, q above; history pruned
    Point2 c;
    if (CGAL::is_zero(q.z())) {
      c = Point2(q.x(), q.y());
    } else {
      const Kernel::FT t = p.z() / (p.z() - q.z());
      c = Point2(p.x() + (q.x() - p.x()) * t, p.y() + (q.y() - p.y()) * t);
    }
    CGAL::exact(c);
    return c;
  }
  static bool strictly_between(const Point2& a, const Point2& b, const Point2& c) {
    return CGAL::collinear(a, b, c) && CGAL::collinear_are_strictly_ordered_along_line(a, b, c);
  }
  // The nearest doubles (exact() first tightens the approximation to them).
  static vec2 rounded(const Point2& p) {
    CGAL::exact(p);
    return vec2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }
  static vec2 rounded(const Point& p) {
    CGAL::exact(p);
    return vec2(CGAL::to_double(p.x()), CGAL::to_double(p.y()));
  }
};

}  // namespace

CutPieces cut_z0(const ExactMesh& solid) {
  if (solid.empty()) return {};
  std::vector<Point> pts;
  std::vector<SoupTriangle> tris;
  collect_soup(*solid.impl(), pts, tris);
  PlaneSection<ExactGeom> section;
  for (const auto& t : tris) section.add(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]]);
  return std::move(section).take();
}

}  // namespace r3d::csg::cgal
