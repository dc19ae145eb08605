// Exact solids: input checks, corefinement booleans with per-face materials, rounding.
// One of the files that include CGAL (see sources.cmake).
#include "r3d/core/cancel.h"
#include "r3d/core/thread_pool.h"
#include "r3d/csg/cgal/box_pairs.h"
#include "r3d/csg/cgal/exact_mesh_impl.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/exceptions.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <numeric>
#include <tuple>
#include <unordered_map>

namespace r3d::csg::cgal {

namespace PMP = CGAL::Polygon_mesh_processing;
// For checks of double meshes: exact predicates on the doubles as they are.
using DoubleKernel = CGAL::Exact_predicates_inexact_constructions_kernel;

// ---- ExactMesh ----

ExactMesh::ExactMesh() = default;
ExactMesh::ExactMesh(std::shared_ptr<const Impl> impl) : impl_(std::move(impl)) {}
ExactMesh::~ExactMesh() = default;
ExactMesh::ExactMesh(const ExactMesh&) = default;
ExactMesh& ExactMesh::operator=(const ExactMesh&) = default;
ExactMesh::ExactMesh(ExactMesh&&) noexcept = default;
ExactMesh& ExactMesh::operator=(ExactMesh&&) noexcept = default;

bool ExactMesh::empty() const { return !impl_ || impl_->face_count == 0; }
std::size_t ExactMesh::face_count() const { return impl_ ? impl_->face_count : 0; }
Bounds ExactMesh::bounds() const { return impl_ ? impl_->bounds : Bounds{}; }
bool ExactMesh::non_manifold() const { return impl_ && !impl_->manifold; }

namespace {

std::string who(const Origin& o) { return o.name.empty() ? std::string("mesh") : o.name; }

GeometryError input_error(const Origin& o, const std::string& what) {
  return GeometryError(who(o) + ": " + what + "; booleans need a closed surface that bounds a volume", o.loc);
}

// Doubles as a welding key; -0 and +0 are the same point.
struct Key {
  double x, y, z;
  bool operator==(const Key& k) const { return x == k.x && y == k.y && z == k.z; }
};
struct KeyHash {
  std::size_t operator()(const Key& k) const {
    auto bits = [](double d) {
      d += 0.0;  // -0 -> +0
      std::uint64_t u;
      std::memcpy(&u, &d, sizeof u);
      return u;
    };
    std::uint64_t h = bits(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= bits(k.y) + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2);
    h ^= bits(k.z) + 0x94D049BB133111EBull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// Welds a double mesh by exact position: unique points and triangles of indices into them.
// Triangles that repeat a corner after welding are dropped (they are edges, not faces), and
// so are the points no triangle uses (a polyhedron's unused points, as OpenSCAD ignores
// them): a vertex without a face has no halfedge, and CGAL's volume_connected_components
// (inside orient_to_bound_a_volume) reads the face of every vertex's halfedge, so one such
// vertex crashed it (SIGSEGV, OpenSCAD's issue 802).
void weld(const Mesh& mesh, std::vector<vec3>& points, std::vector<std::array<std::size_t, 3>>& tris) {
  std::unordered_map<Key, std::size_t, KeyHash> index;
  std::vector<vec3> unique;
  std::vector<std::size_t> remap(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const vec3& p = mesh.positions[i];
    auto [it, added] = index.emplace(Key{p.x, p.y, p.z}, unique.size());
    if (added) unique.push_back(p);
    remap[i] = it->second;
  }
  std::vector<bool> used(unique.size(), false);
  for (const auto& t : mesh.triangles) {
    const std::array<std::size_t, 3> w{remap[t.x], remap[t.y], remap[t.z]};
    if (w[0] == w[1] || w[1] == w[2] || w[0] == w[2]) continue;
    for (std::size_t v : w) used[v] = true;
    tris.push_back(w);
  }
  // The used points keep their order (that of their first appearance in the mesh).
  std::vector<std::size_t> kept(unique.size());
  for (std::size_t i = 0; i < unique.size(); ++i)
    if (used[i]) {
      kept[i] = points.size();
      points.push_back(unique[i]);
    }
  for (auto& t : tris)
    for (auto& v : t) v = kept[v];
}

Bounds exact_bounds(const std::vector<Point>& pts) {
  Bounds b;
  for (const auto& p : pts) {
    const auto x = CGAL::to_interval(p.x()), y = CGAL::to_interval(p.y()), z = CGAL::to_interval(p.z());
    b.add(vec3(x.first, y.first, z.first));
    b.add(vec3(x.second, y.second, z.second));
  }
  return b;
}

Bounds exact_bounds(const SurfaceMesh& sm) {
  std::vector<Point> pts;
  pts.reserve(sm.number_of_vertices());
  for (auto v : sm.vertices()) pts.push_back(sm.point(v));
  return exact_bounds(pts);
}

// Computes the exact coordinates of every vertex: this ends the lazy construction history
// (CGAL prunes it), so long chains of booleans neither grow memory nor re-evaluate old work.
// In parallel pieces: CGAL's lazy numbers evaluate each node once, under a lock of its own.
void settle(SurfaceMesh& sm) {
  if (sm.has_garbage()) sm.collect_garbage();
  parallel_ranges(sm.number_of_vertices(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) CGAL::exact(sm.point(SurfaceMesh::Vertex_index(std::uint32_t(i))));
  }, 0, 4096);
}

// CGAL's corefinement and Nef booleans order their output partly by memory addresses
// (measured: the same scene exported the same solid with its faces in another order when the
// heap was laid out differently), so results are rebuilt in an order that depends on the
// geometry only: vertices by exact position, each face from its smallest vertex, faces by
// their vertices. Every later step (coplanar merging, rounding, output) follows this order.
bool point_less(const Point& a, const Point& b) { return CGAL::compare_xyz(a, b) == CGAL::SMALLER; }

void canonical_order(SurfaceMesh& sm) {
  if (sm.has_garbage()) sm.collect_garbage();
  std::vector<SurfaceMesh::Vertex_index> order(sm.vertices().begin(), sm.vertices().end());
  std::stable_sort(order.begin(), order.end(),
                   [&](auto a, auto b) { return point_less(sm.point(a), sm.point(b)); });
  std::vector<std::uint32_t> rank(sm.number_of_vertices());
  for (std::size_t i = 0; i < order.size(); ++i) rank[order[i].idx()] = static_cast<std::uint32_t>(i);
  const MaterialMap mat = material_map(sm);
  const auto source = sm.property_map<FaceIndex, std::int64_t>(kSourceFaceProperty);
  SurfaceMesh out;
  for (auto v : order) out.add_vertex(sm.point(v));
  MaterialMap out_mat = material_map(out);
  // Each face as its vertex ranks (from the smallest) with its material; triangles (all of
  // corefinement's faces) in fixed arrays, which sort as the rings would.
  struct Keyed {
    std::array<std::uint32_t, 3> ring;
    int material;
    FaceIndex face;
    bool operator<(const Keyed& k) const { return std::tie(ring, material) < std::tie(k.ring, k.material); }
  };
  std::vector<Keyed> triangles;
  triangles.reserve(sm.number_of_faces());
  bool all_triangles = true;
  for (auto f : sm.faces()) {
    Keyed k{{0, 0, 0}, mat[f], f};
    std::size_t n = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (n < 3) k.ring[n] = rank[v.idx()];
      ++n;
    }
    if (n != 3) {
      all_triangles = false;
      break;
    }
    std::rotate(k.ring.begin(), std::min_element(k.ring.begin(), k.ring.end()), k.ring.end());
    triangles.push_back(k);
  }
  if (all_triangles) {
    std::sort(triangles.begin(), triangles.end());
    SourceFaceMap out_source;
    if (source.second) out_source = source_face_map(out);
    for (const auto& k : triangles) {
      const FaceIndex f = out.add_face(SurfaceMesh::Vertex_index(k.ring[0]), SurfaceMesh::Vertex_index(k.ring[1]),
                                       SurfaceMesh::Vertex_index(k.ring[2]));
      if (f == SurfaceMesh::null_face()) return;  // cannot happen for a valid mesh: keep sm as it was
      out_mat[f] = k.material;
      if (source.second) out_source[f] = source.first[k.face];
    }
    sm = std::move(out);
    return;
  }
  std::vector<std::pair<std::vector<std::uint32_t>, int>> keyed;
  keyed.reserve(sm.number_of_faces());
  for (auto f : sm.faces()) {
    std::vector<std::uint32_t> ring;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) ring.push_back(rank[v.idx()]);
    std::rotate(ring.begin(), std::min_element(ring.begin(), ring.end()), ring.end());
    keyed.emplace_back(std::move(ring), mat[f]);
  }
  std::sort(keyed.begin(), keyed.end());
  std::vector<SurfaceMesh::Vertex_index> ring;
  for (const auto& [r, m] : keyed) {
    ring.clear();
    for (std::uint32_t i : r) ring.push_back(SurfaceMesh::Vertex_index(i));
    const FaceIndex f = out.add_face(ring);
    if (f == SurfaceMesh::null_face()) return;  // cannot happen for a valid mesh: keep sm as it was
    out_mat[f] = m;
  }
  sm = std::move(out);
}

void canonical_order(std::vector<Point>& points, std::vector<SoupTriangle>& triangles) {
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return point_less(points[a], points[b]); });
  std::vector<std::uint32_t> rank(points.size());
  std::vector<Point> sorted;
  sorted.reserve(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    rank[order[i]] = static_cast<std::uint32_t>(i);
    sorted.push_back(points[order[i]]);
  }
  for (auto& t : triangles) {
    for (auto& v : t.v) v = rank[v];
    std::rotate(t.v.begin(), std::min_element(t.v.begin(), t.v.end()), t.v.end());
  }
  std::sort(triangles.begin(), triangles.end(),
            [](const SoupTriangle& a, const SoupTriangle& b) { return std::tie(a.v, a.material) < std::tie(b.v, b.material); });
  points = std::move(sorted);
}

std::shared_ptr<Impl> manifold_impl(SurfaceMesh&& sm) {
  auto impl = std::make_shared<Impl>();
  impl->manifold = true;
  impl->sm = std::move(sm);
  impl->face_count = impl->sm.number_of_faces();
  impl->bounds = exact_bounds(impl->sm);
  return impl;
}

// Tracks the material id of every face through corefinement: split faces pass theirs on to
// the sub-faces, faces copied into the output keep the one of their source.
// The input triangle of each face goes along the same way (kSourceFaceProperty).
struct MaterialVisitor : PMP::Corefinement::Default_visitor<SurfaceMesh> {
  struct State {
    const SurfaceMesh* mesh[2] = {nullptr, nullptr};
    MaterialMap map[2];
    SourceFaceMap source[2];
    int pending = 0;
    std::int64_t pending_source = -1;
    std::size_t steps = 0;
  };
  State* state;
  explicit MaterialVisitor(State* s) : state(s) {}

  // The map of one of the two operands, or of a mesh CGAL made itself (when the output is an
  // operand, faces may be copied from a temporary copy of it, which carries the property too):
  // never the other operand's map, whose indices would be out of range.
  MaterialMap of(const SurfaceMesh& tm) const {
    if (&tm == state->mesh[0]) return state->map[0];
    if (&tm == state->mesh[1]) return state->map[1];
    return material_map(const_cast<SurfaceMesh&>(tm));
  }
  SourceFaceMap source_of(const SurfaceMesh& tm) const {
    if (&tm == state->mesh[0]) return state->source[0];
    if (&tm == state->mesh[1]) return state->source[1];
    return source_face_map(const_cast<SurfaceMesh&>(tm));
  }
  void before_subface_creations(FaceIndex f, SurfaceMesh& tm) {
    state->pending = of(tm)[f];
    state->pending_source = source_of(tm)[f];
  }
  void after_subface_created(FaceIndex f, SurfaceMesh& tm) {
    of(tm)[f] = state->pending;
    source_of(tm)[f] = state->pending_source;
  }
  void after_face_copy(FaceIndex src_face, const SurfaceMesh& src, FaceIndex tgt_face, SurfaceMesh& tgt) {
    of(tgt)[tgt_face] = of(src)[src_face];
    source_of(tgt)[tgt_face] = source_of(src)[src_face];
  }
  // Cancellation points inside corefinement's long loops (core/cancel.h).
  void progress_filtering_intersections(double) const { poll(); }
  void edge_face_intersections_step() const { poll(); }
  void intersection_of_coplanar_faces_step() const { poll(); }
  void triangulating_faces_step() const { poll(); }
  void build_output_step() const { poll(); }
  void poll() const {
    if (++state->steps % 256 == 0) check_cancelled();
  }
};

// Returns false when corefinement refuses (its result would not be a 2-manifold).
bool corefine(const Impl& a, const Impl& b, BoolOp op, SurfaceMesh& out) {
  // The result goes into a mesh of its own, not into the first operand: in place, CGAL 5.5
  // left some results (a molecule's touching spheres and sticks) that collect_garbage()
  // crashed on.
  SurfaceMesh first = a.sm, second = b.sm;
  out.clear();
  MaterialVisitor::State state;
  state.mesh[0] = &first;
  state.mesh[1] = &second;
  state.map[0] = material_map(first);
  state.map[1] = material_map(second);
  state.source[0] = source_face_map(first);
  state.source[1] = source_face_map(second);
  const std::int64_t offset = std::int64_t(first.number_of_faces() + first.number_of_removed_faces());
  for (auto f : first.faces()) state.source[0][f] = std::int64_t(f.idx());
  for (auto f : second.faces()) state.source[1][f] = offset + std::int64_t(f.idx());
  material_map(out);
  source_face_map(out);
  MaterialVisitor visitor(&state);
  // No self-intersection test here: every operand passed from_mesh's, or is an earlier exact
  // result (or one moved by an invertible map), and so cannot cross itself. CGAL's test of
  // both operands cost as much as the boolean itself.
  const auto np1 = CGAL::parameters::visitor(visitor);
  bool ok = false;
  switch (op) {
    case BoolOp::union_op: ok = PMP::corefine_and_compute_union(first, second, out, np1); break;
    case BoolOp::intersection: ok = PMP::corefine_and_compute_intersection(first, second, out, np1); break;
    case BoolOp::difference: ok = PMP::corefine_and_compute_difference(first, second, out, np1); break;
  }
  if (!ok) return false;
  // Such results also came back with vertices no face uses; and should one ever come back
  // open, the Nef path is asked instead.
  PMP::remove_isolated_vertices(out);
  out.collect_garbage();
  if (!CGAL::is_valid_polygon_mesh(out) || !CGAL::is_closed(out)) return false;
  settle(out);
  canonical_order(out);
  merge_coplanar_faces(out);  // corefinement's fans of triangles back to the solid's faces
  if (auto source = out.property_map<FaceIndex, std::int64_t>(kSourceFaceProperty); source.second)
    out.remove_property_map(source.first);  // only the merge uses it
  return true;
}

std::shared_ptr<Impl> from_nef_result(NefResult&& r) {
  canonical_order(r.points, r.triangles);
  // A 2-manifold result goes back to a Surface_mesh, so later booleans can corefine again.
  std::vector<std::array<std::size_t, 3>> polys;
  polys.reserve(r.triangles.size());
  for (const auto& t : r.triangles) polys.push_back({t.v[0], t.v[1], t.v[2]});
  auto impl = std::make_shared<Impl>();
  impl->nef = r.nef;
  if (!r.triangles.empty() && PMP::is_polygon_soup_a_polygon_mesh(polys)) {
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(r.points, polys, sm);
    // polygon_soup_to_polygon_mesh adds the faces in soup order.
    if (sm.number_of_faces() == r.triangles.size()) {
      MaterialMap mat = material_map(sm);
      std::size_t i = 0;
      for (auto f : sm.faces()) mat[f] = r.triangles[i++].material;
      merge_coplanar_faces(sm);
      impl->manifold = true;
      impl->sm = std::move(sm);
      impl->face_count = impl->sm.number_of_faces();
      impl->bounds = exact_bounds(impl->sm);
      return impl;
    }
  }
  impl->manifold = false;
  impl->points = std::move(r.points);
  impl->triangles = std::move(r.triangles);
  impl->face_count = impl->triangles.size();
  impl->bounds = exact_bounds(impl->points);
  return impl;
}

Kernel::FT exact_volume(const std::vector<Point>& pts, const std::vector<SoupTriangle>& tris) {
  Kernel::FT v = 0;
  if (pts.empty()) return v;
  const Point& o = pts.front();
  for (const auto& t : tris) v += CGAL::volume(o, pts[t.v[0]], pts[t.v[1]], pts[t.v[2]]);
  return v;
}

// Degenerate triangles plus the pairs of triangles that intersect, of welded triangles (vertex
// indices into dpoints; pts the same points): triangles sharing vertices may touch there. The
// inexact-constructions kernel's filtered predicates are exact on doubles, at a fraction of
// the cost of the exact kernel's lazy numbers; the pairs are tested in parallel (box_pairs.h).
std::size_t crossings(const std::vector<vec3>& dpoints, const std::vector<DoubleKernel::Point_3>& pts,
                      const std::vector<std::array<std::size_t, 3>>& tris) {
  using K = DoubleKernel;
  std::size_t count = 0;
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> boxes;
  boxes.reserve(tris.size());
  for (std::size_t i = 0; i < tris.size(); ++i) {
    const auto& t = tris[i];
    if (CGAL::collinear(pts[t[0]], pts[t[1]], pts[t[2]])) {
      ++count;  // degenerate: no well-defined plane
      continue;
    }
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min({dpoints[t[0]][d], dpoints[t[1]][d], dpoints[t[2]][d]});
      hi[d] = std::max({dpoints[t[0]][d], dpoints[t[1]][d], dpoints[t[2]][d]});
    }
    boxes.emplace_back(lo, hi, i);
  }
  auto hit = [&](const Box& ba, const Box& bb) -> std::size_t {
    const auto& s = tris[ba.info()];
    const auto& t = tris[bb.info()];
    // Shared corners (by index after welding).
    int shared = 0, si[3], ti[3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (s[i] == t[j]) {
          si[shared] = i;
          ti[shared] = j;
          ++shared;
        }
    const K::Triangle_3 ts(pts[s[0]], pts[s[1]], pts[s[2]]), tt(pts[t[0]], pts[t[1]], pts[t[2]]);
    if (shared == 0) return CGAL::do_intersect(ts, tt);
    if (shared == 1) {
      // Touching at the common corner is fine; anything else means an opposite edge crosses.
      const K::Segment_3 es(pts[s[(si[0] + 1) % 3]], pts[s[(si[0] + 2) % 3]]);
      const K::Segment_3 et(pts[t[(ti[0] + 1) % 3]], pts[t[(ti[0] + 2) % 3]]);
      return CGAL::do_intersect(es, tt) || CGAL::do_intersect(et, ts);
    }
    if (shared == 2) {
      // A common edge: they overlap only when coplanar with the third corners on one side.
      const K::Point_3& p = pts[s[si[0]]];
      const K::Point_3& q = pts[s[si[1]]];
      const K::Point_3& r = pts[s[3 - si[0] - si[1]]];
      const K::Point_3& u = pts[t[3 - ti[0] - ti[1]]];
      return CGAL::coplanar(p, q, r, u) && CGAL::coplanar_orientation(p, q, r, u) == CGAL::POSITIVE;
    }
    return 1;  // the same triangle twice
  };
  return count + count_box_pairs(std::move(boxes), hit);
}

// Whether the triangles form a closed, consistently oriented 2-manifold: every directed edge
// once, its reverse once, and the triangles at each vertex one fan. Strictly stronger than
// CGAL's is_polygon_soup_a_polygon_mesh (which also allows borders), and on flat arrays (the
// edges leaving each vertex, sorted by their ends) instead of its ordered sets: for a valid
// input a fraction of its time. False says nothing; the caller then asks CGAL's test.
bool closed_oriented_manifold(std::size_t points, const std::vector<std::array<std::size_t, 3>>& polys) {
  if (points >= (std::size_t(1) << 32) || polys.size() >= (std::size_t(1) << 32)) return false;
  // Edge e = 3 f + k goes from corner k of triangle f to corner k + 1.
  std::vector<std::uint32_t> first(points + 1, 0);  // vertex -> its edges in `leaving`
  for (const auto& t : polys)
    for (std::size_t v : t) ++first[v + 1];
  for (std::size_t v = 0; v < points; ++v) first[v + 1] += first[v];
  struct Edge {
    std::uint32_t to, face;
    bool operator<(const Edge& e) const { return to < e.to; }
  };
  std::vector<Edge> leaving(polys.size() * 3);
  {
    std::vector<std::uint32_t> fill(first.begin(), first.end() - 1);
    for (std::size_t f = 0; f < polys.size(); ++f)
      for (int k = 0; k < 3; ++k)
        leaving[fill[polys[f][k]]++] = {std::uint32_t(polys[f][(k + 1) % 3]), std::uint32_t(f)};
  }
  for (std::size_t v = 0; v < points; ++v) {
    const auto b = leaving.begin() + first[v], e = leaving.begin() + first[v + 1];
    std::sort(b, e);
    for (auto it = b; it + 1 < e; ++it)
      if (it->to == (it + 1)->to) return false;  // a directed edge twice
  }
  // The triangle holding a -> b, or -1.
  auto face_of = [&](std::size_t a, std::size_t b) -> long {
    const auto bb = leaving.begin() + first[a], e = leaving.begin() + first[a + 1];
    const auto it = std::lower_bound(bb, e, Edge{std::uint32_t(b), 0});
    return it != e && it->to == b ? long(it->face) : -1;
  };
  std::vector<char> seen(points, 0);
  for (std::size_t f = 0; f < polys.size(); ++f)
    for (int k = 0; k < 3; ++k) {
      const std::size_t v = polys[f][k];
      if (seen[v]) continue;
      seen[v] = 1;
      const std::size_t fans = first[v + 1] - first[v];  // triangles at v
      // Around v: from the triangle (v, x, y) to the one holding x -> v, until back at f.
      std::size_t g = f, steps = 0;
      do {
        const auto& t = polys[g];
        const int at = t[0] == v ? 0 : (t[1] == v ? 1 : 2);
        const long next = face_of(t[(at + 1) % 3], v);
        if (next < 0) return false;  // a border
        g = std::size_t(next);
        if (++steps > fans) return false;
      } while (g != f);
      if (steps != fans) return false;  // more than one fan: a pinched vertex
    }
  return true;
}

std::vector<SoupTriangle> soup_of(const std::vector<std::array<std::size_t, 3>>& polys, int material) {
  std::vector<SoupTriangle> out;
  out.reserve(polys.size());
  for (const auto& t : polys)
    out.push_back({{std::uint32_t(t[0]), std::uint32_t(t[1]), std::uint32_t(t[2])}, material});
  return out;
}

// A closed mesh whose shells touch at edges or vertices (two squares extruded to one edge,
// OpenSCAD's issue 591) still bounds a solid, which the Nef polyhedron of its shells holds,
// as a boolean's non-manifold result.
FromMeshResult touching_solid(const std::vector<vec3>& dpoints, const std::vector<Point>& points,
                              std::vector<std::array<std::size_t, 3>> polys, int material, const Origin& origin) {
  const Kernel::FT given = exact_volume(points, soup_of(polys, material));
  const TouchingShells s = touching_shells(points, polys);
  if (!s.problem.empty()) throw input_error(origin, s.problem);
  // Shells may touch, not cross: the count allows shared vertices and edges (by position).
  Mesh welded;
  welded.positions = dpoints;
  for (const auto& t : polys) welded.triangles.emplace_back(t[0], t[1], t[2]);
  if (count_self_intersections(welded) != 0) throw input_error(origin, "the mesh intersects itself");
  FromMeshResult result;
  const auto impl = from_nef_result(nef_of_shells(points, soup_of(polys, material), s.shells));
  std::vector<Point> pts;
  std::vector<SoupTriangle> tris;
  collect_soup(*impl, pts, tris);
  // The solid is the shells' odd nesting, whatever their winding: the input's own volume is
  // the same when it was wound outward.
  result.reoriented = exact_volume(pts, tris) != given;
  result.solid = ExactMesh(impl);
  return result;
}

}  // namespace

MaterialMap material_map(SurfaceMesh& sm) {
  return sm.add_property_map<FaceIndex, int>(kMaterialProperty, 0).first;
}

SourceFaceMap source_face_map(SurfaceMesh& sm) {
  return sm.add_property_map<FaceIndex, std::int64_t>(kSourceFaceProperty, -1).first;
}

void collect_soup(const Impl& m, std::vector<Point>& points, std::vector<SoupTriangle>& triangles) {
  if (!m.manifold) {
    points = m.points;
    triangles = m.triangles;
    return;
  }
  const SurfaceMesh& sm = m.sm;
  auto mat = sm.property_map<FaceIndex, int>(kMaterialProperty);
  std::vector<std::uint32_t> index(sm.number_of_vertices() + sm.number_of_removed_vertices(), 0);
  points.clear();
  triangles.clear();
  for (auto v : sm.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(points.size());
    points.push_back(sm.point(v));
  }
  for (auto f : sm.faces()) {
    SoupTriangle t{{0, 0, 0}, mat.second ? mat.first[f] : 0};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k < 3) t.v[k] = index[v.idx()];
      ++k;
    }
    triangles.push_back(t);
  }
}

FromMeshResult from_mesh(const Mesh& mesh, int material, const Origin& origin, bool valid_by_construction) {
  try {
    for (const auto& p : mesh.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw input_error(origin, "a vertex is not a finite number");
    std::vector<vec3> dpoints;
    std::vector<std::array<std::size_t, 3>> polys;
    weld(mesh, dpoints, polys);
    if (polys.empty()) throw input_error(origin, "the mesh has no triangles");
    std::vector<Point> points;
    points.reserve(dpoints.size());
    for (const auto& p : dpoints) points.emplace_back(p.x, p.y, p.z);

    std::vector<DoubleKernel::Point_3> fast;
    fast.reserve(dpoints.size());
    for (const auto& p : dpoints) fast.emplace_back(p.x, p.y, p.z);
    std::size_t degenerate = 0;
    for (const auto& t : polys)
      if (CGAL::collinear(fast[t[0]], fast[t[1]], fast[t[2]])) ++degenerate;
    if (degenerate)
      throw input_error(origin, "the mesh has " + std::to_string(degenerate) + " degenerate (zero-area) triangle" +
                                    (degenerate > 1 ? "s" : ""));

    FromMeshResult result;
    if (!closed_oriented_manifold(dpoints.size(), polys) && !PMP::is_polygon_soup_a_polygon_mesh(polys)) {
      // Inconsistent winding can be fixed: orient_polygon_soup then adds no points. Where it
      // would have to (an edge with more than two triangles, a vertex with several fans of
      // them), closed shells may be touching.
      std::vector<Point> oriented_points = points;
      std::vector<std::array<std::size_t, 3>> oriented = polys;
      if (!PMP::orient_polygon_soup(oriented_points, oriented) || !PMP::is_polygon_soup_a_polygon_mesh(oriented))
        return touching_solid(dpoints, points, std::move(polys), material, origin);
      polys = std::move(oriented);
      result.reoriented = true;
    }
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(points, polys, sm);
    if (!CGAL::is_closed(sm)) {
      std::size_t border = 0;
      for (auto h : sm.halfedges())
        if (sm.is_border(h)) ++border;
      throw input_error(origin, "the mesh is not closed (" + std::to_string(border) + " edge" +
                                    (border == 1 ? " has" : "s have") + " a triangle on one side only)");
    }
    if (!valid_by_construction && crossings(dpoints, fast, polys) != 0) throw input_error(origin, "the mesh intersects itself");
    // Outward, with nested shells alternating: the orientation that bounds a volume.
    // (Comparing exact volumes before and after would cost an exact evaluation of both sums
    // when nothing changed; the corner order of the faces tells as much for free.)
    std::vector<std::array<SurfaceMesh::Vertex_index, 2>> order;
    order.reserve(sm.number_of_faces());
    for (auto f : sm.faces()) order.push_back({sm.source(sm.halfedge(f)), sm.target(sm.halfedge(f))});
    PMP::orient_to_bound_a_volume(sm);
    std::size_t k = 0;
    for (auto f : sm.faces()) {
      // Reversal turns a -> b into b -> a: the face's halfedge leaving a no longer ends at b.
      bool kept = false;
      for (auto h : CGAL::halfedges_around_face(sm.halfedge(f), sm))
        if (sm.source(h) == order[k][0]) kept = sm.target(h) == order[k][1];
      if (!kept) result.reoriented = true;
      ++k;
    }
    MaterialMap mat = material_map(sm);
    for (auto f : sm.faces()) mat[f] = material;
    result.solid = ExactMesh(manifold_impl(std::move(sm)));
    return result;
  } catch (const Error&) {
    throw;
  } catch (const CGAL::Failure_exception& e) {
    throw GeometryError(who(origin) + ": CGAL failed while checking the mesh: " + e.message(), origin.loc);
  } catch (const std::exception& e) {
    throw GeometryError(who(origin) + ": checking the mesh failed: " + e.what(), origin.loc);
  }
}

ExactMesh boolean(const ExactMesh& a, const ExactMesh& b, BoolOp op, bool force_nef, const Origin& origin,
                  BooleanInfo* info) {
  if (info) *info = {};
  // Empty operands need no geometry.
  if (a.empty() || b.empty()) {
    switch (op) {
      case BoolOp::union_op: return a.empty() ? b : a;
      case BoolOp::intersection: return ExactMesh();
      case BoolOp::difference: return a;
    }
  }
  try {
    const Impl& ia = *a.impl();
    const Impl& ib = *b.impl();
    if (!force_nef && ia.manifold && ib.manifold) {
      SurfaceMesh out;
      // Corefinement refuses non-manifold results by returning false, and throws on inputs it
      // cannot handle: both cases are the Nef path's (which throws in turn if it fails too).
      bool done = false;
      try {
        done = corefine(ia, ib, op, out);
      } catch (const CancelledError&) {
        throw;
      } catch (const std::exception&) {
        done = false;
      }
      if (done) return ExactMesh(manifold_impl(std::move(out)));
      if (info) info->corefine_refused = true;
    }
    if (info) info->used_nef = true;
    return ExactMesh(from_nef_result(nef_boolean(ia, ib, op)));
  } catch (const Error&) {
    throw;
  } catch (const CGAL::Failure_exception& e) {
    throw GeometryError(who(origin) + ": the exact boolean failed (CGAL: " + e.message() + ")", origin.loc);
  } catch (const std::exception& e) {
    throw GeometryError(who(origin) + ": the exact boolean failed (" + std::string(e.what()) + ")", origin.loc);
  }
}

ExactMesh side_by_side(const std::vector<ExactMesh>& apart) {
  std::vector<const ExactMesh*> solids;
  for (const auto& s : apart)
    if (!s.empty()) solids.push_back(&s);
  if (solids.empty()) return ExactMesh();
  if (solids.size() == 1) return *solids[0];
  if (!std::all_of(solids.begin(), solids.end(), [](const ExactMesh* s) { return s->impl()->manifold; })) {
    // A Nef result among them: the regularized union (of solids apart, it only collects them).
    ExactMesh joined = *solids[0];
    for (std::size_t i = 1; i < solids.size(); ++i)
      joined = boolean(joined, *solids[i], BoolOp::union_op, false, {"union", {}});
    return joined;
  }
  SurfaceMesh sm = solids[0]->impl()->sm;
  material_map(sm);
  for (std::size_t i = 1; i < solids.size(); ++i) sm.join(solids[i]->impl()->sm);
  canonical_order(sm);  // as if made in one piece, whatever order the parts came in
  return ExactMesh(manifold_impl(std::move(sm)));
}

ExactMesh transformed(const ExactMesh& solid, const mat4& m) {
  if (solid.empty()) return solid;
  const Impl& in = *solid.impl();
  // glm is column-major (m[column][row]); CGAL takes the rows.
  const Kernel::Aff_transformation_3 t(m[0][0], m[1][0], m[2][0], m[3][0], m[0][1], m[1][1], m[2][1], m[3][1],
                                       m[0][2], m[1][2], m[2][2], m[3][2]);
  const bool mirror = glm::determinant(mat3(m)) < 0;
  if (in.manifold) {
    SurfaceMesh sm = in.sm;
    for (auto v : sm.vertices()) sm.point(v) = t.transform(sm.point(v));
    settle(sm);
    if (mirror) PMP::reverse_face_orientations(sm);
    return ExactMesh(manifold_impl(std::move(sm)));
  }
  auto impl = std::make_shared<Impl>();
  impl->manifold = false;
  impl->points.reserve(in.points.size());
  for (const auto& p : in.points) {
    impl->points.push_back(t.transform(p));
    CGAL::exact(impl->points.back());
  }
  impl->triangles = in.triangles;
  if (mirror)
    for (auto& tri : impl->triangles) std::swap(tri.v[1], tri.v[2]);
  impl->nef = transformed_nef(*in.nef, t);
  impl->face_count = impl->triangles.size();
  impl->bounds = exact_bounds(impl->points);
  return ExactMesh(impl);
}

double volume(const ExactMesh& solid) {
  if (solid.empty()) return 0;
  std::vector<Point> pts;
  std::vector<SoupTriangle> tris;
  collect_soup(*solid.impl(), pts, tris);
  Kernel::FT v = exact_volume(pts, tris);
  return CGAL::to_double(CGAL::exact(v));
}

Rounded to_meshes(const ExactMesh& solid, bool check_self_intersections) {
  Rounded out;
  if (solid.empty()) return out;
  std::vector<Point> pts;
  std::vector<SoupTriangle> tris;
  collect_soup(*solid.impl(), pts, tris);
  std::vector<vec3> rounded(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    CGAL::exact(pts[i]);  // tightens the double approximation to the nearest doubles
    rounded[i] = vec3(CGAL::to_double(pts[i].x()), CGAL::to_double(pts[i].y()), CGAL::to_double(pts[i].z()));
  }
  // Features finer than doubles resolve (slivers, vertices an ulp apart) are snapped into clean
  // triangles. The non-manifold form too: a Nef result whose solids touch at an edge or a
  // vertex is repaired with one copy of that edge or vertex per solid (a union of three cones
  // meeting almost in one point is such a result, its sliver gaps pinched where they end).
  auto crossings = [&] {
    if (!check_self_intersections) return std::size_t(0);
    Mesh all;
    all.positions = rounded;
    all.triangles.reserve(tris.size());
    for (const auto& t : tris) all.triangles.push_back({t.v[0], t.v[1], t.v[2]});
    return count_self_intersections(all);
  };
  out.self_intersections = crossings();
  if (repair_rounded(rounded, tris, out.self_intersections > 0))
    out.self_intersections = crossings();
  // One mesh per material, in order of first appearance (deterministic).
  std::map<int, std::size_t> part_of;
  std::vector<std::vector<std::uint32_t>> local;  // per part: global vertex -> local + 1
  for (const auto& t : tris) {
    auto [it, added] = part_of.emplace(t.material, out.parts.size());
    if (added) {
      out.parts.push_back({t.material, {}});
      local.emplace_back(rounded.size(), 0);
    }
    auto& part = out.parts[it->second];
    auto& map = local[it->second];
    uvec3 tri;
    for (int k = 0; k < 3; ++k) {
      auto& slot = map[t.v[k]];
      if (!slot) {
        part.mesh.positions.push_back(rounded[t.v[k]]);
        slot = static_cast<std::uint32_t>(part.mesh.positions.size());
      }
      tri[k] = slot - 1;
    }
    part.mesh.triangles.push_back(tri);
  }
  return out;
}

std::size_t count_self_intersections(const Mesh& mesh) {
  std::vector<vec3> dpoints;
  std::vector<std::array<std::size_t, 3>> tris;
  weld(mesh, dpoints, tris);
  std::vector<DoubleKernel::Point_3> pts;
  pts.reserve(dpoints.size());
  for (const auto& p : dpoints) pts.emplace_back(p.x, p.y, p.z);
  // Triangles that lost a corner (repeated, or merged with another by rounding) are edges.
  return mesh.triangles.size() - tris.size() + crossings(dpoints, pts, tris);
}

}  // namespace r3d::csg::cgal
