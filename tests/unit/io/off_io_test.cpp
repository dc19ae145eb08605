// The OFF reader's quick lines (short decimals, plain indices) and the lines it leaves to the
// string stream (exponents, '+', colours after the numbers) read alike, and errors keep their
// line and column after quick lines.
#include "r3d/io/off_io.h"

#include "r3d/core/error.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <fstream>

using namespace r3d;
using namespace r3d::test;

namespace {

std::string written(TempDir& dir, const std::string& text) {
  const std::string path = dir.file("m.off");
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

}  // namespace

TEST_CASE("read_off: quick lines and stream lines give the same numbers", "[io][off]") {
  TempDir dir;
  const Mesh m = read_off(written(dir,
                                  "OFF\r\n# counts\r\n5 2 0\r\n"
                                  "0.1 -0.25 1\r\n"
                                  "1e-1 +0.5 0.30000000000000004\r\n"          // the stream's
                                  "0.10000000000000001 2 3 255 0 0\r\n"        // colour after
                                  "-0 0.000001 12345678.5\n"
                                  "\t7   8\t9  # comment\n"
                                  "3 0 1 2\n"
                                  "4 1 2 3 4 0.5 0.5 0.5\n"));
  REQUIRE(m.positions.size() == 5);
  CHECK(m.positions[0] == vec3(0.1, -0.25, 1));
  CHECK(m.positions[1] == vec3(0.1, 0.5, 0.30000000000000004));
  CHECK(m.positions[2].x == 0.1);
  CHECK(std::signbit(m.positions[3].x));
  CHECK(m.positions[3] == vec3(0, 0.000001, 12345678.5));
  CHECK(m.positions[4] == vec3(7, 8, 9));
  CHECK(m.triangles == std::vector<uvec3>{{0, 1, 2}, {1, 2, 3}, {1, 3, 4}});
}

TEST_CASE("read_off: errors after quick lines name their line and word", "[io][off]") {
  TempDir dir;
  auto error_of = [&](const std::string& text) {
    try {
      read_off(written(dir, text));
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string p = dir.file("m.off");
  const std::string head = "OFF\n3 1 0\n0 0 0\n1 0 0\n";
  CHECK(error_of(head + "0 1 x\n3 0 1 2\n") == p + ":5:1: a vertex needs three numbers");
  CHECK(error_of(head + "0 1 0\n3 0 1 3\n") == p + ":6:7: bad vertex index in a face");
  CHECK(error_of(head + "0 1 0\n3 0 -1 2\n") == p + ":6:5: bad vertex index in a face");
  CHECK(error_of(head + "0 1 0\nx 0 1 2\n") == p + ":6:1: a face needs its vertex count");
}
