// The exact solid rounded to doubles, made a clean surface again. Exact results can hold
// features smaller than doubles resolve: a rotated cube's edge passing a hair's breadth from
// the other cube's edge leaves a sliver 1e-16 wide; three cones and a sphere meet almost, but
// not exactly, in one point. Rounded, their vertices coincide or fall onto a line, which leaves
// zero-length edges, zero-area triangles and triangles folded through each other.
//
// The repair is snap rounding for that case, without moving any point off its rounded place:
// vertices at one double point become one vertex (a sliver between them collapses, its two
// sides cancel), a vertex where two fans of triangles now meet (the sliver's ends) is kept once
// per fan, and a zero-area triangle whose corner lies on its long edge is flipped into its
// neighbour, which splits the neighbour at that corner: the same surface, exactly. CGAL's own
// degeneracy removal (collapses and flips) is the fallback. Non-manifold results (the Nef
// path's: solids touching along an edge, sliver gaps pinched at their ends) are repaired the
// same way, an edge of four triangles split in two by their order around it. What is
// degenerate is decided with exact predicates on the doubles that will be written. A CGAL
// file (only the inexact kernel).
#include "r3d/csg/cgal/exact_mesh_impl.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Polygon_mesh_processing/repair_degeneracies.h>
#include <CGAL/Polygon_mesh_processing/shape_predicates.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <unordered_map>

namespace r3d::csg::cgal {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using DoubleMesh = CGAL::Surface_mesh<K::Point_3>;
using Vertex = DoubleMesh::Vertex_index;
using Face = DoubleMesh::Face_index;
using MaterialOf = DoubleMesh::Property_map<Face, int>;
namespace PMP = CGAL::Polygon_mesh_processing;

K::Point_3 point(const vec3& p) { return {p.x, p.y, p.z}; }

// What counts as one point, or as on a line: exactly (eps = 0, exact predicates on the
// doubles), or within eps, which also catches the needles that doubles resolve but no normal
// can be computed for (an exact area of 1e-33).
struct Tolerance {
  double eps = 0;

  bool same(const vec3& a, const vec3& b) const {
    return a == b || (eps > 0 && glm::all(glm::lessThanEqual(glm::abs(a - b), vec3(eps))));
  }
  // c within eps of the line through a and b (a triangle with no area to speak of).
  bool flat(const vec3& a, const vec3& b, const vec3& c) const {
    if (CGAL::collinear(point(a), point(b), point(c))) return true;
    if (eps == 0) return false;
    const double longest = std::max({glm::length(b - a), glm::length(c - b), glm::length(a - c)});
    return glm::length(glm::cross(b - a, c - a)) <= eps * longest;
  }
  // p on the segment from a to b, away from both ends.
  bool inside(const vec3& a, const vec3& p, const vec3& b) const {
    if (CGAL::collinear(point(a), point(p), point(b)) &&
        CGAL::collinear_are_strictly_ordered_along_line(point(a), point(p), point(b)))
      return true;
    if (eps == 0) return false;
    const vec3 d = b - a;
    const double length = glm::length(d);
    if (length <= 2 * eps) return false;
    const double along = glm::dot(p - a, d) / length;
    return along > eps && along < length - eps && glm::length(p - a - d * (along / length)) <= eps;
  }
};

// Two vertices at one point, or a triangle without a normal (collinear corners, or an area
// the cross product of doubles loses).
bool has_degeneracies(const std::vector<vec3>& points, const std::vector<SoupTriangle>& triangles) {
  std::vector<std::array<double, 3>> sorted;
  sorted.reserve(points.size());
  for (const auto& p : points) sorted.push_back({p.x + 0.0, p.y + 0.0, p.z + 0.0});
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return true;
  for (const auto& t : triangles) {
    const vec3 &a = points[t.v[0]], &b = points[t.v[1]], &c = points[t.v[2]];
    if (glm::cross(b - a, c - a) == vec3(0) || CGAL::collinear(point(a), point(b), point(c))) return true;
  }
  return false;
}

// Vertices at one point (within eps: by a grid of eps cells, each cluster at the position of
// its first vertex) become one; triangles left with a repeated corner are edges and go.
void weld(std::vector<vec3>& points, std::vector<SoupTriangle>& triangles, const Tolerance& tol) {
  std::vector<std::uint32_t> first(points.size());  // the first vertex of each one's cluster
  std::iota(first.begin(), first.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (first[i] != i) i = first[i] = first[first[i]];
    return i;
  };
  const double cell = tol.eps > 0 ? tol.eps : 1.0;
  std::map<std::array<double, 3>, std::vector<std::uint32_t>> grid;
  auto key = [&](const vec3& p) {
    return tol.eps > 0 ? std::array<double, 3>{std::floor(p.x / cell), std::floor(p.y / cell), std::floor(p.z / cell)}
                       : std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0};
  };
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const auto k = key(points[i]);
    const int reach = tol.eps > 0 ? 1 : 0;
    for (int dx = -reach; dx <= reach; ++dx)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dz = -reach; dz <= reach; ++dz) {
          auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (std::uint32_t j : it->second)
            if (tol.same(points[i], points[j])) {
              const std::uint32_t a = find(i), b = find(j);
              first[std::max(a, b)] = std::min(a, b);
            }
        }
    grid[k].push_back(i);
  }
  std::vector<std::uint32_t> remap(points.size());
  std::vector<vec3> unique;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    if (find(i) == i) {
      remap[i] = static_cast<std::uint32_t>(unique.size());
      unique.push_back(points[i]);
    } else {
      remap[i] = remap[find(i)];
    }
  }
  std::vector<SoupTriangle> kept;
  kept.reserve(triangles.size());
  for (auto t : triangles) {
    for (auto& v : t.v) v = remap[v];
    if (t.v[0] != t.v[1] && t.v[1] != t.v[2] && t.v[0] != t.v[2]) kept.push_back(t);
  }
  points = std::move(unique);
  triangles = std::move(kept);
}

// A collapsed sliver leaves its two sides as one triangle twice, facing both ways: they cancel.
void cancel_opposite_pairs(std::vector<SoupTriangle>& triangles) {
  std::map<std::array<std::uint32_t, 3>, std::vector<std::size_t>> same_corners;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    auto key = triangles[i].v;
    std::sort(key.begin(), key.end());
    same_corners[key].push_back(i);
  }
  auto odd = [](const std::array<std::uint32_t, 3>& v) {  // an odd permutation of its sorted corners
    return ((v[0] > v[1]) + (v[0] > v[2]) + (v[1] > v[2])) & 1;
  };
  std::vector<char> drop(triangles.size(), 0);
  for (const auto& [key, group] : same_corners) {
    if (group.size() < 2) continue;
    std::vector<std::size_t> side[2];
    for (std::size_t i : group) side[odd(triangles[i].v)].push_back(i);
    for (std::size_t j = 0; j < std::min(side[0].size(), side[1].size()); ++j) drop[side[0][j]] = drop[side[1][j]] = 1;
  }
  std::vector<SoupTriangle> kept;
  kept.reserve(triangles.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    if (!drop[i]) kept.push_back(triangles[i]);
  triangles = std::move(kept);
}

// For each side k of each triangle (from corner k to corner k + 1), the triangle across it, or
// -1. Where an edge has more than two triangles (solids that touch along it, as where two
// plates meet at an edge), they are taken in their order around the edge and each one that
// runs the edge backward is paired with the next, across the solid between them: every
// touching solid keeps its own copy of the edge, as split_pinches keeps a vertex per fan.
using Across = std::vector<std::array<std::int64_t, 3>>;

Across sides_across(const std::vector<vec3>& points, const std::vector<SoupTriangle>& triangles) {
  struct Side {
    std::size_t triangle;
    int k;
    bool forward;  // runs from the edge's lower vertex index to the higher
  };
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<Side>> edges;
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = triangles[i].v[k], b = triangles[i].v[(k + 1) % 3];
      edges[std::minmax(a, b)].push_back({i, k, a < b});
    }
  Across across(triangles.size(), {-1, -1, -1});
  auto link = [&](const Side& x, const Side& y) {
    across[x.triangle][x.k] = static_cast<std::int64_t>(y.triangle);
    across[y.triangle][y.k] = static_cast<std::int64_t>(x.triangle);
  };
  for (auto& [edge, sides] : edges) {
    const std::size_t forward = std::count_if(sides.begin(), sides.end(), [](const Side& s) { return s.forward; });
    if (forward * 2 != sides.size()) continue;  // open or inconsistent: nothing to pair
    if (sides.size() == 2) {
      link(sides[0], sides[1]);
      continue;
    }
    // Counter-clockwise around the edge's direction u -> v, from the first triangle's third
    // corner, with exact predicates on the doubles.
    const K::Point_3 u = point(points[edge.first]), v = point(points[edge.second]);
    auto third = [&](const Side& s) { return point(points[triangles[s.triangle].v[(s.k + 2) % 3]]); };
    const K::Point_3 w0 = third(sides[0]);
    auto half = [&](const K::Point_3& w) {  // 0: at w0's angle, 1: up to pi, 2: at pi, 3: beyond
      const auto o = CGAL::orientation(u, v, w0, w);
      if (o == CGAL::POSITIVE) return 1;
      if (o == CGAL::NEGATIVE) return 3;
      return CGAL::coplanar_orientation(u, v, w0, w) == CGAL::NEGATIVE ? 2 : 0;
    };
    std::stable_sort(sides.begin(), sides.end(), [&](const Side& a, const Side& b) {
      const K::Point_3 wa = third(a), wb = third(b);
      const int ha = half(wa), hb = half(wb);
      if (ha != hb) return ha < hb;
      return (ha == 1 || ha == 3) && CGAL::orientation(u, v, wa, wb) == CGAL::POSITIVE;
    });
    // A side running v -> u has the solid after it (counter-clockwise), one running u -> v
    // before it: they alternate, or the order is not a solid's.
    const std::size_t n = sides.size();
    std::size_t start = sides[0].forward ? 1 : 0;
    bool alternate = true;
    for (std::size_t j = 0; j < n && alternate; ++j) alternate = sides[(start + j) % n].forward == (j % 2 == 1);
    if (!alternate) continue;
    for (std::size_t j = 0; j < n; j += 2) link(sides[(start + j) % n], sides[(start + j + 1) % n]);
  }
  return across;
}

// A vertex around which the triangles make more than one fan (a pinch: the surface touches
// itself in that point, where a sliver collapsed, or along an edge paired by sides_across) is
// kept once per fan, all at that point.
void split_pinches(std::vector<vec3>& points, std::vector<SoupTriangle>& triangles) {
  const Across across = sides_across(points, triangles);
  struct Corner {
    std::size_t triangle;
    int k;
  };
  std::vector<std::vector<Corner>> around(points.size());
  for (std::size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) around[triangles[i].v[k]].push_back({i, k});
  const std::size_t n = points.size();
  for (std::size_t v = 0; v < n; ++v) {
    const auto& corners = around[v];
    if (corners.size() < 2) continue;
    // Triangle (v, a, b) is followed around v by the one across its side from b to v.
    std::unordered_map<std::size_t, std::size_t> corner_of;  // triangle -> its corner at v
    for (std::size_t j = 0; j < corners.size(); ++j) corner_of[corners[j].triangle] = j;
    std::vector<int> fan(corners.size(), -1);
    int fans = 0;
    for (std::size_t s = 0; s < corners.size(); ++s) {
      if (fan[s] >= 0) continue;
      for (std::size_t j = s; fan[j] < 0;) {
        fan[j] = fans;
        const std::int64_t next = across[corners[j].triangle][(corners[j].k + 2) % 3];
        const auto it = next < 0 ? corner_of.end() : corner_of.find(static_cast<std::size_t>(next));
        if (it == corner_of.end()) break;
        j = it->second;
      }
      ++fans;
    }
    std::vector<std::uint32_t> copy(fans, static_cast<std::uint32_t>(v));
    for (int f = 1; f < fans; ++f) {
      copy[f] = static_cast<std::uint32_t>(points.size());
      points.push_back(points[v]);
    }
    for (std::size_t j = 0; j < corners.size(); ++j) triangles[corners[j].triangle].v[corners[j].k] = copy[fan[j]];
  }
}

// Triangles of the polygon (corners of a triangle with more points on its edges, so convex,
// its points in order), none flat: ears cut off where that leaves a polygon with an area,
// and where only one corner is off the line of all the others, a fan from it.
void triangulate_convex(std::vector<std::uint32_t> poly, const std::vector<vec3>& points, int material,
                        const Tolerance& tol, std::vector<SoupTriangle>& out) {
  auto at = [&](std::size_t i) -> const vec3& { return points[poly[i % poly.size()]]; };
  while (poly.size() > 3) {
    const std::size_t n = poly.size();
    for (std::size_t i = 0; i < n; ++i) {
      // The apex of a fan: every other point on one line.
      bool line = true;
      for (std::size_t j = 2; j + 1 < n && line; ++j) line = tol.flat(at(i + 1), at(i + j), at(i + j + 1));
      if (!line) continue;
      for (std::size_t j = 1; j + 1 < n; ++j)
        if (!tol.flat(at(i), at(i + j), at(i + j + 1)))
          out.push_back({{poly[i], poly[(i + j) % n], poly[(i + j + 1) % n]}, material});
      return;
    }
    bool cut = false;
    for (std::size_t i = 0; i < n && !cut; ++i) {
      if (tol.flat(at(i + n - 1), at(i), at(i + 1))) continue;
      out.push_back({{poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]}, material});
      poly.erase(poly.begin() + static_cast<std::ptrdiff_t>(i));
      cut = true;
    }
    if (!cut) return;  // all on one line: no area left
  }
  if (!tol.flat(at(0), at(1), at(2))) out.push_back({{poly[0], poly[1], poly[2]}, material});
}

// Every vertex lying inside an edge (a T-junction, or the long edge of a flat triangle) splits
// it: the triangles on both sides then meet at that vertex, and a flat triangle, split by its
// own corner, is left with nothing and goes.
void split_at_edge_points(const std::vector<vec3>& points, std::vector<SoupTriangle>& triangles,
                          const Tolerance& tol) {
  using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::size_t>;
  std::vector<Box> point_boxes, triangle_boxes;
  for (std::size_t i = 0; i < points.size(); ++i) {
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = points[i][d] - tol.eps;
      hi[d] = points[i][d] + tol.eps;
    }
    point_boxes.emplace_back(lo, hi, i);
  }
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    double lo[3], hi[3];
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min({points[triangles[i].v[0]][d], points[triangles[i].v[1]][d], points[triangles[i].v[2]][d]});
      hi[d] = std::max({points[triangles[i].v[0]][d], points[triangles[i].v[1]][d], points[triangles[i].v[2]][d]});
    }
    triangle_boxes.emplace_back(lo, hi, i);
  }
  // (triangle, edge, vertex): sorted afterwards, so the box search's order does not matter.
  std::vector<std::array<std::size_t, 3>> on_edge;
  CGAL::box_intersection_d(point_boxes.begin(), point_boxes.end(), triangle_boxes.begin(), triangle_boxes.end(),
                           [&](const Box& pb, const Box& tb) {
                             const SoupTriangle& t = triangles[tb.info()];
                             for (int k = 0; k < 3; ++k)
                               if (pb.info() != t.v[k] && pb.info() != t.v[(k + 1) % 3] &&
                                   tol.inside(points[t.v[k]], points[pb.info()], points[t.v[(k + 1) % 3]]))
                                 on_edge.push_back({tb.info(), std::size_t(k), pb.info()});
                           });
  std::sort(on_edge.begin(), on_edge.end());
  std::vector<SoupTriangle> out;
  out.reserve(triangles.size() + on_edge.size());
  std::size_t next = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i) {
    const SoupTriangle& t = triangles[i];
    const bool flat = tol.flat(points[t.v[0]], points[t.v[1]], points[t.v[2]]);
    if (next == on_edge.size() || on_edge[next][0] != i) {
      if (!flat) out.push_back(t);
      continue;
    }
    std::vector<std::uint32_t> poly;
    for (std::size_t k = 0; k < 3; ++k) {
      const vec3& from = points[t.v[k]];
      poly.push_back(t.v[k]);
      std::vector<std::uint32_t> inside;
      for (; next < on_edge.size() && on_edge[next][0] == i && on_edge[next][1] == k; ++next)
        inside.push_back(static_cast<std::uint32_t>(on_edge[next][2]));
      std::sort(inside.begin(), inside.end(), [&](std::uint32_t a, std::uint32_t b) {
        const double da = glm::length(points[a] - from), db = glm::length(points[b] - from);
        return da < db || (da == db && a < b);
      });
      poly.insert(poly.end(), inside.begin(), inside.end());
    }
    if (!flat) triangulate_convex(std::move(poly), points, t.material, tol, out);
  }
  triangles = std::move(out);
}

bool build(const std::vector<vec3>& points, const std::vector<SoupTriangle>& triangles, DoubleMesh& dm,
           MaterialOf mat) {
  for (const auto& p : points) dm.add_vertex(point(p));
  for (const auto& t : triangles) {
    const Face f = dm.add_face(Vertex(t.v[0]), Vertex(t.v[1]), Vertex(t.v[2]));
    if (f == DoubleMesh::null_face()) return false;  // not a 2-manifold
    mat[f] = t.material;
  }
  PMP::remove_isolated_vertices(dm);  // those of collapsed slivers
  dm.collect_garbage();
  return true;
}

// CGAL's collapses and flips (the fallback): they may leave faces without a material.
void cgal_repair(DoubleMesh& dm, MaterialOf mat) {
  // Their return values only say whether everything was removed: checked by the caller anyway.
  PMP::remove_degenerate_edges(dm);
  PMP::remove_degenerate_faces(dm);
  dm.collect_garbage();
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
}

void write_back(const DoubleMesh& dm, MaterialOf mat, std::vector<vec3>& points, std::vector<SoupTriangle>& triangles) {
  std::vector<std::uint32_t> index(dm.number_of_vertices() + dm.number_of_removed_vertices(), 0);
  points.clear();
  for (auto v : dm.vertices()) {
    index[v.idx()] = static_cast<std::uint32_t>(points.size());
    const auto& p = dm.point(v);
    points.emplace_back(p.x(), p.y(), p.z());
  }
  triangles.clear();
  for (auto f : dm.faces()) {
    SoupTriangle t{{0, 0, 0}, std::max(mat[f], 0)};
    int k = 0;
    for (auto v : CGAL::vertices_around_face(dm.halfedge(f), dm)) t.v[k++] = index[v.idx()];
    triangles.push_back(t);
  }
}

// A closed 2-manifold without zero-length edges and zero-area triangles.
bool closed_without_degeneracies(const DoubleMesh& dm) {
  if (dm.is_empty() || !CGAL::is_valid_polygon_mesh(dm) || !CGAL::is_triangle_mesh(dm) || !CGAL::is_closed(dm))
    return false;
  for (auto e : dm.edges())
    if (PMP::is_degenerate_edge(e, dm)) return false;
  for (auto f : dm.faces())
    if (PMP::is_degenerate_triangle_face(f, dm)) return false;
  return true;
}

// That, and every triangle has a normal in doubles and none crosses another.
bool clean(const DoubleMesh& dm, const std::vector<vec3>& points, const std::vector<SoupTriangle>& triangles) {
  if (!closed_without_degeneracies(dm)) return false;
  Mesh m;
  m.positions = points;
  for (const auto& t : triangles) {
    const vec3 &a = points[t.v[0]], &b = points[t.v[1]], &c = points[t.v[2]];
    if (glm::cross(b - a, c - a) == vec3(0)) return false;
    m.triangles.emplace_back(t.v[0], t.v[1], t.v[2]);
  }
  return count_self_intersections(m) == 0;
}

// The snap with one tolerance: the repaired soup, or false when it did not end clean.
bool snap(std::vector<vec3>& points, std::vector<SoupTriangle>& triangles, const Tolerance& tol) {
  std::vector<vec3> p = points;
  std::vector<SoupTriangle> t = triangles;
  weld(p, t, tol);
  split_at_edge_points(p, t, tol);
  cancel_opposite_pairs(t);
  split_pinches(p, t);
  DoubleMesh dm;
  const MaterialOf mat = dm.add_property_map<Face, int>("f:material", -1).first;
  if (!build(p, t, dm, mat)) return false;
  write_back(dm, mat, p, t);
  if (!clean(dm, p, t)) return false;
  points = std::move(p);
  triangles = std::move(t);
  return true;
}

}  // namespace

bool repair_rounded(std::vector<vec3>& points, std::vector<SoupTriangle>& triangles, bool crossing) {
  if (!crossing && !has_degeneracies(points, triangles)) return false;  // nothing to do
  try {
    // Exactly first; then within 2^-40 and 2^-30 of the size (1e-12, 1e-9 relative).
    double size = 0;
    for (const auto& p : points) size = std::max({size, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
    for (double eps : {0.0, std::ldexp(size, -40), std::ldexp(size, -30)})
      if (snap(points, triangles, Tolerance{eps})) return true;
    DoubleMesh dm;
    const MaterialOf mat = dm.add_property_map<Face, int>("f:material", -1).first;
    if (!build(points, triangles, dm, mat)) return false;
    cgal_repair(dm, mat);
    if (!closed_without_degeneracies(dm)) return false;
    write_back(dm, mat, points, triangles);
    return true;
  } catch (const std::exception&) {
    return false;  // CGAL gave up: keep the plain rounding
  }
}

}  // namespace r3d::csg::cgal
