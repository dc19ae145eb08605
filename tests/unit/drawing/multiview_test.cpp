// Three-view drawings: exact hidden-line removal per view, the sheet layout, the writers.
#include "r3d/drawing/drawing_writer.h"
#include "r3d/drawing/hidden_lines.h"
#include "r3d/drawing/multiview.h"
#include "r3d/io/atomic_file.h"
#include "r3d/load/scene_file.h"

#include "test_meshes.h"
#include "test_util.h"

#include <catch2/catch.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <tuple>

using namespace r3d;
using namespace r3d::test;

namespace {

const ViewFrame kFront = ViewFrame::looking_from({0, -1, 0}, {0, 0, 1});
const ViewFrame kTop = ViewFrame::looking_from({0, 0, 1}, {0, 1, 0});
const ViewFrame kRight = ViewFrame::looking_from({1, 0, 0}, {0, 0, 1});

void write_text(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

Scene scene_of(const std::string& scad) {
  TempDir dir;
  write_text(dir.file("part.scad"), scad);
  Diagnostics diagnostics;
  return load_scene_file(dir.file("part.scad"), {}, diagnostics).scene;
}

// draw_views, with the messages it warned about (never with a place: the whole scene).
struct Drawn : Drawing {
  std::vector<std::string> warnings;
};

Drawn drawn(const Scene& scene, const DrawingOptions& options = {}) {
  Diagnostics diagnostics;
  Drawn d{draw_views(scene, options, diagnostics), {}};
  for (const Diagnostic& w : diagnostics.all()) {
    CHECK_FALSE(w.loc.known());
    d.warnings.push_back(w.message);
  }
  return d;
}

int count(const std::vector<ViewLine>& lines, bool hidden) {
  return int(std::count_if(lines.begin(), lines.end(), [&](const ViewLine& l) { return l.hidden == hidden; }));
}

// Lines of one kind parallel to the view's vertical axis at coordinate u, spanning v0..v1.
int vertical_at(const std::vector<ViewLine>& lines, bool hidden, double u, double v0, double v1) {
  int n = 0;
  for (const auto& l : lines)
    if (l.hidden == hidden && std::abs(l.a.x - u) < 1e-9 && std::abs(l.b.x - u) < 1e-9 &&
        std::abs(std::min(l.a.y, l.b.y) - v0) < 1e-9 && std::abs(std::max(l.a.y, l.b.y) - v1) < 1e-9)
      ++n;
  return n;
}

int horizontal_at(const std::vector<ViewLine>& lines, bool hidden, double v, double u0, double u1) {
  int n = 0;
  for (const auto& l : lines)
    if (l.hidden == hidden && std::abs(l.a.y - v) < 1e-9 && std::abs(l.b.y - v) < 1e-9 &&
        std::abs(std::min(l.a.x, l.b.x) - u0) < 1e-9 && std::abs(std::max(l.a.x, l.b.x) - u1) < 1e-9)
      ++n;
  return n;
}

// A 40 x 30 x 8 base with a 8 x 30 x 35 upright, a vertical hole of radius 6 at (25, 15)
// through the base and a 10 x 10 square slot along x through the upright.
const char* kBracket = R"(
$fn = 48;
difference() {
  union() { cube([40, 30, 8]); cube([8, 30, 35]); }
  translate([25, 15, -1]) cylinder(h = 10, r = 6);
  translate([-1, 10, 18]) cube([10, 10, 10]);
}
)";

}  // namespace

TEST_CASE("Sheet views and line kinds have the names the SVG and Python use", "[drawing][views]") {
  for (SheetViewKind k : {SheetViewKind::front, SheetViewKind::top, SheetViewKind::right, SheetViewKind::iso})
    CHECK(parse_sheet_view(sheet_view_name(k)) == k);
  CHECK(std::string(sheet_view_name(SheetViewKind::right)) == "right");
  CHECK_FALSE(parse_sheet_view("side"));
  for (LineKind k : {LineKind::visible, LineKind::hidden, LineKind::thin, LineKind::center})
    CHECK(parse_line_kind(line_kind_name(k), "kind") == k);
  CHECK_THROWS_WITH(parse_line_kind("dotted", "kind"),
                    "kind: expected 'visible', 'hidden', 'thin' or 'center', got 'dotted'");
}

TEST_CASE("A cube's three views have exactly 4 visible edges each and no hidden ones", "[drawing][views]") {
  Scene scene;
  scene.add(make_cube(1.0, vec3(3, 2, 1)));
  for (const ViewFrame& f : {kFront, kTop, kRight}) {
    const auto lines = hidden_lines(scene, f);
    CHECK(count(lines, false) == 4);
    CHECK(count(lines, true) == 0);
    for (const auto& l : lines) CHECK(glm::length(l.b - l.a) == Approx(2.0));
  }
  // The same from the language (a CSG-free cube) and through a boolean that leaves a cube.
  for (const char* src : {"cube(10);", "difference() { cube(10); translate([20, 0, 0]) cube(1); }"}) {
    const Scene s = scene_of(src);
    for (const ViewFrame& f : {kFront, kTop, kRight}) {
      const auto lines = hidden_lines(s, f);
      CHECK(count(lines, false) == 4);
      CHECK(count(lines, true) == 0);
    }
  }
}

TEST_CASE("A through hole shows as hidden silhouette lines in the side views only", "[drawing][views]") {
  const Scene s = scene_of("$fn = 32; difference() { cube([20, 16, 10]); translate([8, 6, -1]) cylinder(h = 12, r = 3); }");
  const auto front = hidden_lines(s, kFront), top = hidden_lines(s, kTop), right = hidden_lines(s, kRight);
  // Top: the outline and the hole's 32 edges, the bottom circle under the top one.
  CHECK(count(top, false) == 4 + 32);
  CHECK(count(top, true) == 0);
  // Front and right: the outline, and the hole's silhouettes (x = 8 -+ 3, y = 6 -+ 3) dashed
  // over the full height.
  CHECK(count(front, false) == 4);
  CHECK(count(front, true) == 2);
  CHECK(vertical_at(front, true, 5, 0, 10) == 1);
  CHECK(vertical_at(front, true, 11, 0, 10) == 1);
  CHECK(count(right, false) == 4);
  CHECK(count(right, true) == 2);
  CHECK(vertical_at(right, true, 3, 0, 10) == 1);
  CHECK(vertical_at(right, true, 9, 0, 10) == 1);
  // Without hidden lines only the visible ones remain.
  HiddenLineOptions visible_only;
  visible_only.hidden = false;
  CHECK(hidden_lines(s, kFront, visible_only).size() == 4);
}

TEST_CASE("An L-bracket's hole and slot are dashed in the views that look through material", "[drawing][views]") {
  const Scene s = scene_of(kBracket);
  const auto front = hidden_lines(s, kFront), top = hidden_lines(s, kTop), right = hidden_lines(s, kRight);
  // Front (x, z): the L outline (6 lines), the hole's silhouettes at x = 19, 31 in the base,
  // the slot's top and bottom at z = 18, 28 inside the upright.
  CHECK(count(front, false) == 6);
  CHECK(count(front, true) == 4);
  CHECK(vertical_at(front, true, 19, 0, 8) == 1);
  CHECK(vertical_at(front, true, 31, 0, 8) == 1);
  CHECK(horizontal_at(front, true, 18, 0, 8) == 1);
  CHECK(horizontal_at(front, true, 28, 0, 8) == 1);
  // Right (y, z): outline, the base's top edge, the slot seen through: 4 + 1 + 4 visible;
  // the hole's silhouettes at y = 9, 21 hidden.
  CHECK(count(right, false) == 9);
  CHECK(count(right, true) == 2);
  CHECK(vertical_at(right, true, 9, 0, 8) == 1);
  CHECK(vertical_at(right, true, 21, 0, 8) == 1);
  CHECK(horizontal_at(right, false, 18, 10, 20) == 1);
  // Top (x, y): outline, the upright's edge at x = 8, the hole's 48 edges visible; the slot's
  // sides at y = 10, 20 hidden under the upright's top.
  CHECK(count(top, false) == 4 + 1 + 48);
  CHECK(count(top, true) == 2);
  CHECK(horizontal_at(top, true, 10, 0, 8) == 1);
  CHECK(horizontal_at(top, true, 20, 0, 8) == 1);
}

TEST_CASE("A sphere's view is its silhouette, visible, near the true circle", "[drawing][views]") {
  const Scene s = scene_of("sphere(r = 5, $fn = 24);");
  const auto lines = hidden_lines(s, kFront);
  CHECK(count(lines, true) == 0);
  REQUIRE(count(lines, false) >= 24);
  const double r_min = 5 * std::cos(kPi / 24) * std::cos(kPi / 24);
  for (const auto& l : lines)
    for (const vec2& p : {l.a, l.b}) {
      CHECK(glm::length(p) <= 5 + 1e-9);
      CHECK(glm::length(p) >= r_min - 1e-9);
    }
}

TEST_CASE("merge_collinear joins pieces and lets visible win over hidden", "[drawing][views]") {
  const std::vector<ViewLine> in = {
      {{0, 0}, {2, 0}, false}, {{2, 0}, {3, 0}, false},  // touching: one line 0..3
      {{1, 0}, {5, 0}, true},                            // hidden: only 3..5 remains
      {{0, 1}, {1, 1}, true},  {{1, 1}, {0.5, 1}, true},  // overlapping hidden: 0..1
      {{4, 4}, {4, 4}, false},                           // a point: dropped
  };
  const auto out = merge_collinear(in, 1e-9);
  REQUIRE(out.size() == 3);
  CHECK(horizontal_at(out, false, 0, 0, 3) == 1);
  CHECK(horizontal_at(out, true, 0, 3, 5) == 1);
  CHECK(horizontal_at(out, true, 1, 0, 1) == 1);
}

TEST_CASE("draw_views lays out third and first angle projections with shared axes", "[drawing][views]") {
  const Scene s = scene_of(kBracket);
  DrawingOptions third;
  DrawingOptions first;
  first.angle = ProjectionAngle::first;
  const Drawing t = drawn(s, third), f = drawn(s, first);
  for (const Drawing* d : {&t, &f}) {
    const SheetView &front = *d->view(SheetViewKind::front), &top = *d->view(SheetViewKind::top),
                    &right = *d->view(SheetViewKind::right);
    // One scale; front and top share x, front and right share z.
    CHECK(front.origin.x == top.origin.x);
    CHECK(front.origin.y == right.origin.y);
    CHECK(front.hi.x - front.lo.x == Approx(40 * d->scale));
    CHECK(right.hi.x - right.lo.x == Approx(30 * d->scale));
    CHECK(d->view(SheetViewKind::iso) == nullptr);
    CHECK(d->count(LineKind::visible) == 6 + 9 + 53);
    CHECK(d->count(LineKind::hidden) == 4 + 2 + 2);
  }
  CHECK(t.scale == 2.0);  // the largest standard scale that fits A4 landscape
  // Sheet y points down: third angle puts the top view above the front view and the right
  // view on its right; first angle swaps both.
  CHECK(t.view(SheetViewKind::top)->hi.y < t.view(SheetViewKind::front)->lo.y);
  CHECK(t.view(SheetViewKind::right)->lo.x > t.view(SheetViewKind::front)->hi.x);
  CHECK(f.view(SheetViewKind::top)->lo.y > f.view(SheetViewKind::front)->hi.y);
  CHECK(f.view(SheetViewKind::right)->hi.x < f.view(SheetViewKind::front)->lo.x);

  DrawingOptions iso = third;
  iso.iso = true;
  iso.dimensions = true;
  iso.scale = 0.5;
  const Drawing d = drawn(s, iso);
  CHECK(d.scale == 0.5);
  REQUIRE(d.view(SheetViewKind::iso) != nullptr);
  // The isometric view sits in the free corner: right of the top view, above the right view.
  CHECK(d.view(SheetViewKind::iso)->lo.x > d.view(SheetViewKind::top)->hi.x);
  CHECK(d.view(SheetViewKind::iso)->hi.y < d.view(SheetViewKind::right)->lo.y);
  CHECK(d.count(LineKind::thin) == 9);  // three dimensions: two extension lines and a line each
  CHECK(d.fills.size() == 6);           // their arrowheads
  std::vector<std::string> texts;
  for (const auto& tx : d.texts) texts.push_back(tx.text);
  for (const char* want : {"40", "30", "35", "FRONT", "TOP", "RIGHT", "ISOMETRIC"})
    CHECK(std::count(texts.begin(), texts.end(), want) == 1);
  CHECK(std::count(texts.begin(), texts.end(), "THIRD ANGLE PROJECTION   SCALE 1:2") == 1);
}

TEST_CASE("draw_views refuses empty scenes and bad options", "[drawing][views]") {
  CHECK_THROWS_AS(drawn(Scene{}), GeometryError);
  Scene s;
  s.add(make_cube());
  DrawingOptions o;
  o.scale = -1;
  CHECK_THROWS_AS(drawn(s, o), UsageError);
  CHECK(scale_label(2) == "2:1");
  CHECK(scale_label(0.05) == "1:20");
  CHECK(scale_label(1) == "1:1");
}

TEST_CASE("Drawings are written as SVG with one <line> per line, and rasterized", "[drawing][views][export]") {
  Scene s;
  s.add(make_cube(5.0, vec3(5)));
  DrawingOptions o;
  o.iso = true;
  const Drawing d = drawn(s, o);
  const std::string svg = svg_drawing(d);
  CHECK(svg == svg_drawing(drawn(s, o)));  // deterministic
  DrawingOptions one_thread = o;
  one_thread.threads = 1;
  CHECK(svg == svg_drawing(drawn(s, one_thread)));  // whatever the thread count
  std::size_t lines = 0;
  for (std::size_t at = svg.find("<line "); at != std::string::npos; at = svg.find("<line ", at + 1)) ++lines;
  CHECK(lines == d.lines.size() + d.symbol_lines.size());
  CHECK(d.lines.size() == 4 * 3 + 9);  // the isometric cube shows 9 edges
  CHECK(d.symbol_lines.size() == 6);   // the cone's 4 sides and 2 centre lines
  CHECK(d.symbol_circles.size() == 2);
  // Third angle: the end view (circles) on the left of the cone.
  CHECK(d.symbol_circles[0].center.x < d.symbol_lines[0].a.x);
  CHECK(svg.find("stroke-dasharray") == std::string::npos);

  const Image im = raster_drawing(d, 100);
  CHECK(im.width() == int(std::ceil(d.width * 100 / 25.4)));
  CHECK(im.height() == int(std::ceil(d.height * 100 / 25.4)));
  // Ink on the front view's bottom edge, paper in the middle of its square.
  const SheetView& front = *d.view(SheetViewKind::front);
  const double k = 100 / 25.4;
  const vec2 mid_bottom(0.5 * (front.lo.x + front.hi.x), front.hi.y), centre = 0.5 * (front.lo + front.hi);
  CHECK(im.at(int(mid_bottom.x * k), int(mid_bottom.y * k), 0) < 0.5f);
  CHECK(im.at(int(centre.x * k), int(centre.y * k), 0) == 1.0f);

  TempDir dir;
  write_drawing(d, dir.file("v.svg"));
  CHECK(read_text_file(dir.file("v.svg")) == svg);
  CHECK_THROWS_AS(write_drawing(d, dir.file("v.stl")), UsageError);
  CHECK_THROWS_AS(write_drawing(d, dir.file("missing/v.svg")), IoError);
  CHECK(dir.entries() == 1);
}

TEST_CASE("Overlapping objects are drawn as their union, material seams as nothing", "[drawing][views]") {
  auto sorted_lines = [](const Drawing& d) {
    std::vector<std::tuple<int, double, double, double, double>> out;
    for (const auto& l : d.lines) {
      vec2 a = l.a, b = l.b;
      if (std::tie(b.x, b.y) < std::tie(a.x, a.y)) std::swap(a, b);
      auto r = [](double v) { return std::round(v * 1e6) / 1e6; };
      out.emplace_back(int(l.kind), r(a.x), r(a.y), r(b.x), r(b.y));
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  // Two cubes added as separate closed objects (as a mesh scene or Python would) ...
  Scene apart;
  apart.add(make_cube(1.0));
  apart.add(make_cube(1.0, vec3(1)));
  // ... and the same union made by the language (its top level is united, as OpenSCAD does).
  const Scene united = scene_of("cube(2, center = true); translate([1, 1, 1]) cube(2, center = true);");
  DrawingOptions o;
  o.scale = 10;
  const Drawn merged = drawn(apart, o), reference = drawn(united, o);
  CHECK(merged.warnings.empty());
  CHECK(sorted_lines(merged) == sorted_lines(reference));
  // Apart, the isometric view misses the creases where the cubes meet.
  o.iso = true;
  const Drawing merged_iso = drawn(apart, o);
  // Both cubes in one object (as a molecule's same-coloured balls and sticks come): united
  // piece by piece, the same drawing, creases and all.
  Scene one_object;
  Mesh both = make_cube(1.0);
  both.append(make_cube(1.0, vec3(1)));
  one_object.add(both);
  const Drawn pieces = drawn(one_object, o);
  CHECK(pieces.warnings.empty());
  CHECK(sorted_lines(pieces) == sorted_lines(merged_iso));
  o.merge = false;
  const Drawing separate_iso = drawn(apart, o);
  const SheetView &m_iso = *merged_iso.view(SheetViewKind::iso), &s_iso = *separate_iso.view(SheetViewKind::iso);
  CHECK(m_iso.line_count > s_iso.line_count);

  // A chain of 130 overlapping cubes in one object is more than a drawing unites.
  Scene chain;
  Mesh cubes;
  for (int i = 0; i < 130; ++i) cubes.append(make_cube(1.0, vec3(1.5 * i, 0, 0)));
  chain.add(cubes);
  o.iso = false;
  o.merge = true;
  o.scale = 1;
  const Drawn too_many = drawn(chain, o);
  REQUIRE(too_many.warnings.size() == 1);
  CHECK(too_many.warnings[0].find("more than 128 overlapping solids") != std::string::npos);

  // Two colours on one flat face: the union comes as two open pieces, but no line between them.
  const Scene two_colours = scene_of("color(\"red\") cube([10, 10, 10]); color(\"blue\") translate([10, 0, 0]) cube([10, 10, 10]);");
  REQUIRE(two_colours.objects.size() == 2);
  for (const ViewFrame& f : {kFront, kTop}) {
    const auto lines = hidden_lines(two_colours, f);
    CHECK(count(lines, false) == 4);
    CHECK(count(lines, true) == 0);
  }
}

TEST_CASE("A molecule is drawn as the union of its balls and sticks", "[drawing][views][molecule]") {
  // One object per element colour, each holding balls and half-bonds that overlap.
  const Scene water = scene_of("molecule(file=\"" + std::string(R3D_TEST_DATA_DIR) + "/molecules/sdf/water.sdf\");");
  REQUIRE(water.objects.size() == 2);
  DrawingOptions o;
  o.scale = 20;
  const Drawn united = drawn(water, o);
  CHECK(united.warnings.empty());
  o.merge = false;
  const Drawing apart = drawn(water, o);
  // Apart, the sticks show dashed inside the balls; united, only the far side of the molecule.
  CHECK(united.count(LineKind::hidden) < apart.count(LineKind::hidden));
  CHECK(united.count(LineKind::visible) > 0);
}

TEST_CASE("Dashes run on along a hidden curve's pieces", "[drawing][views]") {
  // A blind hole from the back: seen from the front its circle is hidden, 32 short pieces.
  const Scene s = scene_of("difference() { cube(20); translate([10, 21, 10]) rotate([90, 0, 0]) cylinder(h = 11, r = 5, $fn = 32); }");
  DrawingOptions o;
  o.scale = 2;
  const Drawing d = drawn(s, o);
  const SheetView& front = *d.view(SheetViewKind::front);
  std::vector<SheetLine> hidden;
  for (std::size_t i = front.first_line; i < front.first_line + front.line_count; ++i)
    if (d.lines[i].kind == LineKind::hidden) hidden.push_back(d.lines[i]);
  REQUIRE(hidden.size() == 32);
  // One closed chain, each piece starting where the previous ended, its dash phase the
  // length walked so far modulo the 4.5 mm pattern.
  const double period = kHiddenDash + kHiddenGap;
  int phase_zero = 0;
  for (const SheetLine& l : hidden) {
    phase_zero += l.dash_phase == 0;
    int next = 0;
    for (const SheetLine& m : hidden)
      if (glm::length(m.a - l.b) < 1e-9) {
        ++next;
        const double expect = std::fmod(l.dash_phase + glm::length(l.b - l.a), period);
        if (std::abs(m.dash_phase) > 1e-9)  // the loop's start restarts at 0
          CHECK(m.dash_phase == Approx(expect).margin(1e-9));
      }
    CHECK(next == 1);
    CHECK(l.dash_phase >= 0);
    CHECK(l.dash_phase < period);
  }
  CHECK(phase_zero == 1);
  const std::string svg = svg_drawing(d);
  CHECK(svg.find("stroke-dashoffset") != std::string::npos);
}

TEST_CASE("A cube turned any way shows 9 visible edges and its 3 back edges hidden", "[drawing][views]") {
  // Convex: an edge shows exactly when one of its faces is turned towards the viewer. Seen
  // from a generic direction three faces are, so 9 edges show and the 3 meeting at the far
  // corner are hidden (a point on none of the others).
  std::uint32_t seed = 12345;
  auto next = [&] { seed = seed * 1664525u + 1013904223u; return double(seed >> 8) / double(1u << 24); };
  for (int trial = 0; trial < 40; ++trial) {
    Mesh cube = make_cube(1.0);
    // One draw per statement: arguments are evaluated in an unspecified order, and a trial
    // that fails should be the same cube whichever compiler built the test.
    double draw[6];
    for (double& d : draw) d = next();
    const mat4 m = glm::rotate(glm::rotate(glm::rotate(mat4(1.0), 6.283 * draw[0], vec3(1, 0, 0)), 6.283 * draw[1], vec3(0, 1, 0)),
                               6.283 * draw[2], vec3(0, 0, 1));
    cube.transform(glm::translate(mat4(1.0), vec3(draw[3], draw[4], draw[5]) * 10.0) * m);
    Scene s;
    s.add(cube);
    for (const ViewFrame& f : {kFront, kTop, kRight}) {
      const auto lines = hidden_lines(s, f);
      INFO("trial " << trial);
      CHECK(count(lines, false) == 9);
      CHECK(count(lines, true) == 3);
    }
  }
}

TEST_CASE("Circles seen end on get centre lines, other views none", "[drawing][views]") {
  const Scene s = scene_of("$fn = 32; difference() { cube([20, 16, 10]); translate([8, 6, -1]) cylinder(h = 12, r = 3); }");
  DrawingOptions o;
  o.scale = 2;
  o.iso = true;
  const Drawing d = drawn(s, o);
  auto centre_lines = [&](SheetViewKind view) {
    std::vector<SheetLine> out;
    const SheetView& v = *d.view(view);
    for (std::size_t i = v.first_line; i < v.first_line + v.line_count; ++i)
      if (d.lines[i].kind == LineKind::center) out.push_back(d.lines[i]);
    return out;
  };
  const auto top = centre_lines(SheetViewKind::top);
  REQUIRE(top.size() == 2);
  // Through the hole's centre (8, 6) on the sheet, 3 mm past its radius (3 world = 6 mm).
  const SheetView& tv = *d.view(SheetViewKind::top);
  const vec2 centre(tv.origin.x + 8 * 2, tv.origin.y - 6 * 2);
  for (const SheetLine& l : top) {
    CHECK(glm::length(0.5 * (l.a + l.b) - centre) < 1e-9);
    CHECK(glm::length(l.b - l.a) == Approx(2 * (6 + 3)));
  }
  CHECK(top[0].a.y == top[0].b.y);  // one horizontal, one vertical
  CHECK(top[1].a.x == top[1].b.x);
  CHECK(centre_lines(SheetViewKind::front).empty());
  CHECK(centre_lines(SheetViewKind::right).empty());
  CHECK(centre_lines(SheetViewKind::iso).empty());
  CHECK(svg_drawing(d).find("stroke-dasharray=\"8 1.5 1 1.5\"") != std::string::npos);
  o.center_lines = false;
  CHECK(drawn(s, o).count(LineKind::center) == 0);
}
