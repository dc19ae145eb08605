// Binary STL through our own reader (io/stl_io.cpp) gives the mesh OpenMesh's reader gives:
// the same welded vertices in the same order, the same triangles, the same faces dropped;
// files it does not take (non-manifold, a "solid" header) go to OpenMesh.
#include "r3d/io/mesh_io.h"
#include "r3d/io/stl_io.h"

#include "test_meshes.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <random>

using namespace r3d;
using namespace r3d::test;

namespace {

// A binary STL of the mesh's triangles as they are; `header` starts the 80 bytes.
std::string stl_file(TempDir& dir, const Mesh& m, const std::string& header = "test STL") {
  std::string bytes(80, '\0');
  std::memcpy(bytes.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  const auto count = std::uint32_t(m.triangles.size());
  bytes.append(reinterpret_cast<const char*>(&count), 4);
  for (const uvec3& t : m.triangles) {
    float v[12] = {0, 0, 1};
    for (int c = 0; c < 3; ++c)
      for (int k = 0; k < 3; ++k) v[3 + 3 * c + k] = float(m.positions[t[c]][k]);
    bytes.append(reinterpret_cast<const char*>(v), sizeof v);
    bytes.append(2, '\0');
  }
  const std::string path = dir.file("m.stl");
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

void same_as_openmesh(const std::string& path, bool ours) {
  std::size_t degenerate = 0;
  CHECK(read_binary_stl(path, degenerate).has_value() == ours);
  MeshReadInfo a, b;
  const Mesh read = read_mesh(path, &a);
  const Mesh openmesh = detail::read_stl_through_openmesh(path, &b);
  CHECK(read.positions == openmesh.positions);
  CHECK(read.triangles == openmesh.triangles);
  CHECK(read.normals.size() == openmesh.normals.size());
  CHECK(a.dropped_faces == b.dropped_faces);
}

}  // namespace

TEST_CASE("binary STL: our reader welds and numbers as OpenMesh does", "[io][stl]") {
  TempDir dir;
  // Many triangles (the parallel path), in a shuffled order.
  Mesh sphere = make_uv_sphere(1.0, 400, 200);
  std::shuffle(sphere.triangles.begin(), sphere.triangles.end(), std::mt19937(3));
  REQUIRE(sphere.triangles.size() > 100000);
  same_as_openmesh(stl_file(dir, sphere), true);
  same_as_openmesh(stl_file(dir, make_cube()), true);
  // -0 and 0 are one coordinate; the first one read is kept.
  Mesh zeros = make_cube(1.0, vec3(1, 1, 1));  // corners at 0 and 2
  {
    // Every triangle with its own corners, some of them -0.
    Mesh soup;
    for (const uvec3& t : zeros.triangles) {
      for (int c = 0; c < 3; ++c) {
        vec3 p = zeros.positions[t[c]];
        if (soup.positions.size() % 4 == 0)
          for (int k = 0; k < 3; ++k) p[k] = p[k] == 0 ? -0.0 : p[k];
        soup.positions.push_back(p);
      }
      const auto n = std::uint32_t(soup.positions.size());
      soup.triangles.emplace_back(n - 3, n - 2, n - 1);
    }
    same_as_openmesh(stl_file(dir, soup), true);
    const Mesh read = read_mesh(stl_file(dir, soup));
    CHECK(read.vertex_count() == 8);
  }
  // A triangle whose corners weld together: dropped and counted, as OpenMesh drops it.
  Mesh with_sliver = make_cube();
  with_sliver.triangles.emplace_back(0, 0, 1);
  same_as_openmesh(stl_file(dir, with_sliver), true);
  MeshReadInfo info;
  read_mesh(stl_file(dir, with_sliver), &info);
  CHECK(info.dropped_faces == 1);
}

TEST_CASE("binary STL: files our reader leaves to OpenMesh", "[io][stl]") {
  TempDir dir;
  // Two cubes sharing an edge's worth of corners: not a manifold, OpenMesh splits faces off.
  Mesh two = make_cube();
  two.append(make_cube(1.0, vec3(2, 2, 0)));
  same_as_openmesh(stl_file(dir, two), false);
  // A header starting with "solid" is OpenMesh's to judge (ASCII or binary).
  std::size_t degenerate = 0;
  CHECK_FALSE(read_binary_stl(stl_file(dir, make_cube(), "solid but binary"), degenerate).has_value());
  // A tiny coordinate (OpenMesh joins floats within FLT_MIN).
  Mesh tiny = make_cube();
  tiny.positions[0].x = 1e-38;
  same_as_openmesh(stl_file(dir, tiny), false);
}
