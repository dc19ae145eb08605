// Mesh data: bounds, transforms, appending, face normals, topology.
#include "r3d/geometry/mesh.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <set>

#include <glm/gtc/matrix_transform.hpp>

using namespace r3d;
using namespace r3d::test;

namespace {

// Every face normal points away from the centre (for convex meshes around it).
bool outward(const Mesh& m, const vec3& center) {
  for (std::size_t t = 0; t < m.triangle_count(); ++t) {
    const auto& tri = m.triangles[t];
    const vec3 c = (m.positions[tri.x] + m.positions[tri.y] + m.positions[tri.z]) / 3.0;
    if (glm::dot(m.face_normal(t), c - center) <= 0) return false;
  }
  return true;
}

}  // namespace

TEST_CASE("the test meshes are closed and outward facing", "[geometry]") {
  CHECK(outward(make_cube(1.0), vec3(0)));
  CHECK(outward(make_uv_sphere(1.0, 16, 8), vec3(0)));
  CHECK(outward(make_tetrahedron(), vec3(0)));
  for (const Mesh& m : {make_cube(1.0), make_uv_sphere(1.0, 16, 8), make_tetrahedron()}) {
    const MeshTopology t = analyze_topology(m);
    CHECK(t.closed);
    CHECK(t.boundary_edges == 0);
    CHECK(t.rejected_faces == 0);
  }
  CHECK(make_uv_sphere(1.0, 16, 8).triangle_count() == 2 * 16 * 7);
}

TEST_CASE("analyze_topology finds boundaries and faces OpenMesh refuses", "[geometry]") {
  const MeshTopology quad = analyze_topology(make_quad());
  CHECK_FALSE(quad.closed);
  CHECK(quad.boundary_edges == 4);
  // Three triangles on one edge: the third cannot be added to a manifold.
  Mesh fin = make_quad();
  fin.positions.push_back({0, 0, 1});
  fin.triangles.push_back({0, 2, 4});
  CHECK(analyze_topology(fin).rejected_faces == 1);
  CHECK_FALSE(analyze_topology(fin).closed);
  CHECK_FALSE(analyze_topology(Mesh{}).closed);
}

TEST_CASE("Mesh::bounds and face_normal", "[geometry]") {
  const Mesh c = make_cube(2.0, {1, 2, 3});
  const Bounds b = c.bounds();
  CHECK(b.min == vec3(-1, 0, 1));
  CHECK(b.max == vec3(3, 4, 5));
  CHECK(b.center() == vec3(1, 2, 3));
  CHECK(b.radius() == Approx(2 * std::sqrt(3.0)));
  CHECK(make_triangle({0, 0, 0}, {2, 0, 0}, {0, 3, 0}).face_normal(0) == vec3(0, 0, 1));
  CHECK(make_triangle({0, 0, 0}, {1, 1, 1}, {2, 2, 2}).face_normal(0) == vec3(0));  // degenerate
  CHECK(Mesh{}.bounds().empty());
}

TEST_CASE("Mesh::transform moves positions, normals by the inverse transpose, keeps winding",
          "[geometry]") {
  Mesh m = make_triangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  m.normals.assign(3, glm::normalize(vec3(1, 1, 1)));
  m.transform(glm::scale(mat4(1.0), vec3(2, 1, 1)));
  CHECK(m.positions[1] == vec3(2, 0, 0));
  // A plane x + y + z = c becomes x/2 + y + z = c: normal (1/2, 1, 1), normalised.
  CHECK(glm::length(m.normals[0] - glm::normalize(vec3(0.5, 1, 1))) < 1e-12);
  // A mirror keeps the cube's faces outward.
  Mesh c = make_cube(1.0, {3, 0, 0});
  c.transform(glm::scale(mat4(1.0), vec3(-1, 1, 1)));
  CHECK(c.bounds().center().x == Approx(-3));
  CHECK(outward(c, {-3, 0, 0}));
  CHECK(analyze_topology(c).closed);
}

TEST_CASE("Mesh::append offsets indices and keeps normals only when both have them", "[geometry]") {
  Mesh a = make_quad();
  const Mesh b = make_cube(1.0, {5, 0, 0});
  a.append(b);
  CHECK(a.vertex_count() == 4 + 8);
  CHECK(a.triangle_count() == 2 + 12);
  CHECK(a.triangles[2] == b.triangles[0] + uvec3(4));
  CHECK(a.positions[a.triangles.back().x] == b.positions[b.triangles.back().x]);
  CHECK_FALSE(a.has_normals());

  Mesh n1 = make_quad(), n2 = make_quad(1.0, 1.0);
  n1.normals.assign(4, vec3(0, 0, 1));
  n2.normals.assign(4, vec3(0, 0, -1));
  Mesh empty;
  empty.append(n1);
  CHECK(empty.has_normals());
  n1.append(n2);
  REQUIRE(n1.has_normals());
  CHECK(n1.normals[5] == vec3(0, 0, -1));
  n1.append(make_quad());  // without normals: all are dropped
  CHECK_FALSE(n1.has_normals());
}

TEST_CASE("closed_surface by index or by welded position and not when open or flipped or empty", "[geometry][mesh]") {
  const Mesh cube = make_cube(1.0, vec3(1, 0, 0));  // x in {0, 2}
  CHECK(closed_surface(cube));
  // Every triangle with its own corners, as for per-face normals; the copies at x = 0 say -0.
  Mesh split;
  for (const uvec3& t : cube.triangles) {
    for (int k = 0; k < 3; ++k) {
      vec3 p = cube.positions[t[k]];
      if (p.x == 0 && split.positions.size() % 2) p.x = -0.0;
      split.positions.push_back(p);
    }
    const auto n = std::uint32_t(split.positions.size());
    split.triangles.push_back({n - 3, n - 2, n - 1});
  }
  CHECK_FALSE(closed_surface(split));
  const std::vector<std::uint32_t> ids = welded_ids(split);
  CHECK(std::set<std::uint32_t>(ids.begin(), ids.end()).size() == 8);
  CHECK(closed_surface(split, ids));
  // A degenerate triangle changes nothing; a flipped one, a missing one or none at all do.
  Mesh degenerate = cube;
  degenerate.triangles.push_back({0, 0, 1});
  CHECK(closed_surface(degenerate));
  Mesh flipped = cube;
  std::swap(flipped.triangles[0].y, flipped.triangles[0].z);
  CHECK_FALSE(closed_surface(flipped));
  Mesh open = cube;
  open.triangles.pop_back();
  CHECK_FALSE(closed_surface(open));
  CHECK_FALSE(closed_surface(Mesh{}));
  CHECK_FALSE(closed_surface(make_quad()));
}

TEST_CASE("closed_oriented: each edge once each way, as analyze_topology says closed", "[geometry][mesh]") {
  const Mesh cube = make_cube(1.0);
  CHECK(closed_oriented(cube));
  CHECK(analyze_topology(cube).closed);
  Mesh flipped = cube;
  std::swap(flipped.triangles[0].y, flipped.triangles[0].z);
  Mesh open = cube;
  open.triangles.pop_back();
  Mesh degenerate = cube;
  degenerate.triangles.push_back({0, 0, 1});
  // Every face twice: four faces on each edge.
  Mesh doubled = cube;
  doubled.triangles.insert(doubled.triangles.end(), cube.triangles.begin(), cube.triangles.end());
  for (const Mesh* m : std::initializer_list<const Mesh*>{&flipped, &open, &degenerate, &doubled, &cube}) {
    CHECK(closed_oriented(*m) == analyze_topology(*m).closed);
  }
  CHECK_FALSE(closed_oriented(doubled));
  CHECK(closed_surface(doubled));  // balanced, but not what a half-edge mesh holds
  CHECK_FALSE(closed_oriented(Mesh{}));
  CHECK_FALSE(closed_oriented(make_quad()));
  // Two cubes sharing one corner vertex (a vertex where two sheets touch) are closed and
  // oriented: culling them is right.
  Mesh corner = make_cube(1.0);
  corner.append(make_cube(1.0, vec3(2, 2, 2)));
  const std::size_t second = corner.positions.size() - 8;
  std::uint32_t shared = 0, moved = 0;
  for (std::uint32_t i = 0; i < second; ++i)
    if (corner.positions[i] == vec3(1, 1, 1)) shared = i;
  for (std::uint32_t i = std::uint32_t(second); i < corner.positions.size(); ++i)
    if (corner.positions[i] == vec3(1, 1, 1)) moved = i;
  REQUIRE(moved != 0);
  for (uvec3& t : corner.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] == moved) t[k] = shared;
  CHECK(closed_oriented(corner));
}

TEST_CASE("connected_pieces splits by shared vertex ids, in the order of first triangles", "[geometry][mesh]") {
  Mesh two = make_cube(1.0, vec3(5, 0, 0));
  two.append(make_cube(1.0));  // apart: a second piece, listed second
  const std::vector<Mesh> pieces = connected_pieces(two);
  REQUIRE(pieces.size() == 2);
  CHECK(pieces[0].bounds().min.x == 4);
  CHECK(pieces[1].bounds().min.x == -1);
  for (const Mesh& p : pieces) {
    CHECK(p.positions.size() == 8);
    CHECK(p.triangles.size() == 12);
    CHECK(closed_surface(p));
  }
  // One cube whose triangles have their own corners: by index 12 pieces, by position one.
  const Mesh cube = make_cube(1.0);
  Mesh split;
  for (const uvec3& t : cube.triangles) {
    const auto n = std::uint32_t(split.positions.size());
    for (int k = 0; k < 3; ++k) split.positions.push_back(cube.positions[t[k]]);
    split.triangles.push_back({n, n + 1, n + 2});
  }
  CHECK(connected_pieces(split).size() == 12);
  const std::vector<Mesh> welded_cube = connected_pieces(split, welded_ids(split));
  REQUIRE(welded_cube.size() == 1);
  CHECK(welded_cube[0].triangles == split.triangles);  // vertices kept as they were
  CHECK(connected_pieces(Mesh{}).empty());
}
