// The OBJ reader's chunks (1 MiB pieces cut at line ends, read in parallel straight into the
// mesh's arrays): files whose pieces' borders fall inside lines, lines longer than a piece, CRLF
// and a missing last newline, faces naming vertices of later pieces, and vertices split for
// their normals across pieces, all read as one sequential read would.
#include "r3d/io/obj_io.h"

#include "r3d/core/error.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace r3d;
using namespace r3d::test;

namespace {

constexpr std::size_t kPiece = std::size_t(1) << 20;  // obj_io.cpp's kChunkBytes

std::string written(TempDir& dir, const std::string& text, const std::string& name = "m.obj") {
  const std::string path = dir.file(name);
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string error_of(const std::string& path) {
  try {
    read_obj(path);
  } catch (const IoError& e) {
    return e.what();
  }
  return "";
}

// Comment lines of 97 bytes, over a piece in all: a piece's border falls inside one of them.
std::string padding() {
  std::string s;
  while (s.size() < kPiece + 1000) s += "# " + std::string(94, 'x') + "\n";
  return s;
}

long lines_in(const std::string& s) { return long(std::count(s.begin(), s.end(), '\n')); }

std::string crlf(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '\n' ? std::string("\r\n") : std::string(1, c);
  return out;
}

}  // namespace

TEST_CASE("read_obj chunks: borders inside lines, a face longer than a piece, CRLF, no last newline", "[io][obj]") {
  // A ring of n vertices with a normal each, one polygon of all of them (a 1.9 MB line) and
  // triangles after it; the pieces' borders fall wherever the text puts them.
  const int n = 150000;
  std::string text;
  for (int i = 0; i < n; ++i) text += "v " + std::to_string(i) + " " + std::to_string(i % 7) + " 0.5\n";
  for (int i = 0; i < n; ++i) text += "vn 0 0 " + std::to_string(1 + i % 3) + "\n";
  text += "f";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i) + "//" + std::to_string(i);
  text += "\n";
  REQUIRE(text.size() > 3 * kPiece);
  for (int i = 0; i + 2 < n; i += 1000) text += "f -" + std::to_string(n - i) + "//" + std::to_string(i + 1) + " " +
                                                std::to_string(i + 2) + "//" + std::to_string(i + 2) + " " +
                                                std::to_string(i + 3) + "//" + std::to_string(i + 3) + "\n";
  TempDir dir;
  const Mesh m = read_obj(written(dir, text));
  const std::size_t fan = std::size_t(n - 2), extra = std::size_t((n - 3) / 1000 + 1);
  REQUIRE(m.positions.size() == std::size_t(n));
  REQUIRE(m.triangles.size() == fan + extra);
  REQUIRE(m.has_normals());
  for (std::size_t j : {std::size_t(0), fan / 2, fan - 1}) CHECK(m.triangles[j] == uvec3(0, j + 1, j + 2));
  CHECK(m.triangles[fan + 3] == uvec3(3000, 3001, 3002));
  CHECK(m.positions[123456] == vec3(123456, 123456 % 7, 0.5));
  CHECK(m.normals[123456] == vec3(0, 0, 1));  // unit length
  // The same file with CRLF line ends, and without its last newline, reads the same.
  for (const std::string& other : {crlf(text), text.substr(0, text.size() - 1)}) {
    const Mesh o = read_obj(written(dir, other));
    CHECK(o.positions == m.positions);
    CHECK(o.normals == m.normals);
    CHECK(o.triangles == m.triangles);
  }
  // A comment line longer than a piece is read past like any other.
  const Mesh commented = read_obj(written(dir, "# " + std::string(3 * kPiece, 'c') + "\n" + text));
  CHECK(commented.triangles == m.triangles);
}

TEST_CASE("read_obj chunks: a face naming a vertex only a later piece defines is an error at its line", "[io][obj]") {
  TempDir dir;
  const std::string head = "v 0 0 0\nv 1 0 0\nv 0 1 0\n" + padding();
  const std::string later = padding() + "v 1 1 0\nf 1 2 4\n";
  const long face_line = lines_in(head) + 1;
  CHECK(error_of(written(dir, head + "f 1 2 4\n" + later)) ==
        dir.file("m.obj") + ":" + std::to_string(face_line) + ":7: face corner '4' names no existing vertex");
  CHECK(error_of(written(dir, head + "f -1 -2 -4\n" + later)) ==
        dir.file("m.obj") + ":" + std::to_string(face_line) + ":9: face corner '-4' names no existing vertex");
  // Named after the later piece defines it, it is there (counting back across the pieces too).
  const Mesh m = read_obj(written(dir, head + "f 1 2 3\n" + later + "f -1 -2 -3\n"));
  CHECK(m.triangles == std::vector<uvec3>{{0, 1, 2}, {0, 1, 3}, {3, 2, 1}});
}

TEST_CASE("read_obj chunks: vertices split for their normals across pieces, in the order of their corners", "[io][obj]") {
  TempDir dir;
  const std::string pad = padding();
  // Vertex 1 first used (in the second piece) with normal 1, then with 2; vertex 4 first used
  // with 2, then with 3; vertex 2 always with 1.
  const std::string text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 1 0 0\nvn 0 1 0\nvn 0 0 1\n" + pad +
                           "f 1//1 2//1 3//1\n" + pad + "f 1//2 3//2 4//2\n" + pad + "f 4//3 1//2 2//1\n";
  const Mesh m = read_obj(written(dir, text));
  REQUIRE(m.has_normals());
  CHECK(m.triangles == std::vector<uvec3>{{0, 1, 2}, {4, 5, 3}, {6, 4, 1}});
  REQUIRE(m.positions.size() == 7);
  CHECK(m.positions[4] == vec3(0, 0, 0));
  CHECK(m.positions[5] == vec3(0, 1, 0));
  CHECK(m.positions[6] == vec3(1, 1, 0));
  const vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  CHECK(m.normals == std::vector<vec3>{x, x, x, y, y, y, z});
}

TEST_CASE("read_obj chunks: the material library and usemtl in different pieces", "[io][obj]") {
  TempDir dir;
  std::ofstream(dir.file("a.mtl")) << "newmtl skin\nmap_Kd a.png\n";
  std::ofstream(dir.file("b.mtl")) << "newmtl skin\nmap_Kd b.png\n";
  const std::string body = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n";
  std::string texture;
  // mtllib in the first piece, usemtl in a later one; a library named after it is not looked in.
  read_obj(written(dir, "mtllib a.mtl\n" + padding() + "usemtl skin\nmtllib b.mtl\n" + body), &texture);
  CHECK(texture == dir.file("a.png"));
  // A library named only after the first usemtl: not found.
  read_obj(written(dir, "usemtl skin\n" + padding() + "mtllib a.mtl\n" + body), &texture);
  CHECK(texture.empty());
  // The first one named is looked in first, from whichever piece.
  read_obj(written(dir, "mtllib b.mtl\n" + padding() + "mtllib a.mtl\nusemtl skin\n" + body), &texture);
  CHECK(texture == dir.file("b.png"));
}
