#include "r3d/geometry/mesh.h"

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

}  // namespace r3d
