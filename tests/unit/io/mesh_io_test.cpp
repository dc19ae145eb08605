// Mesh files (STL through OpenMesh; OFF, PLY and OBJ by our own readers): the shared data meshes, round trips and errors.
#include "r3d/io/mesh_io.h"

#include "r3d/core/error.h"
#include "r3d/load/scene_file.h"
#include "test_meshes.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace r3d;
using namespace r3d::test;
namespace fs = std::filesystem;

namespace {

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

}  // namespace

TEST_CASE("read_mesh: spot (OBJ) has 2930 vertices and 5856 triangles", "[io][mesh]") {
  const std::string path = data_path("meshes/spot/spot_triangulated.obj");
  REQUIRE(fs::exists(path));
  MeshReadInfo info;
  const Mesh read = read_mesh(path, &info);
  // Its texture coordinates split the vertices along the seams (3225 corners with their own
  // (v, vt)); welded back, the surface is the file's 2930 vertices.
  CHECK(read.has_uvs());
  CHECK(read.vertex_count() == 3225);
  const Mesh m = without_uvs(read);
  CHECK(m.vertex_count() == 2930);
  CHECK(m.triangle_count() == 5856);
  CHECK(info.dropped_faces == 0);
  // A closed genus-0 surface: V - E + F = 2 with E = 3F/2.
  CHECK(analyze_topology(m).closed);
  CHECK(long(m.vertex_count()) - long(m.triangle_count()) * 3 / 2 + long(m.triangle_count()) == 2);
  for (const auto& t : read.triangles)
    for (int k = 0; k < 3; ++k) REQUIRE(t[k] < read.vertex_count());
}

TEST_CASE("read_mesh: the Stanford bunny (OFF) has its declared counts", "[io][mesh]") {
  const std::string path = data_path("meshes/stanford-bunny/bunny_libigl_3485v.off");
  REQUIRE(fs::exists(path));
  const Mesh m = read_mesh(path);
  CHECK(m.vertex_count() == 3485);
  CHECK(m.triangle_count() == 6966);
  CHECK_FALSE(m.has_normals());
  // The first vertex of the file.
  CHECK(m.positions[0].x == Approx(-0.0260146));
  CHECK(m.positions[0].y == Approx(0.112578));
  CHECK(m.positions[0].z == Approx(0.0363871));
}

TEST_CASE("read_mesh triangulates polygons as fans and keeps file normals", "[io][mesh]") {
  TempDir dir;
  // One pentagon and one quad sharing an edge, with per-vertex normals.
  write_text(dir.file("poly.obj"),
             "v 0 0 0\nv 2 0 0\nv 3 1 0\nv 1 2 0\nv -1 1 0\nv 1 -2 0\n"
             "vn 0 0 2\nvn 0 0 2\nvn 0 0 2\nvn 0 0 2\nvn 0 0 2\nvn 0 0 2\n"
             "f 1//1 2//2 3//3 4//4 5//5\nf 1//1 6//6 2//2\n");
  const Mesh m = read_mesh(dir.file("poly.obj"));
  CHECK(m.vertex_count() == 6);
  CHECK(m.triangle_count() == 3 + 1);
  REQUIRE(m.has_normals());
  for (const auto& n : m.normals) CHECK(n == vec3(0, 0, 1));  // normalised
  // All triangles keep the polygon's orientation (+z).
  for (std::size_t t = 0; t < m.triangle_count(); ++t) CHECK(m.face_normal(t).z == Approx(1.0));
}

TEST_CASE("write_mesh and read_mesh round-trip every format", "[io][mesh]") {
  TempDir dir;
  const Mesh cube = make_cube(1.5, {1, 2, 3});
  for (const char* ext : {"obj", "off", "ply", "stl"}) {
    INFO(ext);
    const std::string path = dir.file(std::string("cube.") + ext);
    write_mesh(cube, path);
    const Mesh back = read_mesh(path);
    CHECK(back.triangle_count() == 12);
    CHECK(back.vertex_count() == 8);  // STL's triangle soup is welded again
    CHECK(back.bounds().min == cube.bounds().min);
    CHECK(back.bounds().max == cube.bounds().max);
    CHECK(analyze_topology(back).closed);
  }
  CHECK(dir.entries() == 4);
}

TEST_CASE("read_mesh errors: missing and malformed files are IoError, no faces GeometryError",
          "[io][mesh]") {
  TempDir dir;
  CHECK_THROWS_AS(read_mesh(dir.file("missing.obj")), IoError);
  CHECK_THROWS_AS(read_mesh(dir.path().string()), IoError);  // a folder
  write_text(dir.file("mesh.xyz"), "1 2 3\n");
  CHECK_THROWS_AS(read_mesh(dir.file("mesh.xyz")), IoError);  // unknown format
  write_text(dir.file("garbage.off"), "this is not an OFF file\n\x01\x02\x03");
  CHECK_THROWS_AS(read_mesh(dir.file("garbage.off")), IoError);
  write_text(dir.file("garbage.ply"), "not a ply\n");
  CHECK_THROWS_AS(read_mesh(dir.file("garbage.ply")), IoError);
  write_text(dir.file("empty.off"), "OFF\n0 0 0\n");
  CHECK_THROWS_AS(read_mesh(dir.file("empty.off")), GeometryError);
  write_text(dir.file("points.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  CHECK_THROWS_AS(read_mesh(dir.file("points.off")), GeometryError);
  // Counts that claim one line more than the file has are an error at the counts (the reader once
  // read past its list of lines when the counts had a line of their own: found by fuzz_mesh).
  write_text(dir.file("short.off"), "OFF\n3 0 0\n0 0 0\n1 0 0\n");
  CHECK_THROWS_WITH(read_mesh(dir.file("short.off")), Catch::Contains("short.off:2:1: bad vertex or face counts"));
  write_text(dir.file("short2.off"), "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n");
  CHECK_THROWS_WITH(read_mesh(dir.file("short2.off")), Catch::Contains("short2.off:1:5: bad vertex or face counts"));
}

TEST_CASE("read_mesh reports faces it had to drop", "[io][mesh]") {
  TempDir dir;
  // A quad, a third face on its diagonal (OpenMesh's reader keeps it by duplicating
  // vertices) and a face with a repeated vertex, which cannot be used.
  write_text(dir.file("fin.off"),
             "OFF\n5 4 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n3 0 1 2\n3 0 2 3\n3 0 2 4\n3 1 4 4\n");
  MeshReadInfo info;
  const Mesh m = read_mesh(dir.file("fin.off"), &info);
  CHECK(m.triangle_count() == 3);
  CHECK(info.dropped_faces == 1);
  Diagnostics diagnostics;
  const LoadResult lr = load_scene_file(dir.file("fin.off"), {}, diagnostics);
  REQUIRE(lr.scene.objects.size() == 1);
  CHECK(lr.scene.objects[0].name == "fin");
  REQUIRE(diagnostics.count() == 1);
  CHECK(diagnostics.all()[0].message.find("dropped") != std::string::npos);
}

TEST_CASE("write_mesh failures leave nothing behind", "[io][mesh]") {
  TempDir dir;
  CHECK_THROWS_AS(write_mesh(make_cube(), dir.file("cube.xyz")), IoError);
  CHECK_THROWS_AS(write_mesh(make_cube(), dir.file("none/cube.obj")), IoError);
  CHECK(dir.entries() == 0);
  CHECK(is_mesh_path("a.STL"));
  CHECK_FALSE(is_mesh_path("a.png"));
}

TEST_CASE("load_scene_file makes a one-object scene of a mesh file", "[io][mesh]") {
  Diagnostics diagnostics;
  const LoadResult lr = load_scene_file(data_path("meshes/stanford-bunny/bunny_libigl_3485v.off"), {}, diagnostics);
  REQUIRE(lr.scene.objects.size() == 1);
  CHECK(lr.scene.objects[0].mesh->triangle_count() == 6966);
  CHECK(lr.scene.objects[0].loc.file.find("bunny_libigl_3485v.off") != std::string::npos);
  CHECK(diagnostics.count() == 0);
  CHECK_THROWS_AS(load_scene_file("/nonexistent/scene.scad", {}, diagnostics), IoError);
  CHECK_THROWS_AS(load_scene_file("/nonexistent/model.stl", {}, diagnostics), IoError);
}
