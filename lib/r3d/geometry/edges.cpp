#include "r3d/geometry/edges.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace r3d {

std::vector<std::uint8_t> feature_edges(const Mesh& mesh, double angle_degrees) {
  struct HalfEdge { std::uint32_t lo, hi, tri; std::uint8_t k; };
  std::vector<HalfEdge> all;
  all.reserve(mesh.triangles.size() * 3);
  for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for (std::uint8_t k = 0; k < 3; ++k) {
      const std::uint32_t a = mesh.triangles[t][k], b = mesh.triangles[t][(k + 1) % 3];
      all.push_back({std::min(a, b), std::max(a, b), t, k});
    }
  // Edges are matched by vertex index; positions repeated under other indices are matched
  // through a position sort so that split vertices (creases) do not look like boundaries.
  std::vector<std::uint32_t> canon(mesh.positions.size());
  {
    std::vector<std::uint32_t> idx(mesh.positions.size());
    for (std::uint32_t i = 0; i < idx.size(); ++i) idx[i] = i;
    auto less = [&](std::uint32_t a, std::uint32_t b) {
      const auto &p = mesh.positions[a], &q = mesh.positions[b];
      return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
    };
    std::sort(idx.begin(), idx.end(), less);
    for (std::size_t i = 0; i < idx.size(); ++i)
      canon[idx[i]] = (i > 0 && mesh.positions[idx[i]] == mesh.positions[idx[i - 1]]) ? canon[idx[i - 1]] : idx[i];
  }
  for (auto& e : all) {
    const std::uint32_t a = canon[e.lo], b = canon[e.hi];
    e.lo = std::min(a, b);
    e.hi = std::max(a, b);
  }
  std::sort(all.begin(), all.end(), [](const HalfEdge& a, const HalfEdge& b) {
    return std::tie(a.lo, a.hi, a.tri, a.k) < std::tie(b.lo, b.hi, b.tri, b.k);
  });
  const double cos_limit = std::cos(radians(angle_degrees));
  std::vector<std::uint8_t> bits(mesh.triangles.size(), 0);
  for (std::size_t i = 0; i < all.size();) {
    std::size_t j = i;
    while (j < all.size() && all[j].lo == all[i].lo && all[j].hi == all[i].hi) ++j;
    bool feature = (j - i) != 2;
    if (!feature)
      feature = glm::dot(mesh.face_normal(all[i].tri), mesh.face_normal(all[i + 1].tri)) < cos_limit;
    if (feature)
      for (std::size_t k = i; k < j; ++k) bits[all[k].tri] |= std::uint8_t(1u << all[k].k);
    i = j;
  }
  return bits;
}

}  // namespace r3d
