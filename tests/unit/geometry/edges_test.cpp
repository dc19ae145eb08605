// Feature edges for line drawings.
#include "r3d/geometry/edges.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <bitset>

using namespace r3d;
using namespace r3d::test;

namespace {

int bits_set(const std::vector<std::uint8_t>& bits) {
  int n = 0;
  for (auto b : bits) n += int(std::bitset<8>(b).count());
  return n;
}

// Cube edges join corners differing in one coordinate; face diagonals in two.
int coordinates_differing(const vec3& a, const vec3& b) {
  return (a.x != b.x) + (a.y != b.y) + (a.z != b.z);
}

void check_cube_features(const Mesh& cube) {
  const auto bits = feature_edges(cube, 1.0);
  REQUIRE(bits.size() == cube.triangle_count());
  for (std::size_t t = 0; t < cube.triangle_count(); ++t) {
    CHECK((bits[t] & ~7u) == 0);
    for (int k = 0; k < 3; ++k) {
      const vec3 a = cube.positions[cube.triangles[t][k]], b = cube.positions[cube.triangles[t][(k + 1) % 3]];
      const bool feature = bits[t] & (1u << k);
      INFO("triangle " << t << " edge " << k);
      CHECK(feature == (coordinates_differing(a, b) == 1));
    }
  }
  CHECK(bits_set(bits) == 24);  // 12 cube edges, seen from both faces
}

}  // namespace

TEST_CASE("feature_edges: a cube's edges are features, its quad diagonals are not", "[geometry][edges]") {
  check_cube_features(make_cube(1.0));
}

TEST_CASE("feature_edges matches split vertices by position", "[geometry][edges]") {
  // The same cube with its corners split per face (as smooth shading makes it).
  check_cube_features(with_vertex_normals(make_cube(1.0), 30.0));
}

TEST_CASE("feature_edges: boundaries are features, flat interiors are not", "[geometry][edges]") {
  const auto bits = feature_edges(make_quad(), 1.0);
  // Triangles (0,1,2) and (0,2,3): every edge but 0-2 is on the boundary.
  CHECK(bits[0] == 0b011);
  CHECK(bits[1] == 0b110);
}

TEST_CASE("feature_edges follows the angle threshold", "[geometry][edges]") {
  // Neighbouring faces of this sphere meet at under 12 degrees; the two triangles between two
  // rings form a planar isosceles trapezoid, so their diagonal is never a feature.
  const int slices = 32, stacks = 16;
  const Mesh sphere = make_uv_sphere(1.0, slices, stacks);
  CHECK(bits_set(feature_edges(sphere, 30.0)) == 0);
  CHECK(bits_set(feature_edges(sphere, 1.0)) == int(3 * sphere.triangle_count()) - 2 * slices * (stacks - 2));
  // A tetrahedron's faces meet at 109.5 degrees between normals.
  CHECK(bits_set(feature_edges(make_tetrahedron(), 100.0)) == 12);
  CHECK(bits_set(feature_edges(make_tetrahedron(), 120.0)) == 0);
}

TEST_CASE("feature_edges: an edge with three faces is a feature", "[geometry][edges]") {
  Mesh fin = make_quad();
  fin.positions.push_back({0, 0, 1});
  fin.triangles.push_back({0, 2, 4});
  const auto bits = feature_edges(fin, 179.0);
  CHECK((bits[0] & 0b100) != 0);  // edge 2-0 of triangle 0
  CHECK((bits[1] & 0b001) != 0);  // edge 0-2 of triangle 1
  CHECK((bits[2] & 0b001) != 0);  // edge 0-2 of the fin
}
