// The Nef_polyhedron_3 fallback: regularized exact booleans that accept non-manifold results
// (two cubes sharing an edge). The second and last file that includes CGAL.
//
// Nef polyhedra carry no per-face data, so the material of every result triangle is found
// geometrically: the input triangle (of either operand) that contains its centroid, exactly,
// preferring one with the same facing. Corefinement keeps materials by construction instead.
#include "r3d/csg/cgal/nef_types.h"

#include "r3d/csg/cgal/cdt_depths.h"
#include "r3d/math/saturate.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Projection_traits_3.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace r3d::csg::cgal {

namespace {

// Nef_polyhedron_3's constructor from a polygon mesh fills every closed component, whatever
// its orientation: a cavity's inner shell would be filled in (measured: cube minus a cube
// inside it came back as the full cube). So build one Nef per shell and take their symmetric
// difference: a point is inside the solid when an odd number of the (nested, or touching)
// shells enclose it.
Nef shells_nef(const std::vector<Point>& pts, const std::vector<SoupTriangle>& tris,
               const std::vector<std::vector<std::size_t>>& shells) {
  Nef result;
  bool first = true;
  for (const auto& members : shells) {
    SurfaceMesh part;
    std::map<std::uint32_t, SurfaceMesh::Vertex_index> vmap;
    auto vertex = [&](std::uint32_t i) {
      auto [it, added] = vmap.emplace(i, SurfaceMesh::Vertex_index());
      if (added) it->second = part.add_vertex(pts[i]);
      return it->second;
    };
    for (std::size_t t : members) {
      // In order (a call's arguments are evaluated in an unspecified one): the part's vertex
      // order, and so CGAL's, is the same whatever the compiler.
      const auto a = vertex(tris[t].v[0]), b = vertex(tris[t].v[1]);
      part.add_face(a, b, vertex(tris[t].v[2]));
    }
    Nef n(part);
    if (first) {
      result = n;
      first = false;
    } else {
      result = result.symmetric_difference(n);
    }
  }
  return result.regularization();
}

// The shells of a 2-manifold are its connected components.
Nef nef_from_manifold(const Impl& m) {
  std::vector<Point> pts;
  std::vector<SoupTriangle> tris;
  collect_soup(m, pts, tris);
  std::vector<std::uint32_t> parent(pts.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& t : tris) {
    parent[find(t.v[1])] = find(t.v[0]);
    parent[find(t.v[2])] = find(t.v[0]);
  }
  std::map<std::uint32_t, std::vector<std::size_t>> components;  // root -> triangles
  for (std::size_t i = 0; i < tris.size(); ++i) components[find(tris[i].v[0])].push_back(i);
  if (components.size() <= 1) return Nef(m.sm);
  std::vector<std::vector<std::size_t>> shells;
  for (auto& [root, members] : components) shells.push_back(std::move(members));
  return shells_nef(pts, tris, shells);
}

}  // namespace

const Nef& nef_of(const Impl& m) {
  // Only the manifold form can lack its Nef polyhedron (non-manifold solids are born as one).
  if (!m.nef) m.nef = std::make_shared<NefHolder>(NefHolder{nef_from_manifold(m)});
  return m.nef->nef;
}

namespace {

struct FacetFaceInfo {
  int depth = -1;  // loops crossed from outside the facet (mark_nesting_depths)
};

using FacetCdt = CGAL::Constrained_Delaunay_triangulation_2<
    CGAL::Projection_traits_3<Kernel>,
    CGAL::Triangulation_data_structure_2<
        CGAL::Triangulation_vertex_base_2<CGAL::Projection_traits_3<Kernel>>,
        CGAL::Constrained_triangulation_face_base_2<
            CGAL::Projection_traits_3<Kernel>,
            CGAL::Triangulation_face_base_with_info_2<FacetFaceInfo, CGAL::Projection_traits_3<Kernel>>>>,
    CGAL::Exact_predicates_tag>;

// What visit_shell_objects meets on one shell: its vertices and its halffacets, in CGAL's
// (deterministic) order.
struct ShellParts {
  std::vector<Nef::Vertex_const_handle> vertices;
  std::vector<Nef::Halffacet_const_handle> facets;
  void visit(Nef::Vertex_const_handle v) { vertices.push_back(v); }
  void visit(Nef::Halffacet_const_handle f) { facets.push_back(f); }
  void visit(Nef::Halfedge_const_handle) {}
  void visit(Nef::SHalfedge_const_handle) {}
  void visit(Nef::SHalfloop_const_handle) {}
  void visit(Nef::SFace_const_handle) {}
};

// A facet's boundary loops (with the solid's edges that lie inside it), and the vertices of
// the solid that lie inside it without an edge in it (where a notch's corner touches the face:
// the facet cycle is a shalfloop there). Those
// are kept as corners of the facet's triangles, so the solid's triangles that meet there
// share the vertex instead of touching a triangle inside. CGAL's own conversion
// (convert_nef_polyhedron_to_polygon_soup) reads such a cycle as an empty loop and crashes,
// found by fuzz_csg.
struct FacetBoundary {
  std::vector<std::vector<Point>> loops;
  std::vector<Point> inner_vertices;
};

FacetBoundary facet_boundary(Nef::Halffacet_const_handle f) {
  FacetBoundary out;
  for (auto fc = f->facet_cycles_begin(); fc != f->facet_cycles_end(); ++fc) {
    if (fc.is_shalfloop()) {
      const Nef::SHalfloop_const_handle loop(fc);
      out.inner_vertices.push_back(loop->incident_sface()->center_vertex()->point());
      continue;
    }
    const Nef::SHalfedge_const_handle first(fc);
    Nef::SHalfedge_around_facet_const_circulator c(first), end(c);
    std::vector<Point> loop;
    CGAL_For_all(c, end) loop.push_back(c->source()->center_vertex()->point());
    // A cycle of two is an edge of the solid lying inside the facet (a wedge standing on its
    // edge): a constraint too, so the facet's triangles have it as an edge. It encloses
    // nothing, so the nesting depths flow around it.
    out.loops.push_back(std::move(loop));
  }
  return out;
}

}  // namespace

// Each marked volume's shells, facet by facet: a triangle as it is, any other facet (more
// corners, holes or inner vertices) by a constrained triangulation in its plane, inside where
// an odd number of loops enclose. Every triangle is turned to face out of the volume, exactly:
// the visited halffacet bounds the marked volume, and its twin's normal points away from it.
void boundary_soup(const Nef& n, std::vector<Point>& points, std::vector<std::array<std::uint32_t, 3>>& tris) {
  std::map<Point, std::uint32_t> index;  // welded by exact position: shells may share vertices
  auto id = [&](const Point& p) {
    auto [it, added] = index.emplace(p, static_cast<std::uint32_t>(points.size()));
    if (added) points.push_back(p);
    return it->second;
  };
  auto emit = [&](const Point& a, const Point& b, const Point& c, const Kernel::Vector_3& outward) {
    const bool flip = CGAL::cross_product(b - a, c - a) * outward < 0;
    tris.push_back({id(a), id(flip ? c : b), id(flip ? b : c)});
  };
  // Only the marked volumes: the outside and cavities are unmarked (and their shells are the
  // solid's shells seen from the other side). The outside is not always the first volume
  // (measured after an intersection), so no volume is skipped by position.
  for (auto vol = n.volumes_begin(); vol != n.volumes_end(); ++vol) {
    if (!vol->mark()) continue;
    for (auto shell = vol->shells_begin(); shell != vol->shells_end(); ++shell) {
      ShellParts parts;
      n.visit_shell_objects(Nef::SFace_const_handle(shell), parts);
      for (const auto& v : parts.vertices) id(v->point());  // vertex order as CGAL walks the shell
      for (const auto& visited : parts.facets) {
        const Nef::Halffacet_const_handle f = visited->twin();
        const Kernel::Vector_3 outward = f->plane().orthogonal_vector();
        const FacetBoundary b = facet_boundary(f);
        if (b.loops.size() == 1 && b.loops[0].size() == 3 && b.inner_vertices.empty()) {
          emit(b.loops[0][0], b.loops[0][1], b.loops[0][2], outward);
          continue;
        }
        FacetCdt cdt{CGAL::Projection_traits_3<Kernel>(outward)};
        for (const auto& loop : b.loops)
          for (std::size_t i = 0; i < loop.size(); ++i)
            cdt.insert_constraint(loop[i], loop[(i + 1) % loop.size()]);
        for (const auto& p : b.inner_vertices) cdt.insert(p);
        mark_nesting_depths(cdt);
        for (auto t = cdt.finite_faces_begin(); t != cdt.finite_faces_end(); ++t)
          if (t->info().depth % 2 == 1)
            emit(t->vertex(0)->point(), t->vertex(1)->point(), t->vertex(2)->point(), outward);
      }
    }
  }
}

namespace {

struct Source {
  Point p, q, r;
  Kernel::Vector_3 normal;
  int material;
};

// A uniform grid over the result's bounding box holding the input triangles that overlap each
// cell (by their double bounding boxes, slightly enlarged).
class SourceGrid {
 public:
  SourceGrid(const Bounds& domain, std::size_t count) : domain_(domain) {
    const double cells = std::clamp(std::cbrt(static_cast<double>(count)), 1.0, 48.0);
    n_ = static_cast<int>(cells);
    const vec3 size = glm::max(domain.size(), vec3(1e-300));
    cell_ = size / double(n_);
    cells_.resize(static_cast<std::size_t>(n_) * n_ * n_);
  }
  void add(std::uint32_t id, const Bounds& b) {
    const double eps = 1e-9 * (glm::length(domain_.size()) + 1.0);
    const glm::ivec3 lo = cell_of(b.min - vec3(eps)), hi = cell_of(b.max + vec3(eps));
    for (int z = lo.z; z <= hi.z; ++z)
      for (int y = lo.y; y <= hi.y; ++y)
        for (int x = lo.x; x <= hi.x; ++x) cells_[index(x, y, z)].push_back(id);
  }
  const std::vector<std::uint32_t>& at(const vec3& p) const {
    const glm::ivec3 c = cell_of(p);
    return cells_[index(c.x, c.y, c.z)];
  }

 private:
  glm::ivec3 cell_of(const vec3& p) const {
    glm::ivec3 c;
    for (int d = 0; d < 3; ++d) {
      // Far outside for a domain thinner than doubles resolve (a sliver's): saturated.
      const double t = (p[d] - domain_.min[d]) / cell_[d];
      c[d] = static_cast<int>(std::clamp<std::int64_t>(grid_cell(t), 0, n_ - 1));
    }
    return c;
  }
  std::size_t index(int x, int y, int z) const { return (static_cast<std::size_t>(z) * n_ + y) * n_ + x; }

  Bounds domain_;
  int n_ = 1;
  vec3 cell_{1.0};
  std::vector<std::vector<std::uint32_t>> cells_;
};

vec3 approx(const Point& p) {
  return vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// Gives every result triangle the material of the input face it lies in.
void attribute_materials(const Impl& a, const Impl& b, const std::vector<Point>& points,
                         const std::vector<std::array<std::uint32_t, 3>>& tris, std::vector<SoupTriangle>& out) {
  std::vector<Source> sources;
  for (const Impl* m : {&a, &b}) {
    std::vector<Point> pts;
    std::vector<SoupTriangle> st;
    collect_soup(*m, pts, st);
    for (const auto& t : st) {
      const Point &p = pts[t.v[0]], &q = pts[t.v[1]], &r = pts[t.v[2]];
      sources.push_back({p, q, r, CGAL::cross_product(q - p, r - p), t.material});
    }
  }
  // One material in all: nothing to look up.
  const bool uniform = std::all_of(sources.begin(), sources.end(),
                                   [&](const Source& s) { return s.material == sources.front().material; });
  out.clear();
  out.reserve(tris.size());
  if (tris.empty()) return;
  if (sources.empty() || uniform) {
    const int m = sources.empty() ? 0 : sources.front().material;
    for (const auto& t : tris) out.push_back({t, m});
    return;
  }
  Bounds domain;
  for (const auto& p : points) domain.add(approx(p));
  SourceGrid grid(domain, sources.size());
  for (std::uint32_t i = 0; i < sources.size(); ++i) {
    Bounds bb;
    bb.add(approx(sources[i].p));
    bb.add(approx(sources[i].q));
    bb.add(approx(sources[i].r));
    grid.add(i, bb);
  }
  for (const auto& t : tris) {
    const Point &p = points[t[0]], &q = points[t[1]], &r = points[t[2]];
    const Point c = CGAL::centroid(p, q, r);
    const Kernel::Vector_3 n = CGAL::cross_product(q - p, r - p);
    int same = -1, opposite = -1;
    for (std::uint32_t id : grid.at(approx(c))) {
      const Source& s = sources[id];
      if (!Kernel::Triangle_3(s.p, s.q, s.r).has_on(c)) continue;
      if (CGAL::is_positive(CGAL::scalar_product(n, s.normal))) {
        same = static_cast<int>(id);
        break;
      }
      if (opposite < 0) opposite = static_cast<int>(id);
    }
    const int pick = same >= 0 ? same : opposite;
    out.push_back({t, pick >= 0 ? sources[pick].material : sources.front().material});
  }
}

}  // namespace

NefResult nef_boolean(const Impl& a, const Impl& b, BoolOp op) {
  const Nef& na = nef_of(a);
  const Nef& nb = nef_of(b);
  Nef r;
  switch (op) {
    case BoolOp::union_op: r = na.join(nb); break;
    case BoolOp::intersection: r = na.intersection(nb); break;
    case BoolOp::difference: r = na.difference(nb); break;
  }
  // Regularized: the closure of the interior, so lower-dimensional leftovers (the shared face
  // of two touching cubes' intersection) vanish as they do for a solid.
  r = r.regularization();
  NefResult result;
  std::vector<std::array<std::uint32_t, 3>> tris;
  boundary_soup(r, result.points, tris);
  attribute_materials(a, b, result.points, tris, result.triangles);
  result.nef = std::make_shared<NefHolder>(NefHolder{std::move(r)});
  return result;
}

NefResult nef_of_shells(const std::vector<Point>& points, const std::vector<SoupTriangle>& triangles,
                        const std::vector<std::vector<std::size_t>>& shells) {
  Nef n = shells_nef(points, triangles, shells);
  NefResult result;
  std::vector<std::array<std::uint32_t, 3>> tris;
  boundary_soup(n, result.points, tris);
  const int material = triangles.empty() ? 0 : triangles.front().material;
  for (const auto& t : tris) result.triangles.push_back({t, material});
  result.nef = std::make_shared<NefHolder>(NefHolder{std::move(n)});
  return result;
}

std::shared_ptr<NefHolder> transformed_nef(const NefHolder& n, const Kernel::Aff_transformation_3& t) {
  auto out = std::make_shared<NefHolder>(NefHolder{n.nef});
  out->nef.transform(t);
  return out;
}

}  // namespace r3d::csg::cgal
