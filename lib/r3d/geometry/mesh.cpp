#include "r3d/geometry/mesh.h"

#include "r3d/core/cancel.h"

#include <algorithm>
#include <array>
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
  positions.insert(positions.end(), other.positions.begin(), other.positions.end());
  if (keep_normals) normals.insert(normals.end(), other.normals.begin(), other.normals.end());
  else normals.clear();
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

namespace {

// Every directed edge a -> b of the triangles, by the vertices' ids (the indices themselves
// when `ids` is empty), grouped by a and sorted by b: the edges from a end at
// to[start[a]] .. to[start[a + 1] - 1]. Triangles degenerate under the ids are left out and
// counted. Built in two passes over the triangles, without a map (a million triangles in a
// few tens of milliseconds: Scene::add runs it on every mesh).
struct DirectedEdges {
  std::vector<std::uint32_t> start, to;
  std::size_t degenerate = 0;

  std::size_t uses(std::uint32_t a, std::uint32_t b) const {
    const auto first = to.begin() + start[a], last = to.begin() + start[a + 1];
    const auto [lo, hi] = std::equal_range(first, last, b);
    return std::size_t(hi - lo);
  }
};

DirectedEdges directed_edges(const Mesh& mesh, const std::vector<std::uint32_t>& ids) {
  auto id = [&](std::uint32_t v) { return ids.empty() ? v : ids[v]; };
  std::size_t n = 0;
  for (const uvec3& t : mesh.triangles) n = std::max<std::size_t>({n, id(t.x) + 1u, id(t.y) + 1u, id(t.z) + 1u});
  DirectedEdges e;
  e.start.assign(n + 1, 0);
  auto proper = [&](const uvec3& t) { return id(t.x) != id(t.y) && id(t.y) != id(t.z) && id(t.x) != id(t.z); };
  for (const uvec3& t : mesh.triangles) {
    if (!proper(t)) {
      ++e.degenerate;
      continue;
    }
    for (int k = 0; k < 3; ++k) ++e.start[id(t[k]) + 1];
  }
  for (std::size_t a = 0; a < n; ++a) e.start[a + 1] += e.start[a];
  e.to.resize(e.start[n]);
  std::vector<std::uint32_t> fill(e.start.begin(), e.start.end() - 1);
  check_cancelled();  // millions of triangles take seconds
  for (const uvec3& t : mesh.triangles)
    if (proper(t))
      for (int k = 0; k < 3; ++k) e.to[fill[id(t[k])]++] = id(t[(k + 1) % 3]);
  check_cancelled();
  for (std::size_t a = 0; a < n; ++a) std::sort(e.to.begin() + e.start[a], e.to.begin() + e.start[a + 1]);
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
  for (std::uint32_t a = 0; a + 1 < e.start.size(); ++a) {
    if ((a & 0xFFFF) == 0) check_cancelled();
    for (std::uint32_t k = e.start[a]; k < e.start[a + 1]; ++k) {
      const std::uint32_t b = e.to[k];
      if ((k + 1 < e.start[a + 1] && e.to[k + 1] == b) || e.uses(b, a) != 1) return false;
    }
  }
  return true;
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
