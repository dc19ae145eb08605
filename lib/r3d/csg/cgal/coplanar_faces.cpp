// Coplanar faces merged and re-triangulated, exactly. Corefinement leaves every face it cut
// as a fan of triangles with vertices in the middle of flat areas and of straight edges (eight
// stacked cubes: 68 triangles where 12 describe the solid); rounded to doubles, such vertices
// make slivers, zero-area triangles and near T-junctions. Here the flat polygons of the solid
// (edge-connected coplanar triangles of one material and facing) lose every vertex that is
// not a corner of the solid, and each is triangulated again from its boundary alone, as
// CGAL's Nef-to-polygon-mesh conversion with triangulated faces would. A CGAL file.
#include "r3d/csg/cgal/cdt_depths.h"
#include "r3d/csg/cgal/exact_mesh_impl.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <unordered_map>

namespace r3d::csg::cgal {
namespace {

using VertexIndex = SurfaceMesh::Vertex_index;
using HalfedgeIndex = SurfaceMesh::Halfedge_index;

constexpr std::uint32_t kNone = ~std::uint32_t(0);

struct VertexInfo {
  std::uint32_t vertex = kNone;  // the Surface_mesh vertex
};
struct FaceInfo {
  int depth = -1;  // constraints crossed from the infinite face; -1 until visited
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Region boundaries never cross (they are edges of a valid solid): any crossing is a bug,
// and the throw makes the whole merge back off.
using CDT = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::No_constraint_intersection_tag>;

struct Failed {};

class Merger {
 public:
  explicit Merger(const SurfaceMesh& sm)
      : sm_(sm),
        mat_(sm.property_map<FaceIndex, int>(kMaterialProperty)),
        source_(sm.property_map<FaceIndex, std::int64_t>(kSourceFaceProperty)) {}

  // The merged mesh, or false when no vertex can go.
  bool run(SurfaceMesh& out) {
    find_candidates();
    keep_pinched_vertices();
    find_regions();
    find_removable_vertices();
    bool changed = false;
    for (std::size_t r = 0; r < region_faces_.size(); ++r) changed |= redo_[r] != 0;
    if (!changed) return false;
    std::vector<std::vector<std::array<std::uint32_t, 3>>> triangles(region_faces_.size());
    for (std::size_t r = 0; r < region_faces_.size(); ++r)
      if (redo_[r]) triangles[r] = triangulate(r);
    // Faces in the input's order; a re-triangulated region where its first face was.
    std::vector<VertexIndex> map(sm_.number_of_vertices());
    for (auto v : sm_.vertices())
      if (!removed_[v.idx()]) map[v.idx()] = out.add_vertex(sm_.point(v));
    MaterialMap mat = material_map(out);
    auto add = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, int m) {
      const FaceIndex f = out.add_face(map[a], map[b], map[c]);
      if (f == SurfaceMesh::null_face()) throw Failed{};
      mat[f] = m;
    };
    std::vector<char> emitted(region_faces_.size(), 0);
    for (auto f : sm_.faces()) {
      const std::uint32_t r = region_[f.idx()];
      const int m = material(f);
      if (!redo_[r]) {
        std::array<std::uint32_t, 3> v{};
        int k = 0;
        for (auto x : CGAL::vertices_around_face(sm_.halfedge(f), sm_)) v[k++] = x.idx();
        add(v[0], v[1], v[2], m);
      } else if (!emitted[r]) {
        emitted[r] = 1;
        for (const auto& t : triangles[r]) add(t[0], t[1], t[2], m);
      }
    }
    if (!CGAL::is_closed(out)) throw Failed{};
    return true;
  }

 private:
  int material(FaceIndex f) const { return mat_.second ? mat_.first[f] : 0; }
  const Point& point(VertexIndex v) const { return sm_.point(v); }

  // The face across h and h's own are one flat polygon: same material, coplanar, and not
  // folded onto each other (their third corners on opposite sides of the shared edge).
  bool flat_across(HalfedgeIndex h) const {
    const HalfedgeIndex o = sm_.opposite(h);
    const FaceIndex f = sm_.face(h), g = sm_.face(o);
    if (material(f) != material(g)) return false;
    // Two pieces of one input triangle (corefinement's cut faces): flat by construction.
    if (source_.second && source_.first[f] >= 0 && source_.first[f] == source_.first[g]) return true;
    const Point& u = point(sm_.source(h));
    const Point& v = point(sm_.target(h));
    const Point& x = point(sm_.target(sm_.next(h)));
    const Point& w = point(sm_.target(sm_.next(o)));
    return CGAL::coplanar(u, v, x, w) && CGAL::coplanar_orientation(u, v, x, w) == CGAL::NEGATIVE;
  }

  // Vertices that may be removable: their faces span at most two planes, judged on double
  // normals. Only a quick sieve (exact tests decide later), so it may err towards "maybe";
  // erring the other way only keeps a vertex. Exact coplanarity tests cost an exact
  // evaluation each time they hold (a sphere's quads), so edges between two vertices that
  // must stay are not tested at all: treating them as region borders splits a flat polygon
  // along an edge that stays anyway, which changes nothing.
  void find_candidates() {
    candidate_.assign(sm_.number_of_vertices(), 0);
    for (auto v : sm_.vertices()) {
      if (sm_.halfedge(v) == SurfaceMesh::null_halfedge()) continue;  // isolated: never merged
      vec3 planes[2];
      int groups = 0;
      bool maybe = true;
      for (auto f : CGAL::faces_around_target(sm_.halfedge(v), sm_)) {
        const HalfedgeIndex h = sm_.halfedge(f);
        const vec3 a = approx(sm_.source(h)), b = approx(sm_.target(h)), c = approx(sm_.target(sm_.next(h)));
        const vec3 n = glm::cross(b - a, c - a);
        const double len = glm::length(n);
        // The double normal's error from the points' rounding (relative 1e-16 of the largest
        // coordinate) against its length: a sliver's may point anywhere, no evidence either way.
        const double m = std::max({glm::length(a), glm::length(b), glm::length(c), 1e-300});
        const double error = 1e-15 * m * (glm::length(b - a) + glm::length(c - a) + glm::length(c - b));
        if (!(len > 1e6 * error)) continue;
        const vec3 u = n / len;
        bool known = false;
        for (int g = 0; g < groups; ++g) known |= glm::dot(u, planes[g]) > 1 - 1e-9;
        if (known) continue;
        if (groups == 2) {
          maybe = false;
          break;
        }
        planes[groups++] = u;
      }
      candidate_[v.idx()] = maybe;
    }
  }

  // Where the solid touches itself at a point (a corner on a face, two ridges crossing) the
  // mesh has one vertex per sheet there. Each stays: removed from the face's polygon, the
  // corner would touch a triangle inside instead of meeting the face at a shared vertex (which
  // the rounding check counts as an intersection). Only candidates can go, so only points
  // at a candidate's are compared (exactly, by the ordered map).
  void keep_pinched_vertices() {
    std::map<Point, VertexIndex> first;  // the first vertex at each candidate's point
    for (auto v : sm_.vertices())
      if (candidate_[v.idx()]) first.emplace(point(v), v);
    if (first.empty()) return;
    for (auto v : sm_.vertices()) {
      const auto it = first.find(point(v));
      if (it != first.end() && it->second != v) candidate_[it->second.idx()] = candidate_[v.idx()] = 0;
    }
  }

  vec3 approx(VertexIndex v) const {
    const Point& p = point(v);
    return vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  void find_regions() {
    const std::size_t nf = sm_.number_of_faces();
    std::vector<std::uint32_t> parent(nf);
    std::iota(parent.begin(), parent.end(), 0u);
    auto find = [&](std::uint32_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    for (auto e : sm_.edges()) {
      const HalfedgeIndex h = sm_.halfedge(e);
      if (sm_.is_border(h) || sm_.is_border(sm_.opposite(h))) throw Failed{};
      if (!candidate_[sm_.source(h).idx()] && !candidate_[sm_.target(h).idx()]) continue;
      if (!flat_across(h)) continue;
      const std::uint32_t a = find(sm_.face(h).idx()), b = find(sm_.face(sm_.opposite(h)).idx());
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
    // Regions numbered by their first face: deterministic.
    region_.assign(nf, kNone);
    for (std::uint32_t f = 0; f < nf; ++f) {
      const std::uint32_t root = find(f);
      if (region_[root] == kNone) {
        region_[root] = static_cast<std::uint32_t>(region_faces_.size());
        region_faces_.emplace_back();
      }
      region_[f] = region_[root];
      region_faces_[region_[f]].push_back(FaceIndex(f));
    }
    // Only regions that lose a vertex are triangulated again: any triangulation of a polygon
    // has the same number of triangles, so the others (a sphere's quads) are already minimal.
    redo_.assign(region_faces_.size(), 0);
  }

  bool boundary(HalfedgeIndex h) const {
    return region_[sm_.face(h).idx()] != region_[sm_.face(sm_.opposite(h)).idx()];
  }

  // A vertex the solid does not need: inside a flat polygon, or in the middle of a straight
  // edge between two of them.
  void find_removable_vertices() {
    removed_.assign(sm_.number_of_vertices(), 0);
    for (auto v : sm_.vertices()) {
      if (!candidate_[v.idx()]) continue;
      HalfedgeIndex edges[2];
      int count = 0;
      for (auto h : CGAL::halfedges_around_source(v, sm_))
        if (boundary(h)) {
          if (count < 2) edges[count] = h;
          ++count;
        }
      bool remove = count == 0;
      if (count == 2) {
        // (Two polygons of different materials in one plane can meet at a bend.)
        const Point& a = point(sm_.target(edges[0]));
        const Point& b = point(sm_.target(edges[1]));
        remove = CGAL::collinear(a, point(v), b) && CGAL::collinear_are_strictly_ordered_along_line(a, point(v), b);
      }
      if (!remove) continue;
      removed_[v.idx()] = 1;
      for (auto f : CGAL::faces_around_target(sm_.halfedge(v), sm_)) redo_[region_[f.idx()]] = 1;
    }
  }

  // The boundary of region r as segments between kept vertices, the region on their left.
  std::vector<std::array<std::uint32_t, 2>> boundary_segments(std::size_t r) const {
    std::vector<std::array<std::uint32_t, 2>> segments;
    for (FaceIndex f : region_faces_[r])
      for (auto h : CGAL::halfedges_around_face(sm_.halfedge(f), sm_)) {
        if (!boundary(h) || removed_[sm_.source(h).idx()]) continue;
        HalfedgeIndex cur = h;
        std::size_t steps = 0;
        while (removed_[sm_.target(cur).idx()]) {
          // Exactly two boundary edges meet at a removed vertex: go on along the other one.
          HalfedgeIndex next = SurfaceMesh::null_halfedge();
          for (auto g : CGAL::halfedges_around_source(sm_.target(cur), sm_))
            if (g != sm_.opposite(cur) && boundary(g)) next = g;
          if (next == SurfaceMesh::null_halfedge() || region_[sm_.face(next).idx()] != r) throw Failed{};
          cur = next;
          if (++steps > sm_.number_of_halfedges()) throw Failed{};
        }
        segments.push_back({sm_.source(h).idx(), sm_.target(cur).idx()});
      }
    return segments;
  }

  // Constrained Delaunay triangulation of region r from its boundary, in the coordinate plane
  // its normal points along most (the two kept coordinates in the order that keeps the
  // outside counter-clockwise). Exact: the projected points are the 3D coordinates themselves.
  std::vector<std::array<std::uint32_t, 3>> triangulate(std::size_t r) const {
    const FaceIndex f0 = region_faces_[r].front();
    const HalfedgeIndex h0 = sm_.halfedge(f0);
    const Point& p = point(sm_.source(h0));
    const Point& q = point(sm_.target(h0));
    const Point& s = point(sm_.target(sm_.next(h0)));
    const Kernel::Vector_3 n = CGAL::cross_product(q - p, s - p);
    int axis = 0;
    double best = -1;
    for (int d = 0; d < 3; ++d) {
      const double a = std::fabs(CGAL::to_double(n[d]));
      if (a > best) best = a, axis = d;
    }
    if (CGAL::is_zero(n[axis])) throw Failed{};
    int u = (axis + 1) % 3, w = (axis + 2) % 3;
    if (CGAL::is_negative(n[axis])) std::swap(u, w);
    auto project = [&](const Point& x) { return Kernel::Point_2(x[u], x[w]); };

    CDT cdt;
    std::unordered_map<std::uint32_t, CDT::Vertex_handle> handle;
    auto vertex = [&](std::uint32_t v) {
      auto [it, added] = handle.emplace(v, CDT::Vertex_handle());
      if (added) {
        it->second = cdt.insert(project(point(VertexIndex(v))));
        if (it->second->info().vertex != kNone) throw Failed{};  // two vertices at one point
        it->second->info().vertex = v;
      }
      return it->second;
    };
    // a, then b: the order of a call's arguments is unspecified (GCC and clang differ), and it
    // picks the diagonals where the points are cocircular (a rectangle).
    for (const auto& [a, b] : boundary_segments(r)) {
      const CDT::Vertex_handle va = vertex(a);
      cdt.insert_constraint(va, vertex(b));
    }
    if (cdt.number_of_vertices() != handle.size()) throw Failed{};
    mark_nesting_depths(cdt);

    // The new triangles must cover what the old ones did: equal projected areas, exactly.
    // On the exact numbers themselves (the points are settled): a sum of lazy numbers would
    // be a chain as long as the region, evaluated node by node (a plate with 400 holes: a
    // third of its boolean's time).
    using ExactFT = Kernel::Exact_kernel::FT;  // a value, not one of gmpxx's expression templates
    auto area2 = [&](const Point& pa, const Point& pb, const Point& pc) -> ExactFT {
      const auto &a = CGAL::exact(pa), &b = CGAL::exact(pb), &c = CGAL::exact(pc);
      return (b[u] - a[u]) * (c[w] - a[w]) - (b[w] - a[w]) * (c[u] - a[u]);
    };
    ExactFT before = 0, after = 0;
    for (FaceIndex f : region_faces_[r]) {
      const HalfedgeIndex h = sm_.halfedge(f);
      before += area2(point(sm_.source(h)), point(sm_.target(h)), point(sm_.target(sm_.next(h))));
    }
    std::vector<std::array<std::uint32_t, 3>> out;
    for (auto fh = cdt.finite_faces_begin(); fh != cdt.finite_faces_end(); ++fh) {
      if (fh->info().depth % 2 != 1) continue;
      std::array<std::uint32_t, 3> t{};
      for (int k = 0; k < 3; ++k) t[k] = fh->vertex(k)->info().vertex;
      after += area2(point(VertexIndex(t[0])), point(VertexIndex(t[1])), point(VertexIndex(t[2])));
      out.push_back(t);
    }
    if (out.empty() || before != after) throw Failed{};
    return out;
  }

  const SurfaceMesh& sm_;
  std::pair<SurfaceMesh::Property_map<FaceIndex, int>, bool> mat_;
  std::pair<SourceFaceMap, bool> source_;
  std::vector<std::uint32_t> region_;                // face -> region
  std::vector<std::vector<FaceIndex>> region_faces_;  // region -> faces, in index order
  std::vector<char> redo_;                           // region is re-triangulated
  std::vector<char> removed_;                        // vertex is dropped
  std::vector<char> candidate_;                      // vertex may be dropped (double sieve)
};

}  // namespace

bool merge_coplanar_faces(SurfaceMesh& sm) {
  if (sm.has_garbage()) sm.collect_garbage();
  if (sm.is_empty()) return false;
  try {
    SurfaceMesh out;
    if (!Merger(sm).run(out)) return false;
    sm = std::move(out);
    return true;
  } catch (const Failed&) {
    return false;  // leave the (valid, only finer) mesh as it was
  } catch (const std::exception&) {
    return false;  // a CGAL precondition or a constraint crossing: the same
  }
}

}  // namespace r3d::csg::cgal
