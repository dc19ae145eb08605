// Hull and Minkowski sums of solids (OpenSCAD's hull() and minkowski()). Exact predicates and
// constructions through CGAL under csg/cgal/; this header includes no CGAL.
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/csg/csg_tree.h"

#include <vector>

namespace r3d::csg {

// The convex hull of points: a closed triangle mesh, counter-clockwise from outside. Empty
// when the points do not span a volume (fewer than four, or all in one plane).
Mesh convex_hull(const std::vector<vec3>& points);

// The convex hull of 2D points as one counter-clockwise outline (empty below three
// non-collinear points).
Outline2d convex_hull_2d(const std::vector<vec2>& points);

// Whether a closed, outward mesh bounds a convex solid: one connected surface that is convex
// at every edge (exact predicates on the double coordinates).
bool is_convex(const Mesh& mesh);

// The Minkowski sum of solids (each closed and outward). All convex: the hull of the sums of
// their vertices (which is the exact sum). Otherwise the union of the sums of their convex
// pieces (CGAL's convex_decomposition_3), with CGAL's minkowski_sum_3 as the fallback.
// Throws GeometryError naming `name` at `loc` when an operand is not a valid solid.
Mesh minkowski(const std::vector<Mesh>& operands, const SourceLoc& loc, const std::string& name);

// The Minkowski sum of clean 2D shapes (evaluate_2d's), on OpenSCAD's Clipper grid.
Polygon2d minkowski_2d(const std::vector<Polygon2d>& operands, const SourceLoc& loc);

// Every vertex of a 3D subtree, in the frame of `node`'s parent (its own transform applied).
// Unions just gather their leaves; differences and intersections are evaluated first.
std::vector<vec3> solid_points(const NodePtr& node, Diagnostics& diagnostics);

// A 3D subtree evaluated to one mesh in the frame of `node`'s parent (materials dropped).
Mesh solid_mesh(const NodePtr& node, Diagnostics& diagnostics);

}  // namespace r3d::csg
