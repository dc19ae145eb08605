// OpenSCAD 2021.01's projection(): the shadow of a solid on z = 0, or its section by z = 0.
#pragma once

#include "r3d/core/error.h"
#include "r3d/csg/plane_section.h"
#include "r3d/geometry/mesh.h"
#include "r3d/geometry/polygon2d.h"

namespace r3d::csg {

// The union of every triangle's shadow (Clipper, nonzero fill), as OpenSCAD does.
Polygon2d project_shadow(const Mesh& solid, const SourceLoc& loc);

// The section of a closed solid by the plane z = 0: where the solid crosses the plane, and
// faces lying in it (a solid standing on z = 0 gives its bottom face, as CGAL's cut does).
// For booleans' results, csg::evaluate_cut slices the exact solids instead.
Polygon2d project_cut(const Mesh& solid, const SourceLoc& loc);

// The pieces of a double mesh's section (points with z >= 0 count as above the plane).
CutPieces cut_pieces(const Mesh& solid);
// The section made of pieces (of one solid, or of several solids apart from each other).
Polygon2d assemble_cut(const CutPieces& pieces, const SourceLoc& loc);

}  // namespace r3d::csg
