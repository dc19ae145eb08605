// The CSG tree the language evaluator builds and csg::evaluate turns into meshes.
// Nodes are immutable and shared; transforms are folded into leaves when evaluated.
#pragma once

#include "r3d/core/error.h"
#include "r3d/geometry/mesh.h"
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
  // leaf: the solid in the leaf's own coordinates (closed and outward oriented for booleans).
  std::shared_ptr<const Mesh> mesh;
  // Local -> parent transform of this node (applies to the leaf mesh or to all children).
  mat4 transform{1.0};
  // The appearance given by color()/material() on this node; inner ones win.
  std::optional<Material> material;
  std::vector<NodePtr> children;
  SourceLoc loc;     // where the node was made (for GeometryError messages)
  std::string name;  // e.g. "cube", "difference"
};

NodePtr leaf(Mesh mesh, SourceLoc loc = {}, std::string name = {});
NodePtr make(Op op, std::vector<NodePtr> children, SourceLoc loc = {}, std::string name = {});
NodePtr transformed(NodePtr node, const mat4& m);
NodePtr with_material(NodePtr node, const Material& material);

}  // namespace r3d::csg
