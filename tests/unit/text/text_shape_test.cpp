// Text outlines against numbers measured from OpenSCAD 2021.01's SVG export of the same
// text() calls (6 significant digits; its Clipper pass moves vertices by up to 2e-5).
#include "r3d/text/text_shape.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace r3d;
using namespace r3d::text;

namespace {

// make_text, with the messages of what it warned about.
struct Made : TextShape {
  std::vector<std::string> warnings;
};

Made made(const TextOptions& o) {
  Diagnostics diagnostics;
  Made m{make_text(o, diagnostics), {}};
  for (const Diagnostic& d : diagnostics.all()) m.warnings.push_back(d.message);
  return m;
}

struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
};

Box box_of(const TextShape& t) {
  Box b;
  for (const auto& g : t.glyphs)
    for (const auto& o : g.outlines)
      for (const auto& p : o) {
        b.x0 = std::min(b.x0, p.x), b.y0 = std::min(b.y0, p.y);
        b.x1 = std::max(b.x1, p.x), b.y1 = std::max(b.y1, p.y);
      }
  return b;
}

// Glyphs here do not overlap and each has consistently oriented contours.
double area_of(const TextShape& t) {
  double a = 0;
  for (const auto& g : t.glyphs) {
    double s = 0;
    for (const auto& o : g.outlines) s += signed_area(o);
    a += std::fabs(s);
  }
  return a;
}

std::size_t vertices_of(const TextShape& t) {
  std::size_t n = 0;
  for (const auto& g : t.glyphs)
    for (const auto& o : g.outlines) n += o.size();
  return n;
}

TextOptions opts(const std::string& text, int segments = 4) {
  TextOptions o;
  o.text = text;
  o.curve_segments = segments;
  return o;
}

void check_box(const TextShape& t, double x0, double y0, double x1, double y1) {
  const Box b = box_of(t);
  CHECK(b.x0 == Approx(x0).margin(1e-4));
  CHECK(b.y0 == Approx(y0).margin(1e-4));
  CHECK(b.x1 == Approx(x1).margin(1e-4));
  CHECK(b.y1 == Approx(y1).margin(1e-4));
}

}  // namespace

TEST_CASE("text: default font, size 10, one shape per visible glyph", "[text]") {
  auto t = made(opts("H"));
  CHECK(t.font.family == "Liberation Sans");
  CHECK(t.font.style == "Regular");
  CHECK(t.warnings.empty());
  REQUIRE(t.glyphs.size() == 1);
  REQUIRE(t.glyphs[0].outlines.size() == 1);
  CHECK(t.glyphs[0].outlines[0].size() == 12);
  check_box(t, 1.1393, 0, 8.89699, 9.55479);  // OpenSCAD's
  CHECK(made(opts("a b c")).glyphs.size() == 3);  // spaces make no shape
  CHECK(made(opts("")).glyphs.empty());
}

TEST_CASE("text: areas and advances match OpenSCAD", "[text]") {
  auto o = opts("OpenSCAD", 9);  // $fn = 64
  CHECK(area_of(made(o)) == Approx(220.315639).epsilon(1e-5));
  check_box(made(o), 0.65779, -2.88199, 70.4331, 9.69719);
  o = opts("Hello, World!", 3);
  o.size = 7;
  CHECK(area_of(made(o)) == Approx(111.542503).epsilon(1e-5));
  check_box(made(o), 0.7975, -1.24368, 53.3509, 7.04437);
  o = opts("Hello");
  o.spacing = 1.5;
  check_box(made(o), 1.1393, -0.13559, 42.1882, 10.0634);
}

TEST_CASE("text: area scales with the square of size", "[text]") {
  auto o = opts("Sg8");
  const double a10 = area_of(made(o));
  o.size = 30;
  CHECK(area_of(made(o)) == Approx(9 * a10).epsilon(1e-9));
}

TEST_CASE("text: each quadratic segment becomes curve_segments chords", "[text]") {
  // Liberation Sans "O" is 19 quadratic segments and no lines (OpenSCAD: 38, 57, 76 vertices).
  for (int s : {2, 3, 4, 13}) CHECK(vertices_of(made(opts("O", s))) == std::size_t(19 * s));
  CHECK(curve_segments_from_fragments(5) == 2);    // size 1 at $fa=12, $fs=2
  CHECK(curve_segments_from_fragments(22) == 3);   // size 7
  CHECK(curve_segments_from_fragments(30) == 4);   // size 10
  CHECK(curve_segments_from_fragments(64) == 9);   // $fn = 64
  CHECK(curve_segments_from_fragments(3) == 2);
  // The hole stays a hole: the even-odd area is the ring's.
  CHECK(area_of(made(opts("O"))) == Approx(32.725920).epsilon(1e-5));  // OpenSCAD
}

TEST_CASE("text: halign and valign as OpenSCAD", "[text]") {
  auto o = opts("Hello");
  o.halign = "right";
  check_box(made(o), -29.769, -0.13559, -0.40256, 10.0634);
  o.halign = "center";
  check_box(made(o), -14.3148, -0.13559, 15.0516, 10.0634);
  o.halign = "left";
  o.valign = "top";
  check_box(made(o), 1.1393, -9.96684, 30.5057, 0.23215);
  o.valign = "center";
  check_box(made(o), 1.1393, -4.98247, 30.5057, 5.21652);
  o.valign = "bottom";
  check_box(made(o), 1.1393, 0.00189, 30.5057, 10.2009);
  o = opts("-");
  o.valign = "bottom";  // the baseline counts as the bottom of text above it
  check_box(made(o), 0.6171, 3.1465, 4.00769, 4.23149);
  o.valign = "nowhere";
  auto t = made(o);
  REQUIRE(t.warnings.size() == 1);
  CHECK(t.warnings[0] == "unknown valign \"nowhere\"; using \"baseline\"");
}

TEST_CASE("text: directions", "[text]") {
  auto o = opts("Abc");
  o.direction = "rtl";
  o.halign = "center";
  o.valign = "center";
  check_box(made(o), -11.0958, -4.98247, 11.8753, 5.21652);
  o.direction = "ttb";
  o.halign = "left";
  o.valign = "baseline";
  check_box(made(o), -4.49623, -35.5408, 4.71275, -1.47205);
  o.halign = "right";
  o.valign = "top";
  check_box(made(o), -13.4962, 2.64594, -4.28723, 36.7147);
  o.direction = "sideways";
  auto t = made(o);
  REQUIRE(t.warnings.size() == 1);
  CHECK(t.warnings[0].find("unknown text direction") == 0);
}

TEST_CASE("text: fonts by fontconfig pattern, with a warning on fallback", "[text]") {
  auto o = opts("Serif Bold 123");
  o.font = "Liberation Serif:style=Bold";
  auto t = made(o);
  CHECK(t.font.file.find("LiberationSerif-Bold") != std::string::npos);
  CHECK(t.warnings.empty());
  CHECK(area_of(t) == Approx(297.660806).epsilon(1e-5));
  o = opts("Mono {x}", 3);
  o.font = "liberation mono";  // fontconfig ignores case and blanks
  o.size = 5;
  t = made(o);
  CHECK(t.font.family == "Liberation Mono");
  CHECK(t.warnings.empty());
  o.font = "No Such Font";
  t = made(o);
  REQUIRE(t.warnings.size() == 1);
  CHECK(t.warnings[0].find("font \"No Such Font\" is not installed; using ") == 0);
  CHECK(t.warnings[0].find(t.font.file) != std::string::npos);
  CHECK_FALSE(t.glyphs.empty());  // the fallback still draws
}
