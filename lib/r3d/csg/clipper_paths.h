// The bridge between Polygon2d and Clipper (private to the csg module). OpenSCAD 2021.01 runs
// its 2D booleans through Clipper on a fixed grid of 1/65536 unit, coordinates truncated
// toward zero on the way in; doing the same puts every vertex where OpenSCAD puts it.
#pragma once

#include "r3d/core/error.h"
#include "r3d/geometry/polygon2d.h"

#include <polyclipping/clipper.hpp>

#include <vector>

namespace r3d::csg {

constexpr double kClipperScale = 65536.0;
// Clipper's coordinate range (its hiRange), in grid units.
constexpr double kClipperMax = double(0x3FFFFFFFFFFFFFFFLL);

// Throws a GeometryError at loc for a coordinate outside Clipper's range (or not finite).
ClipperLib::Paths to_paths(const Polygon2d& shape, const SourceLoc& loc);
// Outlines of a Clipper result: outers counter-clockwise, holes clockwise; sanitized.
Polygon2d from_tree(const ClipperLib::PolyTree& tree);

// The clean shape of a polygon filled by the even-odd rule (OpenSCAD's polygon()).
Polygon2d sanitize(const Polygon2d& shape, const SourceLoc& loc);

enum class Clip { union_op, difference, intersection };
// The boolean of the shapes (nonzero fill): the first minus the others for a difference.
Polygon2d clip(const std::vector<ClipperLib::Paths>& shapes, Clip op, const SourceLoc& loc);

}  // namespace r3d::csg
