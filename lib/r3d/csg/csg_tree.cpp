#include "r3d/csg/csg_tree.h"

namespace r3d::csg {

NodePtr leaf(Mesh mesh, SourceLoc loc, std::string name) {
  auto n = std::make_shared<Node>();
  n->op = Op::leaf;
  n->mesh = std::make_shared<const Mesh>(std::move(mesh));
  n->loc = std::move(loc);
  n->name = std::move(name);
  return n;
}

NodePtr valid_leaf(Mesh mesh, SourceLoc loc, std::string name) {
  auto n = std::make_shared<Node>(*leaf(std::move(mesh), std::move(loc), std::move(name)));
  n->valid_solid = true;
  return n;
}

NodePtr leaf2d(Polygon2d shape, SourceLoc loc, std::string name) {
  auto n = std::make_shared<Node>();
  n->op = Op::leaf;
  n->shape = std::make_shared<const Polygon2d>(std::move(shape));
  n->loc = std::move(loc);
  n->name = std::move(name);
  return n;
}

NodePtr make(Op op, std::vector<NodePtr> children, SourceLoc loc, std::string name) {
  auto n = std::make_shared<Node>();
  n->op = op;
  n->children = std::move(children);
  n->loc = std::move(loc);
  n->name = std::move(name);
  return n;
}

// Nodes are immutable and shared, so both helpers copy the node (children and the leaf mesh
// stay shared) rather than editing it.
NodePtr transformed(NodePtr node, const mat4& m) {
  if (!node) return node;
  auto n = std::make_shared<Node>(*node);
  n->transform = m * node->transform;
  return n;
}

NodePtr with_material(NodePtr node, const Material& material) {
  if (!node) return node;
  // A texture lies in the coordinates where the material is applied, the same for every node
  // made inside that call: an inner color() inherits it, and the evaluator places a texture
  // once, at the outermost node that carries it. So it goes on a node with no transform of
  // its own, met before those inner nodes: one that has a transform or its own material is
  // wrapped in a group that carries the texture.
  if (material.texture && (node->material || node->transform != mat4(1.0))) {
    auto g = std::make_shared<Node>();
    g->loc = node->loc;
    g->name = node->name;
    g->children.push_back(std::move(node));
    g->material = material;
    return g;
  }
  // The inner material wins (color("red") color("blue") cube() is blue): the new material is
  // applied from outside, so a node that already carries one keeps it.
  if (node->material) return node;
  auto n = std::make_shared<Node>(*node);
  n->material = material;
  return n;
}

int dimension(const Node& node) {
  if (node.op == Op::leaf) return node.shape ? 2 : 3;
  int dim = 0;
  for (const auto& c : node.children) {
    if (!c) continue;
    const int d = dimension(*c);
    if (d == 0) continue;
    if (d < 0 || (dim != 0 && d != dim)) return -1;
    dim = d;
  }
  return dim;
}

int operating_dimension(const Node& node) {
  // Empty leaves do not count (as OpenSCAD skips empty geometry here).
  if (node.op == Op::leaf)
    return node.shape ? (node.shape->empty() ? 0 : 2) : (node.mesh && !node.mesh->triangles.empty() ? 3 : 0);
  for (const auto& c : node.children)
    if (c)
      if (const int d = operating_dimension(*c)) return d;
  return 0;
}

}  // namespace r3d::csg
