// The exact solid rounded to doubles, made a clean surface again. Exact results can hold
// features smaller than doubles resolve (three cones and a sphere meeting almost, but not
// exactly, in one point): rounded, their vertices coincide or fall onto a line, which leaves
// zero-length edges and zero-area triangles that tools downstream (OpenMesh, slicing) cannot
// use. Those are collapsed and flipped away here with exact predicates on the doubles
// themselves, so what is degenerate is decided for the points that will be written. A CGAL
// file (only the inexact kernel).
#include "r3d/csg/cgal/exact_mesh_impl.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/boost/graph/helpers.h>

#include <map>

namespace r3d::csg::cgal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using DoubleMesh = CGAL::Surface_mesh<K::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;

bool has_degeneracies(const DoubleMesh& dm) {
  std::map<K::Point_3, int> seen;
  for (auto v : dm.vertices())
    if (!seen.emplace(dm.point(v), 0).second) return true;  // two vertices at one point
  for (auto f : dm.faces())
    if (PMP::is_degenerate_triangle_face(f, dm)) return true;
  return false;
}

}  // namespace

bool repair_rounded(std::vector<vec3>& points, std::vector<SoupTriangle>& triangles) {
  try {
    DoubleMesh dm;
    for (const auto& p : points) dm.add_vertex(K::Point_3(p.x, p.y, p.z));
    auto mat = dm.add_property_map<DoubleMesh::Face_index, int>("f:material", -1).first;
    for (const auto& t : triangles) {
      const auto f = dm.add_face(DoubleMesh::Vertex_index(t.v[0]), DoubleMesh::Vertex_index(t.v[1]),
                                 DoubleMesh::Vertex_index(t.v[2]));
      if (f == DoubleMesh::null_face()) return false;  // not a 2-manifold to begin with
      mat[f] = t.material;
    }
    if (!has_degeneracies(dm)) return true;  // nothing to do
    // Their return values only say whether everything was removed: checked below anyway.
    PMP::remove_degenerate_edges(dm);
    PMP::remove_degenerate_faces(dm);
    dm.collect_garbage();
    if (dm.is_empty() || !CGAL::is_valid_polygon_mesh(dm) || !CGAL::is_triangle_mesh(dm) || !CGAL::is_closed(dm) ||
        has_degeneracies(dm))
      return false;
    // Faces the repair made new take the material of a neighbour that has one.
    for (int pass = 0; pass < 8; ++pass) {
      bool missing = false;
      for (auto f : dm.faces()) {
        if (mat[f] >= 0) continue;
        for (auto h : CGAL::halfedges_around_face(dm.halfedge(f), dm)) {
          const int m = mat[dm.face(dm.opposite(h))];
          if (m >= 0) {
            mat[f] = m;
            break;
          }
        }
        missing |= mat[f] < 0;
      }
      if (!missing) break;
    }
    std::vector<vec3> out_points;
    out_points.reserve(dm.number_of_vertices());
    for (auto v : dm.vertices()) {
      const auto& p = dm.point(v);
      out_points.emplace_back(p.x(), p.y(), p.z());
    }
    std::vector<SoupTriangle> out_tris;
    out_tris.reserve(dm.number_of_faces());
    for (auto f : dm.faces()) {
      SoupTriangle t{{0, 0, 0}, std::max(mat[f], 0)};
      int k = 0;
      for (auto v : CGAL::vertices_around_face(dm.halfedge(f), dm)) t.v[k++] = v.idx();
      out_tris.push_back(t);
    }
    points = std::move(out_points);
    triangles = std::move(out_tris);
    return true;
  } catch (const std::exception&) {
    return false;  // CGAL gave up: keep the plain rounding
  }
}

}  // namespace r3d::csg::cgal
