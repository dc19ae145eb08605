// Small meshes built analytically for the unit tests. All are counter-clockwise seen from
// outside (right-handed), as r3d::Mesh requires.
#pragma once

#include <array>
#include <map>

#include "r3d/geometry/mesh.h"

#include <cmath>
#include <cstdint>

namespace r3d::test {

// Every directed edge is matched by exactly one reverse edge: closed and consistently wound
// (and not empty).
inline bool closed_and_consistent(const Mesh& m) {
  std::map<std::pair<unsigned, unsigned>, int> edges;
  for (const auto& t : m.triangles) {
    const unsigned v[3] = {t.x, t.y, t.z};
    for (int k = 0; k < 3; ++k) ++edges[{v[k], v[(k + 1) % 3]}];
  }
  for (const auto& [e, n] : edges) {
    if (n != 1) return false;
    auto it = edges.find({e.second, e.first});
    if (it == edges.end() || it->second != 1) return false;
  }
  return !edges.empty();
}

// Signed volume enclosed by a closed mesh: the sum of dot(a, cross(b, c)) / 6 over triangles.
inline double signed_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles) {
    const vec3 &a = m.positions[t.x], &b = m.positions[t.y], &c = m.positions[t.z];
    v += glm::dot(a, glm::cross(b, c)) / 6.0;
  }
  return v;
}

// welded(m) (r3d/geometry/mesh.h): surfaces that split vertices for crisp normals (walls,
// bottoms) are closed once welded.

// One triangle.
inline Mesh make_triangle(const vec3& a, const vec3& b, const vec3& c) {
  Mesh m;
  m.positions = {a, b, c};
  m.triangles = {{0, 1, 2}};
  return m;
}

// The square [-half, half]^2 in the plane z = z, facing +z, as two triangles (diagonal 0-2).
inline Mesh make_quad(double half = 1.0, double z = 0.0) {
  Mesh m;
  m.positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

// The cube [-half, half]^3 (centred on `center`): 8 shared corners, 12 triangles, closed.
// Corner i has x = +half when bit 0 is set, y when bit 1, z when bit 2.
inline Mesh make_cube(double half = 1.0, const vec3& center = vec3(0)) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back(center + half * vec3((i & 1) ? 1 : -1, (i & 2) ? 1 : -1, (i & 4) ? 1 : -1));
  // Each face's corners counter-clockwise seen from outside.
  const std::uint32_t faces[6][4] = {
      {0, 2, 3, 1},  // -z
      {4, 5, 7, 6},  // +z
      {0, 1, 5, 4},  // -y
      {2, 6, 7, 3},  // +y
      {0, 4, 6, 2},  // -x
      {1, 3, 7, 5},  // +x
  };
  for (const auto& f : faces) {
    m.triangles.push_back({f[0], f[1], f[2]});
    m.triangles.push_back({f[0], f[2], f[3]});
  }
  return m;
}

// A closed UV sphere: `slices` around the z axis, `stacks` from pole to pole, shared poles and
// no seam (the last slice wraps to the first), so it is a closed 2-manifold.
inline Mesh make_uv_sphere(double radius, int slices, int stacks, const vec3& center = vec3(0)) {
  Mesh m;
  m.positions.push_back(center + vec3(0, 0, radius));  // north pole: 0
  for (int i = 1; i < stacks; ++i) {
    const double theta = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double phi = 2 * kPi * j / slices;
      m.positions.push_back(center + radius * vec3(std::sin(theta) * std::cos(phi),
                                                   std::sin(theta) * std::sin(phi), std::cos(theta)));
    }
  }
  const auto south = std::uint32_t(m.positions.size());
  m.positions.push_back(center + vec3(0, 0, -radius));
  auto ring = [&](int i, int j) { return std::uint32_t(1 + (i - 1) * slices + (j % slices)); };
  for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const auto a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({a, c, d});
    }
  for (int j = 0; j < slices; ++j) m.triangles.push_back({south, ring(stacks - 1, j + 1), ring(stacks - 1, j)});
  return m;
}

// A regular tetrahedron inscribed in the unit sphere.
inline Mesh make_tetrahedron() {
  Mesh m;
  m.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  m.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return m;
}

}  // namespace r3d::test
