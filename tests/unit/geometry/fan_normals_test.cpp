// Vertex normals of oriented manifolds through flat half-edges (opposite_corners) are those
// OpenMesh's half-edge mesh gives, bit for bit, in any triangle order and at any crease angle;
// other meshes still go through OpenMesh.
#include "r3d/geometry/mesh.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <random>

using namespace r3d;
using namespace r3d::test;

namespace {

bool same_bits(const std::vector<vec3>& a, const std::vector<vec3>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(vec3)) == 0);
}

// The triangles in another order, each starting at another corner.
Mesh shuffled(Mesh m, unsigned seed) {
  std::mt19937 random(seed);
  std::shuffle(m.triangles.begin(), m.triangles.end(), random);
  for (uvec3& t : m.triangles)
    for (unsigned k = random() % 3; k > 0; --k) t = uvec3(t.y, t.z, t.x);
  return m;
}

// A bumpy square grid: an open surface with a boundary.
Mesh grid(int n) {
  Mesh m;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) m.positions.emplace_back(i, j, ((i * 7 + j * 3) % 5) * 0.4);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const std::uint32_t a = i * (n + 1) + j, b = a + 1, c = a + (n + 1), d = c + 1;
      m.triangles.emplace_back(a, c, d);
      m.triangles.emplace_back(a, d, b);
    }
  return m;
}

}  // namespace

TEST_CASE("vertex normals of oriented manifolds without OpenMesh are OpenMesh's", "[geometry][normals]") {
  // The sphere of 60 x 200 has over 16384 triangles (pieces of the parallel walk); the one of
  // 100 x 12 has fans of 100 triangles at its poles (the sequential walk).
  std::vector<Mesh> meshes = {make_cube(),      make_uv_sphere(1.0, 24, 12), make_tetrahedron(), grid(9),
                              make_uv_sphere(1.0, 60, 200), make_uv_sphere(1.0, 100, 12)};
  for (std::size_t k = 0, n = meshes.size(); k < n; ++k) meshes.push_back(shuffled(meshes[k], unsigned(k + 1)));
  for (const Mesh& m : meshes) {
    REQUIRE(manifold_oriented(m));
    const std::vector<std::uint32_t> opposite = opposite_corners(m);
    REQUIRE(opposite.size() == 3 * m.triangles.size());
    for (std::size_t h = 0; h < opposite.size(); ++h)
      if (opposite[h] != kNoCorner) CHECK(opposite[opposite[h]] == h);
    for (double crease : {0.0, 30.0, 89.0, 180.0}) {
      const Mesh ours = with_vertex_normals(m, crease);
      const Mesh theirs = detail::vertex_normals_through_openmesh(m, crease);
      CHECK(ours.triangles == theirs.triangles);
      CHECK(same_bits(ours.positions, theirs.positions));
      CHECK(same_bits(ours.normals, theirs.normals));
    }
  }
  // The cube at 30 degrees: every corner of a face has the face's normal (24 vertices).
  CHECK(with_vertex_normals(make_cube(), 30.0).vertex_count() == 24);
}

TEST_CASE("manifold_oriented: edges shared three times, faces turned, vertices where two solids touch", "[geometry]") {
  const Mesh cube = make_cube();
  CHECK(manifold_oriented(cube));
  // Two cubes meeting at one corner: closed and oriented, but not one fan there.
  Mesh touching = cube;
  Mesh other = make_cube(1.0, vec3(2, 2, 2));
  touching.append(other);
  const vec3 corner(1, 1, 1);
  std::uint32_t a = 0, b = 0;
  for (std::uint32_t v = 0; v < cube.positions.size(); ++v)
    if (touching.positions[v] == corner) a = v;
  for (std::uint32_t v = std::uint32_t(cube.positions.size()); v < touching.positions.size(); ++v)
    if (touching.positions[v] == corner) b = v;
  for (uvec3& t : touching.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] == b) t[k] = a;
  CHECK(closed_oriented(touching));
  CHECK_FALSE(manifold_oriented(touching));
  CHECK(opposite_corners(touching).empty());
  Mesh flipped = cube;
  std::swap(flipped.triangles[0].y, flipped.triangles[0].z);
  CHECK_FALSE(manifold_oriented(flipped));
  Mesh doubled = cube;
  doubled.triangles.push_back(cube.triangles[0]);
  CHECK_FALSE(manifold_oriented(doubled));
  Mesh degenerate = cube;
  degenerate.triangles.emplace_back(0, 0, 1);
  CHECK_FALSE(manifold_oriented(degenerate));
  // Those still get OpenMesh's normals.
  for (const Mesh& m : {touching, flipped, doubled}) {
    const Mesh ours = with_vertex_normals(m, 30.0), theirs = detail::vertex_normals_through_openmesh(m, 30.0);
    CHECK(ours.triangles == theirs.triangles);
    CHECK(same_bits(ours.normals, theirs.normals));
  }
}
