// 2D CSG the way OpenSCAD 2021.01 does it: each node's children are combined in the node's own
// frame (by Clipper, only when there is more than one child), then the node's transform is
// applied in double precision. A lone child is passed through untouched, so a circle keeps
// its exact vertices until a boolean snaps it to Clipper's grid.
#include "r3d/csg/evaluate_2d.h"

#include "r3d/core/cancel.h"
#include "r3d/csg/clipper_paths.h"

#include <algorithm>
#include <cmath>

namespace r3d::csg {
namespace {

bool finite(const mat4& m) {
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      if (!std::isfinite(m[i][j])) return false;
  return true;
}

// The xy part of the 4x4 (OpenSCAD drops z and the third row and column).
Polygon2d transform_2d(Polygon2d shape, const mat4& m, const Node& n, Diagnostics& diag) {
  if (m == mat4(1.0) || shape.empty()) return shape;
  if (!finite(m)) {
    diag.warn("Transformation matrix contains Not-a-Number and/or Infinity - removing object.", n.loc);
    return Polygon2d{{}, true};
  }
  const double a = m[0][0], b = m[1][0], c = m[0][1], d = m[1][1], tx = m[3][0], ty = m[3][1];
  const double det = a * d - b * c;
  if (det == 0) {
    diag.warn("Scaling a 2D object with 0 - removing object", n.loc);
    return Polygon2d{{}, true};
  }
  for (auto& o : shape.outlines) {
    for (vec2& v : o) v = vec2(a * v.x + b * v.y + tx, c * v.x + d * v.y + ty);
    // A mirror turns every outline around; turn them back so orientation still tells holes.
    if (det < 0) std::reverse(o.begin(), o.end());
  }
  return shape;
}

class Evaluator2d {
 public:
  explicit Evaluator2d(Diagnostics& diag) : diag_(diag) {}

  // The node's shape in its parent's frame.
  Polygon2d eval(const Node& n) {
    check_cancelled();  // per node: a clipping of many shapes is a long loop
    Polygon2d local;
    if (n.op == Op::leaf) {
      if (n.shape) local = n.shape->sanitized ? *n.shape : sanitize(*n.shape, n.loc);
      else local.sanitized = true;
    } else {
      local = combine(n);
    }
    return transform_2d(std::move(local), n.transform, n, diag_);
  }

 private:
  Polygon2d combine(const Node& n) {
    std::vector<Polygon2d> kids;
    for (const auto& ch : n.children) {
      if (!ch) continue;
      if (operating_dimension(*ch) == 3) {
        diag_.warn("Ignoring 3D child object for 2D operation", ch->loc);
        kids.emplace_back();
        continue;
      }
      kids.push_back(eval(*ch));
    }
    if (kids.empty()) return Polygon2d{{}, true};
    if (kids.size() == 1) return std::move(kids.front());
    Clip op = Clip::union_op;
    if (n.op == Op::difference) op = Clip::difference;
    if (n.op == Op::intersection) op = Clip::intersection;
    if ((op != Clip::union_op && kids.front().empty()) || (op == Clip::intersection && any_empty(kids)))
      return Polygon2d{{}, true};
    std::vector<ClipperLib::Paths> paths;
    for (const auto& k : kids)
      if (!k.empty()) paths.push_back(to_paths(k, n.loc));
    return clip(paths, op, n.loc);
  }

  static bool any_empty(const std::vector<Polygon2d>& v) {
    return std::any_of(v.begin(), v.end(), [](const Polygon2d& p) { return p.empty(); });
  }

  Diagnostics& diag_;
};

}  // namespace

Polygon2d evaluate_2d(const NodePtr& root, Diagnostics& diagnostics) {
  if (!root) return Polygon2d{{}, true};
  Evaluator2d ev(diagnostics);
  Polygon2d out = ev.eval(*root);
  out.sanitized = true;
  return out;
}

}  // namespace r3d::csg
