// Minkowski sums: the hull of vertex sums when every operand is convex (that hull is the exact
// sum). Otherwise each non-convex operand is split into convex pieces (CGAL's
// convex_decomposition_3), every pair of pieces is summed as convex, and the sums are united
// by the CSG evaluator's corefinement: OpenSCAD's method, and several times faster than
// CGAL's minkowski_sum_3 (measured 5.2 s against 1.4 s for OpenSCAD on a frame plus a sphere),
// which stays as the fallback should the decomposition fail.
#include "r3d/csg/cgal/nef_types.h"
#include "r3d/csg/solids.h"

#include "r3d/core/cancel.h"
#include "r3d/csg/evaluate.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_decomposition_3.h>
#include <CGAL/exceptions.h>
#include <CGAL/minkowski_sum_3.h>

#include <map>

namespace r3d::csg {
namespace {

std::vector<vec3> unique_points(const std::vector<vec3>& in) {
  std::map<std::array<double, 3>, int> seen;
  std::vector<vec3> out;
  for (const auto& p : in)
    if (seen.emplace(std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0}, 0).second) out.push_back(p);
  return out;
}

Mesh convex_sum(const std::vector<Mesh>& operands) {
  std::vector<vec3> acc = unique_points(operands[0].positions);
  Mesh hull;
  for (std::size_t i = 1; i < operands.size(); ++i) {
    const std::vector<vec3> b = unique_points(operands[i].positions);
    std::vector<vec3> sums;
    sums.reserve(acc.size() * b.size());
    for (const auto& p : acc)
      for (const auto& q : b) sums.push_back(p + q);
    hull = convex_hull(sums);
    acc = hull.positions;  // only the hull's vertices matter for the next sum
  }
  return hull;
}

using Piece = std::vector<vec3>;  // a convex piece as its vertices

vec3 approx(const cgal::Point& p) {
  return vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

std::vector<Piece> convex_pieces(const Mesh& m, std::size_t index, const SourceLoc& loc, const std::string& name) {
  if (is_convex(m)) return {unique_points(m.positions)};
  cgal::FromMeshResult r = cgal::from_mesh(m, 0, {name + " operand " + std::to_string(index + 1), loc});
  cgal::Nef n = cgal::nef_of(*r.solid.impl());
  CGAL::convex_decomposition_3(n);
  std::vector<Piece> out;
  // The first volume is the outside; the marked ones are the convex pieces.
  for (auto v = ++n.volumes_begin(); v != n.volumes_end(); ++v) {
    if (!v->mark()) continue;
    CGAL::Polyhedron_3<cgal::Kernel> p;
    n.convert_inner_shell_to_polyhedron(v->shells_begin(), p);
    Piece piece;
    for (auto it = p.points_begin(); it != p.points_end(); ++it) piece.push_back(approx(*it));
    out.push_back(unique_points(piece));
  }
  return out;
}

Mesh pieces_sum(const std::vector<Mesh>& operands, const SourceLoc& loc, const std::string& name) {
  Mesh acc = operands[0];
  for (std::size_t i = 1; i < operands.size(); ++i) {
    const std::vector<Piece> a = convex_pieces(acc, i == 1 ? 0 : i - 1, loc, name);
    const std::vector<Piece> b = convex_pieces(operands[i], i, loc, name);
    std::vector<NodePtr> sums;
    for (const auto& pa : a)
      for (const auto& pb : b) {
        std::vector<vec3> pts;
        pts.reserve(pa.size() * pb.size());
        for (const auto& p : pa)
          for (const auto& q : pb) pts.push_back(p + q);
        Mesh h = convex_hull(pts);
        if (!h.triangles.empty()) sums.push_back(leaf(std::move(h), loc, name));
      }
    Diagnostics quiet;  // rounding notes about the pieces' union would only confuse
    acc = Mesh();
    for (const auto& part : evaluate(make(Op::union_op, std::move(sums), loc, name), quiet)) acc.append(part.mesh);
  }
  return acc;
}

Mesh nef_sum(const std::vector<Mesh>& operands, const SourceLoc& loc, const std::string& name) {
  cgal::Nef acc;
  for (std::size_t i = 0; i < operands.size(); ++i) {
    cgal::FromMeshResult r = cgal::from_mesh(operands[i], 0, {name + " operand " + std::to_string(i + 1), loc});
    cgal::Nef n = cgal::nef_of(*r.solid.impl());
    acc = i == 0 ? n : CGAL::minkowski_sum_3(acc, n);
  }
  acc = acc.regularization();
  std::vector<cgal::Point> pts;
  std::vector<std::array<std::uint32_t, 3>> tris;
  cgal::boundary_soup(acc, pts, tris);
  Mesh out;
  out.positions.reserve(pts.size());
  for (auto& p : pts) {
    CGAL::exact(p);  // tightens the double approximation to the nearest doubles
    out.positions.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  for (const auto& t : tris) out.triangles.push_back({t[0], t[1], t[2]});
  return out;
}

}  // namespace

Mesh minkowski(const std::vector<Mesh>& operands, const SourceLoc& loc, const std::string& name) {
  if (operands.empty()) return {};
  if (operands.size() == 1) return operands[0];
  bool all_convex = true;
  for (const auto& m : operands) all_convex = all_convex && is_convex(m);
  if (all_convex) return convex_sum(operands);
  try {
    try {
      return pieces_sum(operands, loc, name);
    } catch (const GeometryError&) {
      throw;  // an operand that is not a solid: the same answer from the fallback
    } catch (const CancelledError&) {
      throw;
    } catch (const std::exception&) {
      return nef_sum(operands, loc, name);
    }
  } catch (const Error&) {
    throw;
  } catch (const CGAL::Failure_exception& e) {
    throw GeometryError(name + ": the Minkowski sum failed (CGAL: " + e.message() + ")", loc);
  } catch (const std::exception& e) {
    throw GeometryError(name + ": the Minkowski sum failed (" + std::string(e.what()) + ")", loc);
  }
}

}  // namespace r3d::csg
