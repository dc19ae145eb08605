// Vertex normals through OpenMesh: creases, smooth surfaces, area weighting.
#include "r3d/geometry/mesh.h"

#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <cmath>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

using namespace r3d;
using namespace r3d::test;

namespace {

// Every triangle of `out` sits on the same positions as the same triangle of `in`.
void check_same_geometry(const Mesh& in, const Mesh& out) {
  REQUIRE(out.triangle_count() == in.triangle_count());
  REQUIRE(out.has_normals());
  for (std::size_t t = 0; t < in.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) REQUIRE(out.positions[out.triangles[t][k]] == in.positions[in.triangles[t][k]]);
}

bool axis_aligned(const vec3& n) {
  int ones = 0, zeros = 0;
  for (int k = 0; k < 3; ++k) {
    ones += std::abs(std::abs(n[k]) - 1) < 1e-12;
    zeros += std::abs(n[k]) < 1e-12;
  }
  return ones == 1 && zeros == 2;
}

}  // namespace

TEST_CASE("with_vertex_normals splits a cube at its 90-degree creases: 24 corners", "[geometry][normals]") {
  const Mesh cube = make_cube(1.0);
  const Mesh out = with_vertex_normals(cube, 30.0);
  check_same_geometry(cube, out);
  CHECK(out.vertex_count() == 24);
  // Each corner normal is its face's normal: axis-aligned, outward.
  for (std::size_t t = 0; t < out.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const vec3 n = out.normals[out.triangles[t][k]];
      INFO("triangle " << t << " corner " << k);
      CHECK(axis_aligned(n));
      CHECK(glm::dot(n, out.face_normal(t)) == Approx(1.0));
    }
  // Three distinct normals at each of the 8 corners.
  std::map<std::tuple<double, double, double>, std::set<std::tuple<double, double, double>>> at;
  for (std::size_t v = 0; v < out.vertex_count(); ++v) {
    const vec3 &p = out.positions[v], &n = out.normals[v];
    at[{p.x, p.y, p.z}].insert({n.x, n.y, n.z});
  }
  CHECK(at.size() == 8);
  for (const auto& [p, normals] : at) CHECK(normals.size() == 3);
}

TEST_CASE("with_vertex_normals does not split at creases under the angle", "[geometry][normals]") {
  const Mesh cube = make_cube(1.0);
  const Mesh out = with_vertex_normals(cube, 180.0);
  check_same_geometry(cube, out);
  CHECK(out.vertex_count() == 8);
  // Smooth corners lean out of all three faces.
  for (std::size_t v = 0; v < 8; ++v) {
    const vec3 n = out.normals[v], p = out.positions[v];
    CHECK(glm::length(n) == Approx(1.0));
    for (int k = 0; k < 3; ++k) CHECK(n[k] * p[k] > 0.1);
  }
}

TEST_CASE("with_vertex_normals: a fine sphere is smooth, one normal per vertex", "[geometry][normals]") {
  const Mesh sphere = make_uv_sphere(2.0, 48, 24);
  const Mesh out = with_vertex_normals(sphere, 30.0);
  check_same_geometry(sphere, out);
  CHECK(out.vertex_count() == sphere.vertex_count());
  for (std::size_t v = 0; v < out.vertex_count(); ++v) {
    const vec3 radial = glm::normalize(out.positions[v]);
    CHECK(glm::dot(out.normals[v], radial) > 0.998);
    CHECK(glm::length(out.normals[v]) == Approx(1.0));
  }
}

TEST_CASE("with_vertex_normals at 0 degrees gives every plane its own normals", "[geometry][normals]") {
  const Mesh tet = make_tetrahedron();
  const Mesh out = with_vertex_normals(tet, 0.0);
  check_same_geometry(tet, out);
  CHECK(out.vertex_count() == 12);
  for (std::size_t t = 0; t < 4; ++t)
    for (int k = 0; k < 3; ++k) CHECK(glm::length(out.normals[out.triangles[t][k]] - out.face_normal(t)) < 1e-12);
  // Coplanar triangles (the halves of a cube face) still share their corners.
  CHECK(with_vertex_normals(make_cube(1.0), 0.0).vertex_count() == 24);
}

TEST_CASE("with_vertex_normals on an open surface smooths up to the boundary", "[geometry][normals]") {
  // A strip of two quads folded 20 degrees along x = 0 (under the crease angle): every vertex
  // keeps one normal, the area-weighted sum over all its faces, boundary vertices included.
  Mesh m;
  const double h = std::tan(radians(10));
  m.positions = {{-1, 0, h}, {0, 0, 0}, {1, 0, h}, {-1, 1, h}, {0, 1, 0}, {1, 1, h}};
  m.triangles = {{0, 1, 4}, {0, 4, 3}, {1, 2, 5}, {1, 5, 4}};
  const Mesh out = with_vertex_normals(m, 30.0);
  check_same_geometry(m, out);
  CHECK(out.vertex_count() == 6);
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = m.triangles[t][k];
      vec3 sum(0);
      for (const auto& f : m.triangles)
        if (f.x == v || f.y == v || f.z == v)
          sum += glm::cross(m.positions[f.y] - m.positions[f.x], m.positions[f.z] - m.positions[f.x]);
      INFO("triangle " << t << " corner " << k << " (vertex " << v << ")");
      CHECK(glm::length(out.normals[out.triangles[t][k]] - glm::normalize(sum)) < 1e-12);
    }
}

TEST_CASE("with_vertex_normals weights face normals by area", "[geometry][normals]") {
  // An open fan of three triangles around the origin with different areas and slopes. The
  // centre's normal is the normalised sum of area * face normal (= the cross products).
  Mesh m;
  m.positions = {{0, 0, 0}, {4, 0, 0.5}, {0, 1, 0.2}, {-1, 0, 0.3}, {0, -3, 0.9}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}};
  const Mesh out = with_vertex_normals(m, 89.0);
  check_same_geometry(m, out);
  vec3 weighted(0), unweighted(0);
  for (std::size_t t = 0; t < 3; ++t) {
    const auto& tri = m.triangles[t];
    weighted += glm::cross(m.positions[tri.y] - m.positions[tri.x], m.positions[tri.z] - m.positions[tri.x]);
    unweighted += m.face_normal(t);
  }
  const vec3 want = glm::normalize(weighted);
  REQUIRE(glm::length(want - glm::normalize(unweighted)) > 0.05);  // the weighting matters here
  for (std::size_t t = 0; t < 3; ++t) {
    const vec3 n = out.normals[out.triangles[t].x];  // the centre corner
    CHECK(glm::length(n - want) < 1e-12);
  }
  CHECK(out.vertex_count() == 5);
}

TEST_CASE("with_vertex_normals keeps faces OpenMesh refuses, flat", "[geometry][normals]") {
  Mesh fin = make_quad();
  fin.positions.push_back({0, 0, 1});
  fin.triangles.push_back({0, 2, 4});  // a third face on edge 0-2
  const Mesh out = with_vertex_normals(fin, 30.0);
  check_same_geometry(fin, out);
  for (int k = 0; k < 3; ++k) CHECK(glm::length(out.normals[out.triangles[2][k]] - fin.face_normal(2)) < 1e-12);
}

TEST_CASE("OpenMesh is silenced without touching std::cerr: other threads' messages all arrive", "[geometry][normals]") {
  // A fan of faces on one edge: OpenMesh refuses all but two, and would print each refusal.
  Mesh fan = make_quad();
  for (int i = 0; i < 20000; ++i) {
    fan.positions.push_back({0, 0, 1 + i});
    fan.triangles.push_back({0, 2, std::uint32_t(fan.positions.size() - 1)});
  }
  std::ostringstream captured;
  std::streambuf* const original = std::cerr.rdbuf(captured.rdbuf());
  std::atomic<bool> done{false};
  std::thread worker([&] {
    for (int k = 0; k < 5; ++k) (void)analyze_topology(fan);
    done = true;
  });
  // Lines written meanwhile (a warning from another thread) must reach the stream: swapping
  // std::cerr's buffer around add_face dropped them and raced with this thread.
  int written = 0;
  while (!done || written < 100) {
    std::cerr << "line\n";
    ++written;
  }
  worker.join();
  const bool good = std::cerr.good();
  std::cerr.rdbuf(original);
  CHECK(good);
  CHECK(captured.str() == [&] {
    std::string s;
    for (int i = 0; i < written; ++i) s += "line\n";
    return s;
  }());
}
