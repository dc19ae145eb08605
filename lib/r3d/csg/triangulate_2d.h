// Triangles of a clean 2D shape (csg::evaluate_2d's output: outlines that do not cross,
// counter-clockwise around material, clockwise around holes). A constrained Delaunay
// triangulation with exact predicates (CGAL, in csg/cgal/triangulate_2d.cpp).
#pragma once

#include "r3d/geometry/polygon2d.h"

#include <array>
#include <cstdint>
#include <vector>

namespace r3d::csg {

struct Triangulation2d {
  // The outlines' vertices in order (outline after outline), then any point the
  // triangulation had to add; triangles index them, counter-clockwise.
  std::vector<vec2> points;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

Triangulation2d triangulate(const Polygon2d& shape);

}  // namespace r3d::csg
