// The coordinate axes: exactly red / green / blue, about 1.5 pixels wide, hidden by surfaces
// in front of them (they are in the Z-buffer), dashed on the negative side, labelled, no shadows.
#include "r3d/render/axes.h"
#include "r3d/render/renderer.h"
#include "r3d/text/text_mesh.h"

#include "render/render_util.h"
#include "test_meshes.h"

#include <catch2/catch.hpp>

#include <algorithm>

using namespace r3d;
using namespace r3d::test;

namespace {

bool is(const Image& im, int x, int y, float r, float g, float b) {
  return im.at(x, y, 0) == r && im.at(x, y, 1) == g && im.at(x, y, 2) == b;
}

}  // namespace

TEST_CASE("axes: coloured, thin, dashed on the negative side and in the Z-buffer", "[render][axes]") {
  Scene scene;
  // A small quad at z = 1 over the +x axis near x = 3; the axes lie at z = 0.
  Mesh quad = make_quad(0.5, 1.0);
  for (auto& p : quad.positions) p.x += 3;
  scene.add(quad, lambert_white());
  scene.axes = 5;
  // Looking straight down at (0.5, -0.5): the z axis is seen end-on (and left out).
  Camera cam = camera_down_z(20, Projection::parallel, 12.0);
  cam.eye = {0.5, -0.5, 20};
  cam.center = {0.5, -0.5, 0};
  RenderOptions opt = options_for(cam, 240, 240);  // 20 pixels per unit
  opt.background = {1, 1, 1, 1};
  opt.want_id = true;
  opt.axis_label = text::label_mesh;
  const RenderResult r = render(scene, opt);
  const Image& c = r.color;
  // Pixel of world (x, y) at z = 0: centre (120, 120) is (0.5, -0.5).
  auto px = [](double x) { return int(120 + (x - 0.5) * 20); };
  auto py = [](double y) { return int(120 - (y + 0.5) * 20); };
  // +x axis: red on its row, white a few pixels off it.
  int red = 0;
  for (int y = py(0) - 3; y <= py(0) + 3; ++y) red += is(c, px(1.5), y, 1, 0, 0);
  CHECK(red >= 1);
  CHECK(red <= 2);  // 1.5 pixels wide
  CHECK(is(c, px(1.5), py(0) - 4, 1, 1, 1));
  // +y axis green; hidden by the quad where it covers the x axis.
  bool green = false;
  for (int x = px(0) - 2; x <= px(0) + 2; ++x) green |= is(c, x, py(2), 0, 1, 0);
  CHECK(green);
  for (int y = py(0) - 2; y <= py(0) + 2; ++y) CHECK_FALSE(is(c, px(3), y, 1, 0, 0));
  CHECK(r.id.at(px(3), py(0), 0) == 1.0f);  // the quad's id there
  // The negative x half is dashed: along its row both red and background occur.
  int on = 0, off = 0;
  for (int x = px(-4.5); x <= px(-0.5); ++x) {
    bool any = false;
    for (int y = py(0) - 2; y <= py(0) + 2; ++y) any |= is(c, x, y, 1, 0, 0);
    (any ? on : off) += 1;
  }
  CHECK(on > 20);
  CHECK(off > 20);
  // The letter past the x axis's positive end (px(5)): an "X" about 12 pixels tall. (The "Y" is
  // past the top of this image.)
  auto letter_rows = [&](const Image& im, int& pixels) {
    int top = 1000, bottom = -1;
    pixels = 0;
    for (int y = py(0) - 15; y <= py(0) + 15; ++y)
      for (int x = px(5) + 2; x <= px(5) + 30; ++x)
        if (is(im, x, y, 1, 0, 0)) {
          ++pixels;
          top = std::min(top, y);
          bottom = std::max(bottom, y);
        }
    return bottom - top + 1;
  };
  int x_pixels = 0;
  const int x_rows = letter_rows(c, x_pixels);
  CHECK(x_pixels > 15);
  CHECK(x_rows >= 9);
  CHECK(x_rows <= 14);
  SECTION("the letters are the shapes the caller gives; none without (render/ has no fonts)") {
    RenderOptions o = opt;
    o.axis_label = {};
    int pixels = -1;
    letter_rows(render(scene, o).color, pixels);
    CHECK(pixels == 0);
    // A unit square for every letter: a 12 x 12 pixel block past the end.
    o.axis_label = [](const std::string&) {
      Mesh square;
      square.positions = {{-0.5, -0.5, 0}, {0.5, -0.5, 0}, {0.5, 0.5, 0}, {-0.5, 0.5, 0}};
      square.triangles = {{0, 1, 2}, {0, 2, 3}};
      return square;
    };
    CHECK(letter_rows(render(scene, o).color, pixels) == 12);
    CHECK(pixels == 144);
    // A label that cannot be made (no font) leaves the axis unlabelled, drawn.
    o.axis_label = [](const std::string&) -> Mesh { throw Error("no font"); };
    const Image unlabelled = render(scene, o).color;
    CHECK(letter_rows(unlabelled, pixels) <= 0);
    CHECK(pixels == 0);
    CHECK((is(unlabelled, px(1.5), py(0), 1, 0, 0) || is(unlabelled, px(1.5), py(0) - 1, 1, 0, 0)));
  }
  SECTION("--axes without a scene length: fitted, and no effect on the rest of the image") {
    Scene plain = scene;
    plain.axes = 0;
    RenderOptions o = opt;
    o.want_id = false;
    const RenderResult none = render(plain, o);
    o.axes = true;
    const RenderResult fitted = render(plain, o);
    bool drawn = false;
    for (int y = py(0) - 1; y <= py(0) + 1; ++y) drawn |= is(fitted.color, px(1.5), y, 1, 0, 0);
    CHECK(drawn);
    CHECK(is(none.color, px(1.5), py(0), 1, 1, 1));
    // Away from the axes the images are the same.
    CHECK(none.color.at(px(3), py(-3), 0) == fitted.color.at(px(3), py(-3), 0));
  }
}
