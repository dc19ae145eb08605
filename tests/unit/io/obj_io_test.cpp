// Our OBJ reader: the shared data meshes, corner forms, normals and hard edges, and errors with
// their line.
#include "r3d/io/mesh_io.h"
#include "r3d/io/obj_io.h"

#include "r3d/core/error.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <set>

using namespace r3d;
using namespace r3d::test;

namespace {

std::string written(TempDir& dir, const std::string& text) {
  const std::string path = dir.file("m.obj");
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(TempDir& dir, const std::string& text) {
  try {
    read_obj(written(dir, text));
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("read_obj: the shared data's meshes have the counts their files declare", "[io][obj]") {
  struct Case {
    const char* file;
    std::size_t vertices, triangles;
  } cases[] = {{"meshes/cow/cow.obj", 2903, 5804},
               {"meshes/spot/spot_triangulated.obj", 2930, 5856},
               {"meshes/spot/spot_quadrangulated.obj", 2930, 2 * 2928},  // quads split in two
               {"meshes/suzanne/suzanne.obj", 507, 0},
               {"meshes/armadillo/armadillo_libigl_43k.obj", 43243, 86482}};
  for (const auto& c : cases) {
    INFO(c.file);
    const Mesh m = read_obj(data_path(c.file));
    // Spot's texture seams split vertices: joined again they are the file's.
    CHECK((m.has_uvs() ? welded(m) : m).vertex_count() == c.vertices);
    if (c.triangles) CHECK(m.triangle_count() == c.triangles);
  }
  // Suzanne names a normal at each corner (v//vn, the same number): kept, one per vertex.
  const Mesh s = read_obj(data_path("meshes/suzanne/suzanne.obj"));
  REQUIRE(s.has_normals());
  for (const auto& n : s.normals) CHECK(glm::length(n) == Approx(1.0));
  // Suzanne's 500 faces are quads and triangles: fans give 2 or 1 triangles each.
  CHECK(s.triangle_count() > 500);
  CHECK(s.triangle_count() < 1000);
}

TEST_CASE("read_obj: corner forms, negative numbers, comments and other statements", "[io][obj]") {
  TempDir dir;
  const Mesh m = read_obj(written(dir,
                                  "# a quad and a triangle\r\n"
                                  "mtllib x.mtl\no quad\ng g1\ns off\nusemtl red\n"
                                  "v 0 0 0\nv 1 0 0 1.0\nv 1 1 0 0.5 0.5 0.5\n\tv +0 1 0  # with a comment\n"
                                  "vt 0 0\nvt 1 0\nvt 1 1\n"
                                  "f 1/1 2/2 3/3 4\r\n"
                                  "v 2 0 0\n"
                                  "f -1 -4 -3\n"
                                  "l 1 2\n"));
  REQUIRE(m.vertex_count() == 5);
  CHECK(m.positions[3] == vec3(0, 1, 0));
  REQUIRE(m.triangle_count() == 3);
  CHECK(m.triangles[0] == uvec3(0, 1, 2));
  CHECK(m.triangles[1] == uvec3(0, 2, 3));
  CHECK(m.triangles[2] == uvec3(4, 1, 2));  // -1 is the last vertex so far, -4 the second
  CHECK_FALSE(m.has_normals());
}

TEST_CASE("read_obj: a vertex used with two normals becomes two vertices (a hard edge)", "[io][obj]") {
  TempDir dir;
  // A cube's corner shared by three faces with three different normals, and a fourth face with
  // one corner missing its normal (then no normals at all, and no split).
  const std::string cube =
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 0 1 1\n"
      "vn 0 0 -1\nvn 0 -1 0\nvn -1 0 0\n"
      "f 1//1 4//1 3//1 2//1\n"
      "f 1//2 2//2 6//2 5//2\n"
      "f 1//3 5//3 7//3 4//3\n";
  const Mesh m = read_obj(written(dir, cube));
  REQUIRE(m.has_normals());
  // Vertex 1 is in three faces with three normals: itself plus two copies; 2, 4 and 5 each in
  // two faces: one copy each.
  CHECK(m.vertex_count() == 7 + 2 + 3);
  CHECK(m.normals[0] == vec3(0, 0, -1));
  std::set<std::tuple<double, double, double>> at_origin;
  for (std::size_t i = 0; i < m.vertex_count(); ++i)
    if (m.positions[i] == vec3(0)) at_origin.insert({m.normals[i].x, m.normals[i].y, m.normals[i].z});
  CHECK(at_origin.size() == 3);
  // Each triangle's corners carry its face's normal.
  for (std::size_t t = 0; t < m.triangle_count(); ++t)
    for (int k = 0; k < 3; ++k) CHECK(glm::dot(m.normals[m.triangles[t][k]], m.face_normal(t)) == Approx(1.0));
  const Mesh mixed = read_obj(written(dir, cube + "f 2 3 6\n"));
  CHECK(mixed.vertex_count() == 7);
  CHECK_FALSE(mixed.has_normals());
}

TEST_CASE("read_obj: vt coordinates are kept, a vertex on a seam becomes two, map_Kd is found", "[io][obj]") {
  TempDir dir;
  // Two triangles sharing the edge 2-3, the second with other coordinates at vertex 3 (a seam).
  std::ofstream(dir.file("m.mtl")) << "newmtl other\nmap_Kd no.png\nnewmtl skin\nKd 1 1 1\nmap_Kd -s 1 1 1 tex/skin.png\n";
  const std::string path = written(dir,
                                   "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
                                   "vt 0 0\nvt 1 0\nvt 0 1\nvt 0.5 0.25 0\nvt 0.75\n"
                                   "usemtl skin\nf 1/1 2/2 3/3\nf 2/2 4/4 3/5\n");
  std::string texture;
  const Mesh m = read_obj(path, &texture);
  CHECK(texture == dir.file("tex/skin.png"));
  REQUIRE(m.has_uvs());
  REQUIRE(m.vertex_count() == 5);  // vertex 3 with (0, 1) and with (0.75, 0)
  CHECK(m.uvs[0] == vec2(0, 0));
  CHECK(m.uvs[3] == vec2(0.5, 0.25));
  CHECK(m.triangles[1] == uvec3(1, 3, 4));
  CHECK(m.positions[4] == m.positions[2]);
  CHECK(m.uvs[4] == vec2(0.75, 0));  // v defaults to 0
  // Smooth normals join the seam: both copies of vertex 3 get the one normal.
  const Mesh smooth = with_vertex_normals(m, 30.0);
  REQUIRE(smooth.has_uvs());
  for (std::size_t i = 0; i < smooth.vertex_count(); ++i) CHECK(smooth.normals[i] == vec3(0, 0, 1));
  // No mtllib, or a corner without vt: no texture, no coordinates.
  std::string none = "x";
  const Mesh plain = read_obj(written(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2 3\n"), &none);
  CHECK(none.empty());
  CHECK_FALSE(plain.has_uvs());
  CHECK(error_of(dir, "v 0 0 0\nvt 0 x\n") == dir.file("m.obj") + ":2:6: 'vt' takes numbers, not 'x'");
}

TEST_CASE("read_obj errors name the file and line, and read_mesh checks the rest", "[io][obj]") {
  TempDir dir;
  const std::string p = dir.file("m.obj");
  CHECK(error_of(dir, "v 0 0\n") == p + ":1:6: 'v' needs 3 numbers");
  CHECK(error_of(dir, "v 0 0 0\nv 1 x 0\n") == p + ":2:5: 'v' needs 3 numbers, not 'x'");
  CHECK(error_of(dir, "vn 0 0 1e999x\n") == p + ":1:8: 'vn' needs 3 numbers, not '1e999x'");
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n") == p + ":4:7: face corner '4' names no existing vertex");
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n") == p + ":4:7: face corner '-4' names no existing vertex");
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n") == p + ":4:3: face corner '0' names no existing vertex");
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/1 2 3\n") ==
        p + ":4:3: face corner '1/1' names no existing texture coordinate");
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//2 2 3\n") ==
        p + ":5:3: face corner '1//2' names no existing normal");
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n") == p + ":4:3: face corner '1/' is incomplete");
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nf 1 2\n") == p + ":3:1: a face needs at least three corners");
  // A normal named before it is defined does not exist yet (OBJ numbers what came before).
  CHECK(error_of(dir, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//1 2//1 3//1\nvn 0 0 1\n") ==
        p + ":4:3: face corner '1//1' names no existing normal");
  // Through read_mesh: no faces, or a vertex that is not finite.
  CHECK_THROWS_AS(read_mesh(written(dir, "v 0 0 0\n")), GeometryError);
  CHECK_THROWS_AS(read_mesh(written(dir, "v 0 0 inf\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")), GeometryError);
}

TEST_CASE("read_obj: a file of many chunks reads as one, errors keep their line", "[io][obj]") {
  // Over 3 MiB, so that it is read in several pieces: faces count back (negative numbers)
  // across the pieces' borders, and an error far down names its own line.
  std::string text = "# many triangles\n";
  const int quads = 40000;
  for (int i = 0; i < quads; ++i) {
    text += "v " + std::to_string(i) + " 0 0\nv " + std::to_string(i) + " 1 0\n";
    text += "v " + std::to_string(i) + " 1 1\nv " + std::to_string(i) + " 0 1\n";
    text += "vn 1 0 0\nf -4//-1 -3//-1 -2//-1 -1//-1\n";
  }
  REQUIRE(text.size() > (std::size_t(3) << 20));
  TempDir dir;
  const Mesh m = read_obj(written(dir, text));
  REQUIRE(m.triangles.size() == std::size_t(2 * quads));
  REQUIRE(m.positions.size() == std::size_t(4 * quads));
  REQUIRE(m.has_normals());
  for (int i : {0, quads / 2, quads - 1}) {
    const uvec3 t = m.triangles[std::size_t(2 * i + 1)];  // the quad's second fan triangle
    CHECK(t == uvec3(4 * i, 4 * i + 2, 4 * i + 3));
    CHECK(m.positions[t.y] == vec3(i, 1, 1));
  }
  const long lines = 1 + 6L * quads;
  CHECK(error_of(dir, text + "f 1 2 x\n") ==
        dir.file("m.obj") + ":" + std::to_string(lines + 1) + ":7: face corner 'x' names no existing vertex");
  // The first error in the file wins, wherever the later pieces fail.
  std::string two = text;
  const std::size_t at = two.find("vn 1 0 0\n", 1000);
  two.insert(at, "v 1 2\n");
  const auto line = 1 + std::count(two.begin(), two.begin() + long(at), '\n');
  CHECK(error_of(dir, two + "f 1 2 x\n") == dir.file("m.obj") + ":" + std::to_string(line) + ":6: 'v' needs 3 numbers");
}
