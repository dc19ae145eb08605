// hull() and minkowski() (OpenSCAD 2021.01): the children are evaluated when the module is
// instantiated and the result becomes one leaf (a closed mesh, or a 2D shape).
#include "r3d/csg/evaluate_2d.h"
#include "r3d/csg/solids.h"
#include "r3d/lang/solid_modules.h"

#include <algorithm>

namespace r3d::lang {
namespace {

// The points OpenSCAD takes the 2D hull of: each child's own shape, so a primitive's outline
// as it is (transforms applied to x and y), anything that unites shapes clipped first
// (evaluate_2d puts it on the clipping grid).
void hull_points_2d(const csg::NodePtr& node, const mat4& parent, Diagnostics& diag, std::vector<vec2>& out) {
  if (!node) return;
  const mat4 m = parent * node->transform;
  if (node->op == csg::Op::leaf) {
    if (node->shape)
      for (const auto& o : node->shape->outlines)
        for (const auto& p : o)
          out.emplace_back(m[0][0] * p.x + m[1][0] * p.y + m[3][0], m[0][1] * p.x + m[1][1] * p.y + m[3][1]);
    return;
  }
  if ((node->op == csg::Op::group || node->op == csg::Op::union_op) && node->children.size() == 1) {
    hull_points_2d(node->children.front(), m, diag, out);
    return;
  }
  for (const auto& o : csg::evaluate_2d(csg::transformed(node, parent), diag).outlines) out.insert(out.end(), o.begin(), o.end());
}

// The 3D children (2D ones dropped with OpenSCAD's warning when both kinds are present).
std::vector<csg::NodePtr> children_of_dimension(ModuleCall& c, int& dim) {
  std::vector<csg::NodePtr> kids = c.children(), two, three;
  for (auto& k : kids) {
    if (!k) continue;
    const int d = csg::dimension(*k);
    if (d == 2) two.push_back(k);
    else if (d == 3 || d == -1) three.push_back(k);
  }
  if (!two.empty() && !three.empty())
    c.warn(c.name() + "(): mixing 2D and 3D objects is not supported; the 2D objects are ignored");
  dim = three.empty() ? (two.empty() ? 0 : 2) : 3;
  return three.empty() ? two : three;
}

csg::NodePtr m_hull(ModuleCall& c) {
  c.bind({});
  int dim = 0;
  auto kids = children_of_dimension(c, dim);
  if (kids.empty()) return nullptr;
  if (dim == 2) {
    std::vector<vec2> pts;
    for (const auto& k : kids) hull_points_2d(k, mat4(1.0), c.ev.diagnostics(), pts);
    Polygon2d shape;
    Outline2d o = csg::convex_hull_2d(pts);
    if (o.empty()) return nullptr;
    shape.outlines.push_back(std::move(o));
    shape.sanitized = true;
    return csg::leaf2d(std::move(shape), c.loc(), "hull");
  }
  auto g = group_of(std::move(kids), c.loc(), "hull");
  c.ev.step_exact_csg(*g, c.loc());
  Mesh m = csg::convex_hull(csg::solid_points(g, c.ev.diagnostics()));
  if (m.triangles.empty()) return nullptr;  // the points do not span a volume
  return csg::valid_leaf(std::move(m), c.loc(), "hull");
}

csg::NodePtr m_minkowski(ModuleCall& c) {
  c.bind({"convexity"});
  int dim = 0;
  auto kids = children_of_dimension(c, dim);
  if (kids.empty()) return nullptr;
  if (kids.size() == 1) return kids.front();
  if (dim == 2) {
    std::vector<Polygon2d> shapes;
    for (const auto& k : kids) {
      Polygon2d s = csg::evaluate_2d(k, c.ev.diagnostics());
      if (!s.empty()) shapes.push_back(std::move(s));
    }
    if (shapes.empty()) return nullptr;
    // EvalOptions::max_steps: every point of one meets every point of the next.
    std::uint64_t cost = 1;
    for (const auto& s : shapes) cost = std::min<std::uint64_t>(cost * std::max<std::size_t>(1, s.point_count()), 1ull << 40);
    c.ev.step(c.loc(), cost);
    return csg::leaf2d(csg::minkowski_2d(shapes, c.loc()), c.loc(), "minkowski");
  }
  // EvalOptions::max_steps: a Minkowski sum costs about the product of its operands' sizes.
  std::uint64_t cost = 1000;
  for (const auto& k : kids) cost = std::min<std::uint64_t>(cost * std::max<std::uint64_t>(1, Evaluator::triangles_in(*k)), 1ull << 40);
  c.ev.step(c.loc(), cost);
  std::vector<Mesh> operands;
  for (const auto& k : kids) {
    Mesh m = csg::solid_mesh(k, c.ev.diagnostics());
    if (!m.triangles.empty()) operands.push_back(std::move(m));
  }
  if (operands.empty()) return nullptr;
  Mesh sum = csg::minkowski(operands, c.loc(), "minkowski");
  if (sum.triangles.empty()) return nullptr;
  return csg::leaf(std::move(sum), c.loc(), "minkowski");
}

}  // namespace

void add_solid_modules(Builtins& b) {
  b.modules["hull"] = m_hull;
  b.modules["minkowski"] = m_minkowski;
  b.modules["surface"] = m_surface;
  b.modules["import"] = m_import;
  b.functions["dxf_dim"] = f_dxf_dim;
  b.functions["dxf_cross"] = f_dxf_cross;
}

}  // namespace r3d::lang
