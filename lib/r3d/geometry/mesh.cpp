#include "r3d/geometry/mesh.h"

#include "r3d/core/cancel.h"
#include "r3d/core/huge_pages.h"
#include "r3d/core/thread_pool.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <map>
#include <utility>

namespace r3d {

Bounds Mesh::bounds() const {
  Bounds b;
  for (const auto& p : positions) b.add(p);
  return b;
}

void Mesh::transform(const mat4& m) {
  for (auto& p : positions) p = vec3(m * vec4(p, 1.0));
  if (!normals.empty()) {
    const mat3 n = glm::transpose(glm::inverse(mat3(m)));
    for (auto& v : normals) {
      vec3 t = n * v;
      double len = glm::length(t);
      v = len > 0 ? t / len : t;
    }
  }
  // A mirroring transform turns the winding inside out; keep triangles outward.
  if (glm::determinant(mat3(m)) < 0)
    for (auto& t : triangles) std::swap(t.y, t.z);
}

void Mesh::append(const Mesh& other) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  const bool keep_normals = (has_normals() || positions.empty()) && other.has_normals();
  const bool keep_uvs = (has_uvs() || positions.empty()) && other.has_uvs();
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  if (keep_normals) normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  else normals.clear();
  if (keep_uvs) uvs.insert(uvs.end(), other.uvs.begin(), other.uvs.end());
  else uvs.clear();
  for (const auto& t : other.triangles) triangles.push_back(t + uvec3(base));
}

vec3 Mesh::face_normal(std::size_t t) const {
  const auto& tri = triangles[t];
  vec3 n = glm::cross(positions[tri.y] - positions[tri.x], positions[tri.z] - positions[tri.x]);
  double len = glm::length(n);
  return len > 0 ? n / len : vec3(0);
}

std::vector<std::uint32_t> welded_ids(const Mesh& mesh) {
  std::map<std::array<double, 3>, std::uint32_t> at;
  std::vector<std::uint32_t> id(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const vec3& p = mesh.positions[i];
    id[i] = at.emplace(std::array<double, 3>{p.x + 0.0, p.y + 0.0, p.z + 0.0}, std::uint32_t(at.size())).first->second;
  }
  return id;
}

Mesh welded(const Mesh& mesh) {
  const std::vector<std::uint32_t> id = welded_ids(mesh);
  Mesh out;
  for (std::size_t i = 0; i < id.size(); ++i)
    if (id[i] == out.positions.size()) out.positions.push_back(mesh.positions[i]);  // ids count up from 0
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) out.triangles.emplace_back(id[t.x], id[t.y], id[t.z]);
  return out;
}

Mesh without_uvs(const Mesh& mesh) {
  const bool normals = mesh.has_normals();
  std::map<std::array<double, 6>, std::uint32_t> at;
  std::vector<std::uint32_t> id(mesh.positions.size());
  Mesh out;
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const vec3& p = mesh.positions[i];
    const vec3 n = normals ? mesh.normals[i] : vec3(0);
    const auto [it, added] =
        at.emplace(std::array<double, 6>{p.x + 0.0, p.y + 0.0, p.z + 0.0, n.x, n.y, n.z}, std::uint32_t(out.positions.size()));
    if (added) {
      out.positions.push_back(p);
      if (normals) out.normals.push_back(n);
    }
    id[i] = it->second;
  }
  out.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) out.triangles.emplace_back(id[t.x], id[t.y], id[t.z]);
  return out;
}

namespace {

// Every directed edge a -> b of the triangles, by the vertices' ids (the indices themselves
// when `ids` is empty), grouped by a and sorted by b: the edges from a end at
// to[start[a]] .. to[start[a + 1] - 1]. Triangles degenerate under the ids are left out and
// counted. Built in two passes over the triangles, without a map (a million triangles in a
// few tens of milliseconds: Scene::add runs it on every mesh).
// EdgeTable<T> keeps a T per edge (sorted by it): the edge's end, or more.
template <class T>
struct EdgeTable {
  std::vector<std::uint32_t> start;
  std::vector<T> to;
  std::size_t degenerate = 0;
};

struct DirectedEdges : EdgeTable<std::uint32_t> {

  std::size_t uses(std::uint32_t a, std::uint32_t b) const {
    const auto first = to.begin() + start[a], last = to.begin() + start[a + 1];
    const auto [lo, hi] = std::equal_range(first, last, b);
    return std::size_t(hi - lo);
  }
};

// Built in pieces of the vertices, in parallel: each piece scans all triangles and keeps the
// edges that start in it, so the table is the same however many pieces there are.
// value(t, k, id, i): what the table keeps for the edge from corner k of triangle t (the i-th).
template <class T, class Value>
void build_edges(EdgeTable<T>& e, const Mesh& mesh, const std::vector<std::uint32_t>& ids, Value value) {
  auto id = [&](std::uint32_t v) { return ids.empty() ? v : ids[v]; };
  auto proper = [&](const uvec3& t) { return id(t.x) != id(t.y) && id(t.y) != id(t.z) && id(t.x) != id(t.z); };
  std::size_t n = 0;
  if (ids.empty()) {
    for (const uvec3& t : mesh.triangles) n = std::max<std::size_t>({n, t.x + 1u, t.y + 1u, t.z + 1u});
  } else {
    for (const uvec3& t : mesh.triangles) n = std::max<std::size_t>({n, id(t.x) + 1u, id(t.y) + 1u, id(t.z) + 1u});
  }
  e.start.assign(n + 1, 0);
  const std::size_t pieces = mesh.triangles.size() < 100000 ? 1 : std::min<std::size_t>(resolve_threads(0), 16);
  auto piece_begin = [&](std::size_t p) { return std::uint32_t(n * p / pieces); };
  // Edges from each vertex, counted at start[a + 1]; each piece's total.
  std::vector<std::size_t> piece_edges(pieces, 0);
  parallel_for(pieces, 0, [&](std::size_t p) {
    const std::uint32_t lo = piece_begin(p), hi = piece_begin(p + 1);
    std::size_t edges = 0;
    for (const uvec3& t : mesh.triangles) {
      if (!proper(t)) continue;
      for (int k = 0; k < 3; ++k)
        if (const std::uint32_t a = id(t[k]); a >= lo && a < hi) ++e.start[a + 1], ++edges;
    }
    piece_edges[p] = edges;
  });
  for (const uvec3& t : mesh.triangles) e.degenerate += !proper(t);
  std::size_t total = 0;
  for (std::size_t& c : piece_edges) total += std::exchange(c, total);  // each piece's first edge
  reserve_huge(e.to, total);
  e.to.resize(total);
  check_cancelled();  // millions of triangles take seconds
  parallel_for(pieces, 0, [&](std::size_t p) {
    const std::uint32_t lo = piece_begin(p), hi = piece_begin(p + 1);
    // start[lo] is the previous piece's to write: this piece's first edges start at its total.
    std::vector<std::uint32_t> begin(hi - lo);
    auto run = std::uint32_t(piece_edges[p]);
    for (std::uint32_t a = lo; a < hi; ++a) {
      begin[a - lo] = run;
      e.start[a + 1] = run += e.start[a + 1];
    }
    std::vector<std::uint32_t> fill = begin;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
      if (const uvec3& t = mesh.triangles[i]; proper(t))
        for (int k = 0; k < 3; ++k)
          if (const std::uint32_t a = id(t[k]); a >= lo && a < hi) e.to[fill[a - lo]++] = value(t, k, id, i);
    for (std::uint32_t a = lo; a < hi; ++a) std::sort(e.to.begin() + begin[a - lo], e.to.begin() + e.start[a + 1]);
  });
  check_cancelled();
}

DirectedEdges directed_edges(const Mesh& mesh, const std::vector<std::uint32_t>& ids) {
  DirectedEdges e;
  build_edges(e, mesh, ids, [](const uvec3& t, int k, auto id, std::size_t) { return id(t[(k + 1) % 3]); });
  return e;
}

}  // namespace

bool closed_surface(const Mesh& mesh, const std::vector<std::uint32_t>& ids) {
  const DirectedEdges e = directed_edges(mesh, ids);
  for (std::uint32_t a = 0; a + 1 < e.start.size(); ++a)
    for (std::uint32_t k = e.start[a]; k < e.start[a + 1]; ++k)
      if (e.uses(a, e.to[k]) != e.uses(e.to[k], a)) return false;
  return !e.to.empty();
}

bool closed_oriented(const Mesh& mesh) {
  const DirectedEdges e = directed_edges(mesh, {});
  if (e.degenerate > 0 || e.to.empty()) return false;
  // In pieces of the vertices, in parallel (the workers check the caller's cancel token).
  std::atomic<bool> closed{true};
  parallel_ranges(e.start.size() - 1, [&](std::size_t begin, std::size_t end) {
    for (auto a = std::uint32_t(begin); a < end && closed.load(std::memory_order_relaxed); ++a)
      for (std::uint32_t k = e.start[a]; k < e.start[a + 1]; ++k) {
        const std::uint32_t b = e.to[k];
        if ((k + 1 < e.start[a + 1] && e.to[k + 1] == b) || e.uses(b, a) != 1) closed = false;
      }
  });
  return closed;
}

namespace {

// Every edge a -> b as (b, its corner): the corner 3 i + k of triangle i that the edge leads
// into (b = triangles[i][k]), sorted by b.
EdgeTable<std::uint64_t> corner_edges(const Mesh& mesh) {
  EdgeTable<std::uint64_t> e;
  build_edges(e, mesh, {}, [](const uvec3& t, int k, auto, std::size_t i) {
    return std::uint64_t(t[(k + 1) % 3]) << 32 | std::uint64_t(3 * i + (k + 1) % 3);
  });
  return e;
}

// The corner of the edge a -> b, or -1 when there is none.
std::int64_t corner_of(const EdgeTable<std::uint64_t>& e, std::uint32_t a, std::uint32_t b) {
  const auto first = e.to.begin() + e.start[a], last = e.to.begin() + e.start[a + 1];
  const auto it = std::lower_bound(first, last, std::uint64_t(b) << 32);
  return it != last && std::uint32_t(*it >> 32) == b ? std::int64_t(std::uint32_t(*it)) : -1;
}

// Whether the table's mesh is an oriented manifold (manifold_oriented).
bool manifold_table(const Mesh& mesh, const EdgeTable<std::uint64_t>& e) {
  if (e.degenerate > 0 || e.to.empty()) return false;
  // Around a, the triangle (a, b, c) leads from b to c: the triangles at a are one fan when
  // those steps make one path or one cycle through all of them.
  auto third = [&](std::uint64_t edge) {
    const std::uint32_t corner = std::uint32_t(edge);
    return mesh.triangles[corner / 3][(corner % 3 + 1) % 3];
  };
  const std::size_t vertices = e.start.size() - 1, piece = 1 << 14;
  std::atomic<bool> manifold{true};
  parallel_for((vertices + piece - 1) / piece, 0, [&](std::size_t p) {
    std::vector<std::uint32_t> thirds;
    const auto end = std::uint32_t(std::min(vertices, (p + 1) * piece));
    for (auto a = std::uint32_t(p * piece); a < end && manifold.load(std::memory_order_relaxed); ++a) {
      const auto first = e.to.begin() + e.start[a], last = e.to.begin() + e.start[a + 1];
      if (first == last) continue;
      // An edge a -> b twice: more than two faces at an edge, or two facing the same way.
      for (auto it = first; it + 1 < last; ++it)
        if ((*it >> 32) == (it[1] >> 32)) manifold = false;
      // The path's start: a b that is no triangle's c (none: a cycle, start anywhere).
      thirds.clear();
      for (auto it = first; it != last; ++it) thirds.push_back(third(*it));
      std::sort(thirds.begin(), thirds.end());
      std::uint32_t start = std::uint32_t(*first >> 32);
      std::size_t starts = 0;
      for (auto it = first; it != last; ++it)
        if (!std::binary_search(thirds.begin(), thirds.end(), std::uint32_t(*it >> 32))) start = std::uint32_t(*it >> 32), ++starts;
      std::size_t steps = 0;
      for (std::uint32_t b = start; steps <= std::size_t(last - first);) {
        const std::int64_t corner = corner_of(e, a, b);
        if (corner < 0) break;
        b = third(std::uint64_t(corner));
        ++steps;
        if (b == start) break;
      }
      if (starts > 1 || steps != std::size_t(last - first)) manifold = false;
    }
  });
  return manifold;
}

}  // namespace

bool manifold_oriented(const Mesh& mesh) { return manifold_table(mesh, corner_edges(mesh)); }

std::vector<std::uint32_t> opposite_corners(const Mesh& mesh) {
  const EdgeTable<std::uint64_t> e = corner_edges(mesh);
  if (!manifold_table(mesh, e)) return {};
  std::vector<std::uint32_t> opposite;
  reserve_huge(opposite, 3 * mesh.triangles.size());
  opposite.resize(3 * mesh.triangles.size());
  parallel_ranges(mesh.triangles.size(), [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      for (int c = 0; c < 3; ++c) {
        // Corner c's edge runs from the corner before it; the other way, it leads into that one.
        const std::uint32_t a = mesh.triangles[i][(c + 2) % 3], b = mesh.triangles[i][c];
        const std::int64_t other = corner_of(e, b, a);
        opposite[3 * i + c] = other < 0 ? kNoCorner : std::uint32_t(other);
      }
  });
  return opposite;
}

std::vector<Mesh> connected_pieces(const Mesh& mesh, const std::vector<std::uint32_t>& ids) {
  auto weld = [&](std::uint32_t v) { return ids.empty() ? v : ids[v]; };
  std::vector<std::uint32_t> parent(mesh.positions.size());
  for (std::uint32_t i = 0; i < parent.size(); ++i) parent[i] = i;
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const uvec3& t : mesh.triangles)
    for (int k = 1; k < 3; ++k) parent[find(weld(t[k]))] = find(weld(t[0]));
  std::map<std::uint32_t, std::size_t> piece_of;  // root -> piece, numbered by first triangle
  std::vector<Mesh> pieces;
  std::vector<std::map<std::uint32_t, std::uint32_t>> index;  // mesh vertex -> piece vertex
  for (const uvec3& t : mesh.triangles) {
    const auto [it, fresh] = piece_of.emplace(find(weld(t[0])), pieces.size());
    if (fresh) pieces.emplace_back(), index.emplace_back();
    Mesh& m = pieces[it->second];
    uvec3 out;
    for (int k = 0; k < 3; ++k) {
      const auto [v, added] = index[it->second].emplace(t[k], std::uint32_t(m.positions.size()));
      if (added) {
        m.positions.push_back(mesh.positions[t[k]]);
        if (mesh.has_normals()) m.normals.push_back(mesh.normals[t[k]]);
      }
      out[k] = v->second;
    }
    m.triangles.push_back(out);
  }
  return pieces;
}

}  // namespace r3d
