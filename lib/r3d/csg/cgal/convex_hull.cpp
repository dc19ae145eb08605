// Convex hulls (CGAL's convex_hull_3 and convex_hull_2) and the convexity test, with exact
// predicates on double input (the hull's vertices are input points: nothing is constructed).
#include "r3d/csg/solids.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Projection_traits_xy_3.h>
#include <CGAL/Projection_traits_xz_3.h>
#include <CGAL/Projection_traits_yz_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/convex_hull_3.h>

#include <algorithm>
#include <array>
#include <cstring>
#include <map>
#include <numeric>
#include <unordered_map>

namespace r3d::csg {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P3 = K::Point_3;
using P2 = K::Point_2;

// The points span a volume: four of them are not coplanar.
bool spans_volume(const std::vector<P3>& pts) {
  if (pts.size() < 4) return false;
  const P3& a = pts[0];
  std::size_t i = 1;
  while (i < pts.size() && pts[i] == a) ++i;
  if (i == pts.size()) return false;
  const P3& b = pts[i];
  while (i < pts.size() && CGAL::collinear(a, b, pts[i])) ++i;
  if (i == pts.size()) return false;
  const P3& c = pts[i];
  for (; i < pts.size(); ++i)
    if (!CGAL::coplanar(a, b, c, pts[i])) return true;
  return false;
}

// Welds positions (by exact value; -0 == +0) into ids.
std::vector<std::uint32_t> weld_ids(const Mesh& m, std::vector<P3>* unique = nullptr) {
  std::map<std::array<double, 3>, std::uint32_t> index;
  std::vector<std::uint32_t> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i) {
    const vec3& p = m.positions[i];
    auto [it, added] = index.emplace(std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0},
                                     static_cast<std::uint32_t>(index.size()));
    if (added && unique) unique->emplace_back(p.x, p.y, p.z);
    id[i] = it->second;
  }
  return id;
}

// The extreme points of one planar facet, in order around it (either way round): the 2D hull
// in the axis plane the facet is least tilted to (exact predicates; collinear points left out).
std::vector<P3> facet_ring(const std::vector<P3>& pts, const K::Vector_3& normal) {
  const double ax = std::abs(normal.x()), ay = std::abs(normal.y()), az = std::abs(normal.z());
  std::vector<P3> ring;
  if (az >= ax && az >= ay)
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(ring), CGAL::Projection_traits_xy_3<K>());
  else if (ay >= ax)
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(ring), CGAL::Projection_traits_xz_3<K>());
  else
    CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(ring), CGAL::Projection_traits_yz_3<K>());
  return ring;
}

// CGAL's hull splits a facet of four or more coplanar points (the parallelograms between two
// translated spheres) into triangles in an order that depends on where its memory landed: the
// same points gave different meshes in one process (a Python session, a batch worker). So the
// hull is rebuilt from what is unique about it: its facets (CGAL's coplanar neighbours, joined),
// each a convex polygon of extreme points fanned from its smallest point; vertices sorted.
Mesh canonical_hull(const CGAL::Surface_mesh<P3>& sm) {
  std::vector<std::size_t> parent(sm.number_of_faces() + sm.number_of_removed_faces());  // by face index
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  const auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (auto e : sm.edges()) {
    const auto h = sm.halfedge(e), o = sm.opposite(h);
    if (sm.is_border(h) || sm.is_border(o)) continue;
    const P3& a = sm.point(sm.source(h));
    const P3& b = sm.point(sm.target(h));
    const P3& c = sm.point(sm.target(sm.next(h)));
    const P3& d = sm.point(sm.target(sm.next(o)));
    if (CGAL::coplanar(a, b, c, d)) parent[find(sm.face(h).idx())] = find(sm.face(o).idx());
  }
  std::map<std::size_t, std::vector<P3>> facets;  // by root: its triangles' corners
  std::map<std::size_t, K::Vector_3> normals;      // an outward normal of each
  for (auto f : sm.faces()) {
    const std::size_t i = f.idx();
    const auto h = sm.halfedge(f);
    const P3 &a = sm.point(sm.source(h)), &b = sm.point(sm.target(h)), &c = sm.point(sm.target(sm.next(h)));
    facets[find(i)].insert(facets[find(i)].end(), {a, b, c});
    normals.emplace(find(i), CGAL::cross_product(b - a, c - a));
  }
  std::vector<std::vector<P3>> rings;
  std::map<std::array<double, 3>, std::uint32_t> index;  // sorted: the vertices' order
  for (auto& [root, pts] : facets) {
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    std::vector<P3> ring = facet_ring(pts, normals[root]);
    const auto first = std::min_element(ring.begin(), ring.end());
    std::rotate(ring.begin(), first, ring.end());
    // Counter-clockwise from outside: the ring's (Newell) normal along the outward one.
    K::Vector_3 n(0, 0, 0);
    for (std::size_t k = 0; k < ring.size(); ++k)
      n = n + CGAL::cross_product(ring[k] - CGAL::ORIGIN, ring[(k + 1) % ring.size()] - CGAL::ORIGIN);
    if (n * normals[root] < 0) std::reverse(ring.begin() + 1, ring.end());
    for (const P3& p : ring) index.emplace(std::array<double, 3>{p.x() + 0.0, p.y() + 0.0, p.z() + 0.0}, 0);
    rings.push_back(std::move(ring));
  }
  Mesh out;
  for (auto& [p, id] : index) {
    id = static_cast<std::uint32_t>(out.positions.size());
    out.positions.emplace_back(p[0], p[1], p[2]);
  }
  const auto id = [&](const P3& p) { return index.at({p.x() + 0.0, p.y() + 0.0, p.z() + 0.0}); };
  for (const auto& ring : rings)
    for (std::size_t k = 1; k + 1 < ring.size(); ++k) out.triangles.push_back({id(ring[0]), id(ring[k]), id(ring[k + 1])});
  std::sort(out.triangles.begin(), out.triangles.end(), [](const auto& a, const auto& b) {
    return std::array<std::uint32_t, 3>{a.x, a.y, a.z} < std::array<std::uint32_t, 3>{b.x, b.y, b.z};
  });
  return out;
}

}  // namespace

Mesh convex_hull(const std::vector<vec3>& points) {
  std::vector<P3> pts;
  pts.reserve(points.size());
  for (const auto& p : points)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z)) pts.emplace_back(p.x, p.y, p.z);
  if (!spans_volume(pts)) return {};
  CGAL::Surface_mesh<P3> sm;
  CGAL::convex_hull_3(pts.begin(), pts.end(), sm);
  return canonical_hull(sm);
}

Outline2d convex_hull_2d(const std::vector<vec2>& points) {
  std::vector<P2> pts, hull;
  pts.reserve(points.size());
  for (const auto& p : points)
    if (std::isfinite(p.x) && std::isfinite(p.y)) pts.emplace_back(p.x, p.y);
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));  // counter-clockwise
  Outline2d out;
  if (hull.size() < 3) return out;
  for (const auto& p : hull) out.emplace_back(p.x(), p.y());
  return out;
}

bool is_convex(const Mesh& mesh) {
  std::vector<P3> pts;
  const std::vector<std::uint32_t> id = weld_ids(mesh, &pts);
  if (mesh.triangles.empty()) return false;
  // One connected surface.
  std::vector<std::uint32_t> parent(pts.size());
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  // Directed edge -> the vertex opposite it in its triangle.
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> opposite;
  std::vector<std::array<std::uint32_t, 3>> tris;
  for (const auto& t : mesh.triangles) {
    const std::array<std::uint32_t, 3> v{id[t.x], id[t.y], id[t.z]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    tris.push_back(v);
    for (int k = 0; k < 3; ++k) {
      if (!opposite.emplace(std::make_pair(v[k], v[(k + 1) % 3]), v[(k + 2) % 3]).second) return false;
      parent[find(v[k])] = find(v[(k + 1) % 3]);
    }
  }
  const std::uint32_t root = find(id[mesh.triangles[0].x]);
  for (const auto& t : tris)
    if (find(t[0]) != root) return false;
  // Convex at every edge: the far corner of the neighbour across it is not above this
  // triangle's plane (the outward normal of p, q, r is (q - p) x (r - p)). Approximately, as
  // OpenSCAD tests it: the two triangles of a planar quad are rarely coplanar in doubles.
  Bounds b;
  for (const auto& p : mesh.positions) b.add(p);
  const double tolerance = 1e-9 * (glm::length(b.size()) + 1e-300);
  auto at = [&](std::uint32_t i) { return vec3(pts[i].x(), pts[i].y(), pts[i].z()); };
  for (const auto& t : tris) {
    const vec3 p = at(t[0]), n = glm::cross(at(t[1]) - p, at(t[2]) - p);
    const double len = glm::length(n);
    if (!(len > 0)) continue;  // degenerate: its neighbours decide
    for (int k = 0; k < 3; ++k) {
      auto it = opposite.find({t[(k + 1) % 3], t[k]});
      if (it == opposite.end()) return false;  // open
      if (glm::dot(n, at(it->second) - p) / len > tolerance) return false;
    }
  }
  return true;
}

}  // namespace r3d::csg
