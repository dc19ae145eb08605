// Elevation grids: the volcano in three formats is one matrix; 16-bit PNG; NODATA; errors.
#include "test_util.h"

#include "r3d/core/error.h"
#include "r3d/io/dem_io.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>

using namespace r3d;
using r3d::test::TempDir;

namespace {

const std::string kDem = std::string(R3D_TEST_DATA_DIR) + "/terrain/";

std::string error_reading(const std::string& text, const std::string& name) {
  TempDir dir;
  std::ofstream(dir.file(name)) << text;
  try {
    read_height_grid(dir.file(name));
  } catch (const Error& e) {
    return name + ":" + std::to_string(e.loc().line) + ":" + std::to_string(e.loc().column) + ": " + e.message();
  }
  return "no error";
}

}  // namespace

TEST_CASE("DEM: the volcano as .asc, .csv and .png is the same 87 x 61 matrix", "[io][terrain]") {
  const HeightGrid asc = read_height_grid(kDem + "volcano.asc");
  const HeightGrid csv = read_height_grid(kDem + "volcano.csv");
  const HeightGrid png = read_height_grid(kDem + "volcano.png");
  for (const HeightGrid* g : {&asc, &csv, &png}) {
    CHECK(g->rows == 87);
    CHECK(g->columns == 61);
    REQUIRE(g->z.size() == 87 * 61);
    CHECK(*std::min_element(g->z.begin(), g->z.end()) == 94);
    CHECK(*std::max_element(g->z.begin(), g->z.end()) == 195);
  }
  CHECK(asc.cellsize == 10);
  CHECK(csv.cellsize == 1);
  CHECK(asc.z == csv.z);
  CHECK(png.z == csv.z);
  // R's volcano[1, 1..3] = 100 100 101 (the first line of the CSV).
  CHECK(csv.at(0, 0) == 100);
  CHECK(csv.at(0, 2) == 101);
}

TEST_CASE("DEM: Jacksboro 16-bit PNG equals its ESRI grid", "[io][terrain]") {
  const HeightGrid asc = read_height_grid(kDem + "jacksboro_fault_dem.asc");
  const HeightGrid png = read_height_grid(kDem + "jacksboro_fault_dem.png");
  CHECK(png.columns == 403);
  CHECK(png.rows == 344);
  CHECK(asc.columns == 403);
  CHECK(asc.rows == 344);
  CHECK(*std::min_element(png.z.begin(), png.z.end()) == 236);
  CHECK(*std::max_element(png.z.begin(), png.z.end()) == 1076);  // above 255: all 16 bits kept
  CHECK(png.z == asc.z);
  CHECK(asc.cellsize == Approx(0.000833333));
}

TEST_CASE("DEM: NODATA and empty cells are NaN", "[io][terrain]") {
  TempDir dir;
  std::ofstream(dir.file("a.asc")) << "NCOLS 3\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 2.5\nNODATA_value -9999\n"
                                      "1 2 3\n4 -9999 6\n";
  const HeightGrid a = read_height_grid(dir.file("a.asc"));
  CHECK(a.columns == 3);
  CHECK(a.rows == 2);
  CHECK(a.cellsize == 2.5);
  CHECK(a.valid(1, 0));
  CHECK_FALSE(a.valid(1, 1));
  CHECK(a.at(1, 2) == 6);
  std::ofstream(dir.file("b.csv")) << "1,2,3\n4,,NA\r\n";
  const HeightGrid b = read_height_grid(dir.file("b.csv"));
  CHECK(b.rows == 2);
  CHECK_FALSE(b.valid(1, 1));
  CHECK_FALSE(b.valid(1, 2));
  std::ofstream(dir.file("c.csv")) << "1 2\n3 4\n";  // whitespace-separated
  CHECK(read_height_grid(dir.file("c.csv")).at(1, 1) == 4);
}

TEST_CASE("DEM: files that cannot be read give file:line:col", "[io][terrain]") {
  CHECK(error_reading("ncols 2\nnrows 2\ncellsize 1\n1 2\n3 x\n", "a.asc") == "a.asc:5:3: 'x' is not a number");
  CHECK(error_reading("ncols 2\nnrows 2\n1 2\n3\n", "b.asc") == "b.asc:5:1: the file ends after 3 of the 4 values (ncols x nrows)");
  CHECK(error_reading("ncols 2\nnrows 2\n1 2\n3 4 5\n", "c.asc") == "c.asc:4:5: more values than ncols x nrows (4)");
  CHECK(error_reading("ncols 2\ncolour 2\n", "d.asc") == "d.asc:2:1: unknown ESRI grid header key 'colour'");
  CHECK(error_reading("ncols 2.5\n", "e.asc") == "e.asc:1:7: ncols must be a whole number from 1 to 100000");
  CHECK(error_reading("1\n2\n", "f.asc") == "f.asc:1:1: an ESRI ASCII grid needs ncols and nrows in its header");
  CHECK(error_reading("1,2,3\n4,5\n", "g.csv") == "g.csv:2:1: this row has 2 values, the first row 3");
  CHECK(error_reading("1,2\n3, four\n", "h.csv") == "h.csv:2:4: 'four' is not a number");
  // Bytes that are not printable ASCII are quoted as \xNN, long words cut at 12 characters.
  CHECK(error_reading("1,2\n3,\x97\xff\n", "j.csv") == "j.csv:2:3: '\\x97\\xff' is not a number");
  CHECK(error_reading("1 2\n3 " + std::string(50, 'z') + "\n", "k.csv") ==
        "k.csv:2:3: '" + std::string(12, 'z') + "...' is not a number");
  CHECK(error_reading("1,2,3\n", "i.csv") == "i.csv:1:1: an elevation grid needs at least 2 rows and 2 columns (this one has 1 x 3)");
  CHECK_THROWS_AS(read_height_grid(kDem + "none.asc"), IoError);
  CHECK_THROWS_AS(read_height_grid(kDem + "volcano.dem"), IoError);
}

namespace {

void put16(std::string& s, unsigned v) { s += char(v & 255), s += char(v >> 8); }
void put32(std::string& s, unsigned v) { put16(s, v & 0xffff), put16(s, v >> 16); }

// A .npy file: the header dict padded to 64 bytes, then the raw values.
std::string npy(const std::string& descr, bool fortran, const std::string& shape, const std::string& data) {
  std::string dict = "{'descr': '" + descr + "', 'fortran_order': " + (fortran ? "True" : "False") + ", 'shape': " + shape + ", }";
  while ((10 + dict.size() + 1) % 64) dict += ' ';
  dict += '\n';
  std::string s = "\x93NUMPY\x01";
  s += '\0';
  put16(s, unsigned(dict.size()));
  return s + dict + data;
}

// A ZIP archive of stored (uncompressed) members, as np.savez writes without compression.
std::string zip_stored(const std::vector<std::pair<std::string, std::string>>& members) {
  std::string out, central;
  for (const auto& [name, data] : members) {
    const unsigned offset = unsigned(out.size());
    put32(out, 0x04034b50), put16(out, 20), put16(out, 0), put16(out, 0), put32(out, 0), put32(out, 0);
    put32(out, unsigned(data.size())), put32(out, unsigned(data.size())), put16(out, unsigned(name.size())), put16(out, 0);
    out += name + data;
    put32(central, 0x02014b50), put16(central, 20), put16(central, 20), put16(central, 0), put16(central, 0);
    put32(central, 0), put32(central, 0), put32(central, unsigned(data.size())), put32(central, unsigned(data.size()));
    put16(central, unsigned(name.size())), put16(central, 0), put16(central, 0), put16(central, 0), put16(central, 0);
    put32(central, 0), put32(central, offset);
    central += name;
  }
  const unsigned at = unsigned(out.size());
  out += central;
  put32(out, 0x06054b50), put16(out, 0), put16(out, 0), put16(out, unsigned(members.size()));
  put16(out, unsigned(members.size())), put32(out, unsigned(central.size())), put32(out, at), put16(out, 0);
  return out;
}

}  // namespace

TEST_CASE("DEM: NumPy .npz (deflated) and .npy arrays", "[io][terrain]") {
  // matplotlib's archive: 'elevation' int16 344 x 403 among scalar members; the same as its grid.
  const HeightGrid npz = read_height_grid(kDem + "jacksboro_fault_dem.npz");
  const HeightGrid asc = read_height_grid(kDem + "jacksboro_fault_dem.asc");
  CHECK(npz.rows == 344);
  CHECK(npz.columns == 403);
  CHECK(npz.z == asc.z);

  TempDir dir;
  // Big-endian float64 in Fortran order: [[1, 2, 3], [4, NaN, 6]] stored column by column.
  std::string data;
  for (double v : {1.0, 4.0, 2.0, std::nan(""), 3.0, 6.0}) {
    unsigned char b[8];
    std::memcpy(b, &v, 8);
    for (int k = 7; k >= 0; --k) data += char(b[k]);
  }
  std::ofstream(dir.file("a.npy"), std::ios::binary) << npy(">f8", true, "(2, 3)", data);
  const HeightGrid a = read_height_grid(dir.file("a.npy"));
  CHECK(a.rows == 2);
  CHECK(a.columns == 3);
  CHECK(a.at(0, 2) == 3);
  CHECK(a.at(1, 0) == 4);
  CHECK_FALSE(a.valid(1, 1));
  // A stored archive with one 2-D int8 array and a scalar: the 2-D one is taken (-1 sign-extended).
  std::string bytes = {char(0xff), 2, 3, 4};
  std::ofstream(dir.file("b.npz"), std::ios::binary)
      << zip_stored({{"dx.npy", npy("<f8", false, "()", std::string(8, '\0'))}, {"h.npy", npy("|i1", false, "(2, 2)", bytes)}});
  const HeightGrid b = read_height_grid(dir.file("b.npz"));
  CHECK(b.z == std::vector<double>{-1, 2, 3, 4});
  // Two 2-D arrays and no 'elevation': which one is meant is unclear.
  std::ofstream(dir.file("c.npz"), std::ios::binary)
      << zip_stored({{"p.npy", npy("|u1", false, "(2, 2)", "abcd")}, {"q.npy", npy("|u1", false, "(2, 2)", "abcd")}});
  CHECK_THROWS_WITH(read_height_grid(dir.file("c.npz")), Catch::Contains("2 2-D arrays and none named 'elevation'"));
  std::ofstream(dir.file("d.npy"), std::ios::binary) << npy("<c16", false, "(2, 2)", std::string(64, '\0'));
  CHECK_THROWS_WITH(read_height_grid(dir.file("d.npy")), Catch::Contains("dtype '<c16' is not supported"));
  std::ofstream(dir.file("e.npz"), std::ios::binary) << "not a zip";
  CHECK_THROWS_WITH(read_height_grid(dir.file("e.npz")), Catch::Contains("no ZIP central directory"));
}
