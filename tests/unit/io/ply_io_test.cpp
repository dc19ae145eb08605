// PLY read by our own reader (io/ply_io.cpp): the Stanford bunny as its files say,
// binary files in both byte orders, and malformed files as located errors.
#include "r3d/io/ply_io.h"

#include "r3d/core/error.h"
#include "r3d/io/mesh_io.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace r3d;
using namespace r3d::test;

namespace {

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

// Appends a value in the given byte order.
template <class T>
void put(std::string& s, T v, bool big_endian) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if (big_endian == (std::endian::native == std::endian::little)) std::reverse(b, b + sizeof(T));
  s.append(b, sizeof(T));
}

// A tetrahedron with normals, a `confidence` property between them, a face list with a `uchar`
// count and `int` indices, an extra `flags` property after the list and an `edge` element.
std::string binary_tetrahedron(bool big_endian) {
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment made by the test\nelement vertex 4\nproperty double x\nproperty double y\n"
                  "property float confidence\nproperty double z\nproperty float nx\nproperty float ny\n"
                  "property float nz\nelement face 4\nproperty list uchar int vertex_indices\n"
                  "property ushort flags\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  const double p[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& v : p) {
    put(s, v[0], big_endian);
    put(s, v[1], big_endian);
    put(s, 0.5f, big_endian);
    put(s, v[2], big_endian);
    for (int k = 0; k < 3; ++k) put(s, float(v[k] + 1), big_endian);
  }
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : f) {
    put(s, std::uint8_t(3), big_endian);
    for (int i : t) put(s, std::int32_t(i), big_endian);
    put(s, std::uint16_t(7), big_endian);
  }
  put(s, std::int32_t(0), big_endian);
  put(s, std::int32_t(1), big_endian);
  return s;
}

}  // namespace

TEST_CASE("read_ply: the Stanford bunny at three resolutions", "[io][ply]") {
  // Declared counts (res4 comments out 2 of its 948 faces inside the body; those lines are read
  // past). OpenMesh's reader is no reference here: it stops at res4's comment line (59 faces),
  // and its PolyMesh copies vertices at the bunny's non-manifold spots (res3: 2495, not 1889).
  const struct {
    const char* name;
    std::size_t vertices, faces;
  } kFiles[] = {{"bun_zipper_res4.ply", 453, 946}, {"bun_zipper_res3.ply", 1889, 3851},
                {"bun_zipper_res2.ply", 8171, 16301}};
  for (const auto& f : kFiles) {
    const std::string path = data_path(std::string("meshes/stanford-bunny/") + f.name);
    REQUIRE(std::filesystem::exists(path));
    const Mesh m = read_ply(path);
    CHECK(m.positions.size() == f.vertices);
    CHECK(m.triangles.size() == f.faces);
    // The first vertex and the last face exactly as the text says (floats are floats).
    std::ifstream in(path);
    std::string line, last;
    while (std::getline(in, line) && line.rfind("end_header", 0) != 0) {}
    std::getline(in, line);
    double x, y, z;
    std::istringstream(line) >> x >> y >> z;
    CHECK(m.positions[0].x == double(float(x)));
    CHECK(m.positions[0].y == double(float(y)));
    CHECK(m.positions[0].z == double(float(z)));
    while (std::getline(in, line))
      if (!line.empty()) last = line;
    unsigned n, a, b, c;
    std::istringstream(last) >> n >> a >> b >> c;
    CHECK((m.triangles.back().x == a && m.triangles.back().y == b && m.triangles.back().z == c));
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k) REQUIRE(t[k] < m.positions.size());
    CHECK(m.normals.empty());  // confidence and intensity, no normals
  }
}

TEST_CASE("read_ply: binary files in both byte orders, extra elements and properties", "[io][ply]") {
  TempDir dir;
  for (bool big : {false, true}) {
    const std::string path = dir.file(big ? "be.ply" : "le.ply");
    write_bytes(path, binary_tetrahedron(big));
    const Mesh m = read_ply(path);
    REQUIRE(m.positions.size() == 4);
    CHECK(m.positions[3] == vec3(0, 0, 1));
    CHECK(m.positions[1] == vec3(1, 0, 0));
    REQUIRE(m.triangles.size() == 4);
    CHECK((m.triangles[3].x == 1 && m.triangles[3].y == 2 && m.triangles[3].z == 3));
    REQUIRE(m.normals.size() == 4);  // normalized from (1, 1, 2) for the last vertex
    CHECK(std::abs(m.normals[3].z - 2 / std::sqrt(6.0)) < 1e-7);
  }
  // Through read_mesh: a closed tetrahedron, nothing dropped.
  MeshReadInfo info;
  CHECK(read_mesh(dir.file("le.ply"), &info).triangles.size() == 4);
  CHECK(info.dropped_faces == 0);
}

TEST_CASE("read_ply: malformed files are IoErrors at their line", "[io][ply]") {
  TempDir dir;
  const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                           "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  auto error_of = [&](const std::string& text) {
    const std::string path = dir.file("bad.ply");
    write_bytes(path, text);
    try {
      read_ply(path);
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // Well formed: reads.
  write_bytes(dir.file("ok.ply"), head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  CHECK(read_ply(dir.file("ok.ply")).triangles.size() == 1);
  CHECK_THAT(error_of("PLY\n"), Catch::Contains("bad.ply:1:1: not a PLY file"));
  CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 99999999999\n"),
             Catch::Contains("bad.ply:3:1: element count 99999999999 is more than the file holds"));
  CHECK_THAT(error_of("ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
             Catch::Contains("bad.ply:3:1: a property before any element"));
  CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"),
             Catch::Contains("bad.ply:4:"));
  CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 0\n"), Catch::Contains("no end_header"));
  CHECK_THAT(error_of("ply\nelement vertex 0\nend_header\n"), Catch::Contains("bad.ply:3:1: no format line"));
  // Bytes that are not text in a header line: an error, not a crash (OpenMesh's reader crashed
  // on such a comment: tests/fuzz/regressions/mesh/).
  CHECK_THAT(error_of("ply\nformat ascii 1.0\ncomment \xff\xfe\nelemen\xff vertex 1\nend_header\n"),
             Catch::Contains("bad.ply:4:1: unexpected"));
  // The body: a line that is not numbers, a short file, a bad index, a huge list.
  CHECK_THAT(error_of(head + "0 0 0\n1 zero 0\n"), Catch::Contains("bad.ply:11:3: expected a number"));
  CHECK_THAT(error_of(head + "0 0 0\n1 0 0\n"), Catch::Contains("ends before its last element"));
  CHECK_THAT(error_of(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"), Catch::Contains("names vertex 7 of 3"));
  CHECK_THAT(error_of(head + "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n"), Catch::Contains("bad.ply:13:5: expected an integer"));
  CHECK_THAT(error_of(head + "0 0 0\n1 0 0\n0 1 0\n255 0 1 2\n"), Catch::Contains("a list longer than the rest"));
  CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n1\n"),
             Catch::Contains("needs properties x, y and z"));
  // Binary: cut short in the middle of a value.
  const std::string bin = binary_tetrahedron(false);
  CHECK_THAT(error_of(bin.substr(0, bin.size() - 3)), Catch::Contains("ends before its last element"));
}

TEST_CASE("read_ply: texture coordinates as u,v or s,t", "[io][ply]") {
  TempDir dir;
  for (const char* names : {"u v", "s t", "texture_u texture_v"}) {
    INFO(names);
    std::istringstream pair(names);
    std::string a, b;
    pair >> a >> b;
    const std::string path = dir.file("t.ply");
    write_bytes(path, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "property float " + a + "\nproperty float " + b + "\nelement face 1\n"
                      "property list uchar int vertex_indices\nend_header\n"
                      "0 0 0 0 0\n1 0 0 1 0\n0 1 0 0.25 1\n3 0 1 2\n");
    const Mesh m = read_ply(path);
    REQUIRE(m.has_uvs());
    CHECK(m.uvs[2] == vec2(0.25, 1));
  }
  // Only one of the pair: no coordinates.
  const std::string half = dir.file("half.ply");
  write_bytes(half, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                    "property float u\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
                    "0 0 0 0\n1 0 0 1\n0 1 0 0\n3 0 1 2\n");
  CHECK_FALSE(read_ply(half).has_uvs());
}
