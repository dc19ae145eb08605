// The CSG tree the language evaluator builds and csg::evaluate turns into meshes.
// Nodes are immutable and shared; transforms are folded into leaves when evaluated.
#pragma once

#include "r3d/core/error.h"
#include "r3d/geometry/mesh.h"
#include "r3d/geometry/polygon2d.h"
#include "r3d/scene/material.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace r3d::csg {

enum class Op { leaf, group, union_op, difference, intersection };

struct Node;
using NodePtr = std::shared_ptr<const Node>;

struct Node {
  Op op = Op::group;
  // leaf: the solid in the leaf's own coordinates (closed and outward oriented for booleans),
  // or for a 2D leaf the shape in the leaf's xy plane (exactly one of the two is set).
  std::shared_ptr<const Mesh> mesh;
  std::shared_ptr<const Polygon2d> shape;
  // The leaf's mesh cannot cross itself, whatever the parameters (render3d's own primitives,
  // hulls, extrusions without twist): booleans skip its self-intersection test.
  bool valid_solid = false;
  // Local -> parent transform of this node (applies to the leaf mesh or to all children).
  mat4 transform{1.0};
  // The appearance given by color()/material() on this node; inner ones win.
  std::optional<Material> material;
  std::vector<NodePtr> children;
  SourceLoc loc;     // where the node was made (for GeometryError messages)
  std::string name;  // e.g. "cube", "difference"
  // A group whose solids are drawn as they are, overlaps included, and not merged by the
  // implicit unions of the groups above it (a molecule's hundreds of overlapping spheres would
  // cost minutes of exact unions); an explicit union() above it merges them all the same.
  bool assembly = false;
};

NodePtr leaf(Mesh mesh, SourceLoc loc = {}, std::string name = {});
// A leaf whose mesh is valid by construction (Node::valid_solid).
NodePtr valid_leaf(Mesh mesh, SourceLoc loc = {}, std::string name = {});
NodePtr leaf2d(Polygon2d shape, SourceLoc loc = {}, std::string name = {});
NodePtr make(Op op, std::vector<NodePtr> children, SourceLoc loc = {}, std::string name = {});
NodePtr transformed(NodePtr node, const mat4& m);
NodePtr with_material(NodePtr node, const Material& material);

// 2 when every leaf under the node is 2D, 3 when every leaf is 3D, 0 for no leaves, and -1 when
// 2D and 3D are mixed (OpenSCAD ignores the 2D part of a mixed boolean with a warning).
int dimension(const Node& node);
// The dimension OpenSCAD evaluates a node in: a leaf's own, otherwise that of its first child
// with any leaves (later children of the other dimension are ignored with a warning); 0 when
// the subtree has no leaves.
int operating_dimension(const Node& node);

}  // namespace r3d::csg
