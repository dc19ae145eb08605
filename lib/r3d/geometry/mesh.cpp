#include "r3d/geometry/mesh.h"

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

bool closed_surface(const Mesh& mesh, const std::vector<std::uint32_t>& ids) {
  // (low id, high id) -> uses from low to high minus uses from high to low.
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (const uvec3& t : mesh.triangles) {
    const std::uint32_t v[3] = {ids.empty() ? t.x : ids[t.x], ids.empty() ? t.y : ids[t.y],
                                ids.empty() ? t.z : ids[t.z]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = v[k], b = v[(k + 1) % 3];
      edges[{std::min(a, b), std::max(a, b)}] += a < b ? 1 : -1;
    }
  }
  for (const auto& e : edges)
    if (e.second != 0) return false;
  return !edges.empty();
}

}  // namespace r3d
