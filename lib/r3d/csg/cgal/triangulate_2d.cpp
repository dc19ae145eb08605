// Constrained Delaunay triangulation of a clean shape: every outline edge is a constraint,
// and a face is inside when an odd number of constraints separate it from the infinite face
// (outlines never cross, so this parity is the winding number). Exact predicates: no
// inconsistent orientation tests even for nearly collinear points.
#include "r3d/csg/triangulate_2d.h"

#include "r3d/csg/cgal/cdt_depths.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>


namespace r3d::csg {
namespace {

constexpr std::uint32_t kNoIndex = ~std::uint32_t(0);

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct VertexInfo {
  std::uint32_t index = kNoIndex;  // into Triangulation2d::points
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, K>;
struct FaceInfo {
  int depth = -1;  // constraints crossed from the infinite face; -1 until visited
};
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Should two constraints still meet (input not clean), the crossing is added as a vertex
// (its coordinates rounded) instead of failing.
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::Exact_predicates_tag>;

}  // namespace

Triangulation2d triangulate(const Polygon2d& shape) {
  Triangulation2d out;
  CDT cdt;
  CDT::Vertex_handle last;  // the point inserted last (its face handle stays valid, a face may not)
  for (const auto& o : shape.outlines) {
    if (o.size() < 3) continue;
    CDT::Vertex_handle first, prev;
    for (std::size_t i = 0; i < o.size(); ++i) {
      const std::uint32_t idx = std::uint32_t(out.points.size());
      out.points.push_back(o[i]);
      // The walk that locates a point starts at the last point's face: outline points come in
      // order, so each walk is short (from an arbitrary face it crossed the whole triangulation:
      // a 600-letter text() spent seconds here).
      CDT::Vertex_handle v = cdt.insert(K::Point_2(o[i].x, o[i].y), last != CDT::Vertex_handle() ? last->face() : CDT::Face_handle());
      if (v->info().index == kNoIndex) v->info().index = idx;  // a repeated point keeps its first index
      last = v;
      if (i == 0) first = v;
      else if (prev != v) cdt.insert_constraint(prev, v);
      prev = v;
    }
    if (prev != first) cdt.insert_constraint(prev, first);
  }
  cgal::mark_nesting_depths(cdt);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().index == kNoIndex) {  // where two constraints crossed
      v->info().index = std::uint32_t(out.points.size());
      out.points.emplace_back(v->point().x(), v->point().y());
    }
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().depth % 2 != 1) continue;
    std::array<std::uint32_t, 3> t{};
    for (int k = 0; k < 3; ++k) t[k] = f->vertex(k)->info().index;
    out.triangles.push_back(t);
  }
  return out;
}

}  // namespace r3d::csg
