// The Nef_polyhedron_3 side of the exact layer, shared by nef_boolean.cpp and minkowski.cpp
// (the only files that include it: Nef headers are the heaviest of CGAL's).
#pragma once

#include "r3d/csg/cgal/exact_mesh_impl.h"

#include <CGAL/Nef_polyhedron_3.h>

namespace r3d::csg::cgal {

using Nef = CGAL::Nef_polyhedron_3<Kernel>;

struct NefHolder {
  Nef nef;
};

// The Nef polyhedron of a solid (built on first use and cached for the manifold form).
const Nef& nef_of(const Impl& m);

// The boundary of the marked (solid) volumes as triangles, vertices welded by exact position.
void boundary_soup(const Nef& n, std::vector<Point>& points, std::vector<std::array<std::uint32_t, 3>>& tris);

}  // namespace r3d::csg::cgal
