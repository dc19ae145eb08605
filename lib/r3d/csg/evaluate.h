// Exact evaluation of a CSG tree (CGAL only under csg/cgal/).
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/csg/csg_tree.h"
#include "r3d/geometry/polygon2d.h"

#include <vector>

namespace r3d::csg {

// A piece of the result: world-space triangles that share one material (faces keep the
// material of the input they came from).
struct Part {
  Mesh mesh;
  Material material;
  std::string name;
  SourceLoc loc;
};

struct EvaluateOptions {
  bool force_nef = false;  // skip the corefinement fast path (benchmarks, tests)
  bool progress = false;   // progress bar on stderr for long work
  unsigned threads = 0;    // for independent booleans (0 = all hardware threads); the result is the same for any
};

// Throws GeometryError (naming the node and its source line) for input CGAL cannot use.
std::vector<Part> evaluate(const NodePtr& root, Diagnostics& diagnostics, const EvaluateOptions& options = {});

// projection(cut = true): the section by z = 0 of the solid the tree evaluates to. Booleans'
// results are sliced exactly (before rounding), other solids as their double meshes.
Polygon2d evaluate_cut(const NodePtr& root, Diagnostics& diagnostics, const SourceLoc& loc);

}  // namespace r3d::csg
