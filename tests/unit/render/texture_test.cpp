// Textures: each mapping puts the image where scene/texture.h says (with a sampler whose
// colour is its own coordinates, so a pixel says where it looked), the checker pattern,
// textures moving with their objects, and image files through the OpenImageIO plugin
// (linear light, the same bytes for any thread count, errors for missing or damaged files).
#include "r3d/render/renderer.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"
#include "r3d/csg/evaluate.h"
#include "r3d/io/image_io.h"
#include "r3d/io/texture_file.h"
#include "r3d/lang/interpreter.h"

#include "render/render_util.h"
#include "test_meshes.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <fstream>

using namespace r3d;
using namespace r3d::test;

namespace {

// Colour = (s, t, 0) with s and t wrapped into [0, 1): a pixel shows where it looked.
class WhereTexture final : public TextureSampler {
 public:
  void sample(const TextureLookups& q, TextureWrap, TextureFilter, float* rgb) const noexcept override {
    for (std::size_t i = 0; i < q.count; ++i) {
      rgb[3 * i] = q.s[i] - std::floor(q.s[i]);
      rgb[3 * i + 1] = q.t[i] - std::floor(q.t[i]);
      rgb[3 * i + 2] = 0.0f;
    }
  }
};

std::shared_ptr<Texture> where_texture(TextureMapping mapping, vec3 scale = vec3(1)) {
  auto t = std::make_shared<Texture>();
  t->image = std::make_shared<WhereTexture>();
  t->mapping = mapping;
  t->scale = scale;
  return t;
}

// The unit square [0, 1]^2 at z = 0 facing +z, with (u, v) = (x, y).
Mesh unit_square() {
  Mesh m = make_quad(0.5);
  for (auto& p : m.positions) {
    p += vec3(0.5, 0.5, 0);
    m.uvs.emplace_back(p.x, p.y);
  }
  return m;
}

// Looking down -z at (cx, cy, 0), `height` world units tall, lit from +z with N.L = 1 and no
// ambient: a pixel's colour is the surface colour C.
RenderOptions top_view(double cx, double cy, double height, int size, Scene& scene) {
  Camera cam = camera_down_z(10, Projection::parallel, height);
  cam.eye = {cx, cy, 10};
  cam.center = {cx, cy, 0};
  scene.lights = {directional_light({0, 0, 1})};
  RenderOptions opt = options_for(cam, size, size);
  opt.shadows = false;
  return opt;
}

Material textured(std::shared_ptr<const Texture> t) {
  Material m = lambert_white();
  m.texture = std::move(t);
  return m;
}

// Pixel (x, y) of an 8 x 8 view of [0, 1]^2 has its centre at world ((x + 0.5) / 8, 1 - (y + 0.5) / 8).
double centre(int i) { return (i + 0.5) / 8; }

// The colour at (10.125, 0.375), seen from above, of the scene `src` lit by diffuse light
// alone (every object textured): where the texture puts a cube's top corner cell.
float colour_at_corner(const std::string& src) {
  Diagnostics d;
  auto r = lang::evaluate_source(src, "test.scad", {}, d);
  Scene scene;
  for (auto& p : csg::evaluate(r.root, d)) scene.add(std::move(p.mesh), p.material);
  REQUIRE(!scene.objects.empty());
  for (auto& o : scene.objects) {
    REQUIRE(o.material.texture);
    o.material.ambient = 0, o.material.diffuse = 1, o.material.specular = 0;
  }
  return render(scene, top_view(10.25, 0.25, 0.5, 2, scene)).color.at(0, 0, 0);
}

}  // namespace

TEST_CASE("texture: planar and uv mappings put (u, v) = (x, y) at image (s, t) = (u, 1 - v)", "[render][texture]") {
  for (TextureMapping mapping : {TextureMapping::planar, TextureMapping::uv}) {
    INFO(int(mapping));
    Scene scene;
    scene.add(unit_square(), textured(where_texture(mapping)));
    const Image img = render(scene, top_view(0.5, 0.5, 1.0, 8, scene)).color;
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        CHECK(img.at(x, y, 0) == Approx(centre(x)).margin(1e-5));      // s = u = x
        CHECK(img.at(x, y, 1) == Approx(centre(y)).margin(1e-5));      // t = 1 - v = 1 - y
        CHECK(img.at(x, y, 2) == 0.0f);
      }
  }
}

TEST_CASE("texture: scale divides the coordinates, so the image repeats", "[render][texture]") {
  Scene scene;
  scene.add(unit_square(), textured(where_texture(TextureMapping::uv, vec3(0.5))));
  const Image img = render(scene, top_view(0.5, 0.5, 1.0, 8, scene)).color;
  for (int x = 0; x < 8; ++x) {
    const double u = 2 * centre(x);
    CHECK(img.at(x, 3, 0) == Approx(u - std::floor(u)).margin(1e-5));
  }
}

TEST_CASE("texture: spherical mapping reads the right way round from outside", "[render][texture]") {
  // Seen from -y: the middle of the sphere faces (0, -1, 0), a quarter turn before +x: u = 3/4
  // on the equator, v = 1/2; u grows to the right (+x) and v upwards (+z), as on a globe.
  Scene scene;
  scene.add(make_uv_sphere(1.0, 96, 48), textured(where_texture(TextureMapping::spherical)));
  Camera cam;
  cam.eye = {0, -10, 0};
  cam.center = {0, 0, 0};
  cam.up = {0, 0, 1};
  cam.projection = Projection::parallel;
  cam.view_height = 2.5;
  scene.lights = {directional_light({0, -1, 0})};
  RenderOptions opt = options_for(cam, 64, 64);
  opt.shadows = false;
  const Image img = render(scene, opt).color;
  const auto s_at = [&](int x, int y) { return img.at(x, y, 0) / std::max(img.at(x, y, 3), 1e-6f); };
  // Colour = C * (N.L); compare ratios and directions only where lighting is near 1.
  const float middle_s = img.at(32, 32, 0) / (img.at(32, 32, 0) + img.at(32, 32, 1)) * (0.75f + 0.5f);
  CHECK(middle_s == Approx(0.75).margin(0.02));
  CHECK(s_at(40, 32) / img.at(40, 32, 1) > s_at(24, 32) / img.at(24, 32, 1));  // s/t grows to the right
  CHECK(img.at(32, 24, 1) / img.at(32, 24, 0) < img.at(32, 40, 1) / img.at(32, 40, 0));  // t smaller above
}

TEST_CASE("texture: the checker alternates cubes of `size` in the texture's frame", "[render][texture]") {
  auto t = std::make_shared<Texture>();
  t->colors[0] = glm::vec3(0.9f, 0.8f, 0.7f);
  t->colors[1] = glm::vec3(0.1f, 0.2f, 0.3f);
  t->mapping = TextureMapping::planar;
  t->scale = vec3(0.5);
  Scene scene;
  scene.add(make_quad(2.0), textured(t));
  const Image img = render(scene, top_view(0, 0, 4.0, 16, scene)).color;
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) {
      // Pixels are 1/4 unit: cells of 1/2 unit are 2 x 2 pixels, the one at the origin colours[0].
      const double wx = -2 + (x + 0.5) / 4, wy = 2 - (y + 0.5) / 4;
      const int k = int(std::floor(wx / 0.5) + std::floor(wy / 0.5)) & 1;
      CHECK(img.at(x, y, 0) == Approx(t->colors[k].r).margin(1e-6));
      CHECK(img.at(x, y, 2) == Approx(t->colors[k].b).margin(1e-6));
    }
}

TEST_CASE("texture: in the language, a texture moves with the object it is on", "[render][texture][lang]") {
  // The same cube (x from 9 to 11, top face at z = 0) seen at (10.125, 0.375): in an unmoved
  // checker that is cell (10, 0, 0), colours[0]; in one moved by 11 along x, cell (-1, 0, 0),
  // colours[1].
  CHECK(colour_at_corner("checker(colors = [[1, 1, 1], [0, 0, 0]]) translate([9, -1, -1]) cube([2, 2, 1]);") ==
        Approx(1.0f));
  CHECK(colour_at_corner(
            "translate([11, 0, 0]) checker(colors = [[1, 1, 1], [0, 0, 0]]) translate([-2, -1, -1]) cube([2, 2, 1]);") ==
        Approx(0.0f));
}

TEST_CASE("texture: an inner color() keeps the pattern where the texture was applied", "[render][texture][lang]") {
  // The cube of the test above, its top corner cell colours[0] in the checker's own frame. An
  // inner color() (or material()) inherits the checker; transforms between the two, or inside
  // the inner one, move the cube, not the pattern. Each is cell (10, 0, 0) whatever the path.
  const std::string checker = "checker(colors = [[1, 1, 1], [0, 0, 0]]) ";
  for (const char* inner : {"translate([9, -1, -1]) color(\"red\") cube([2, 2, 1]);",
                            "translate([8, -1, -1]) color(\"red\") translate([1, 0, 0]) cube([2, 2, 1]);",
                            "translate([4, 0, 0]) material(alpha = 1) translate([5, -1, -1]) cube([2, 2, 1]);",
                            "translate([4, 0, 0]) { translate([5, -1, -1]) color(\"red\") cube([2, 2, 1]); "
                            "translate([0, 9, 0]) cube(1); }"}) {
    INFO(inner);
    CHECK(colour_at_corner(checker + inner) == Approx(1.0f));
    // Moved as a whole, pattern and cube together: the corner is cell (-1, 0, 0), colours[1].
    CHECK(colour_at_corner("translate([11, 0, 0]) " + checker + "translate([-11, 0, 0]) " + inner) ==
          Approx(0.0f));
  }
}

TEST_CASE("texture files: linear light through OpenImageIO, the same bytes for any thread count", "[render][texture][io]") {
  const std::string file = data_path("meshes/spot/spot_texture.png");
  const TextureFile tf = open_texture_file(file);
  CHECK(tf.width == 1024);
  CHECK(tf.height == 1024);
  CHECK(tf.srgb);  // OpenImageIO says the PNG is sRGB
  auto t = std::make_shared<Texture>();
  t->file = file;
  t->image = tf.sampler;
  t->mapping = TextureMapping::planar;
  Scene scene;
  scene.add(unit_square(), textured(t));
  RenderOptions opt = top_view(0.5, 0.5, 1.0, 64, scene);
  const Image one = render(scene, opt).color;
  opt.threads = 3;
  const Image three = render(scene, opt).color;
  REQUIRE(one.width() == three.width());
  CHECK(std::memcmp(one.data(), three.data(), sizeof(float) * 64 * 64 * 4) == 0);
  // 16 x 16 texels per pixel: the MIP-mapped look-ups average them, so the rendered mean is
  // the image's own mean in linear light (an sRGB value left encoded would be far brighter).
  const Image texels = read_image(file);
  for (int c = 0; c < 3; ++c) {
    double rendered = 0, image = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) rendered += one.at(x, y, c);
    for (int y = 0; y < texels.height(); ++y)
      for (int x = 0; x < texels.width(); ++x) image += texels.at(x, y, c);
    CHECK(rendered / (64 * 64) == Approx(image / (double(texels.width()) * texels.height())).epsilon(0.02));
  }
}

TEST_CASE("texture files: dark sRGB texels keep their value in linear light", "[render][texture][io]") {
  // Decoded to linear light in 8 bits, sRGB 17 would come back as 13 and 5 as 0: the decoded
  // texels must be floats.
  TempDir dir;
  const int values[] = {0, 5, 10, 17, 25, 60, 128, 255};
  Image img(8, 1);
  for (int x = 0; x < 8; ++x) {
    for (int c = 0; c < 3; ++c) img.at(x, 0, c) = srgb_to_linear(float(values[x]) / 255.0f);
    img.at(x, 0, 3) = 1.0f;
  }
  const std::string file = dir.file("steps.png");
  write_image(img, file);
  const TextureFile tf = open_texture_file(file);
  REQUIRE(tf.srgb);
  float s[8], t[8], zero[8] = {}, rgb[24];
  for (int x = 0; x < 8; ++x) s[x] = (x + 0.5f) / 8, t[x] = 0.5f;
  const TextureLookups q{8, s, t, zero, zero, zero, zero};
  for (const TextureFilter f : {TextureFilter::closest, TextureFilter::bilinear}) {
    tf.sampler->sample(q, TextureWrap::clamp, f, rgb);
    for (int x = 0; x < 8; ++x) {
      INFO("sRGB " << values[x]);
      CHECK(rgb[3 * x] == Approx(srgb_to_linear(float(values[x]) / 255.0f)).epsilon(1e-4).margin(1e-7));
    }
  }
}

TEST_CASE("texture files: a missing or damaged image is an IoError at the place given", "[render][texture][io]") {
  TempDir dir;
  const SourceLoc where{"scene.scad", 3, 7};
  const std::string damaged = dir.file("damaged.png");
  std::ofstream(damaged, std::ios::binary) << "\x89PNG\r\n\x1a\n" << std::string(64, 'x');
  for (const std::string& path : {dir.file("missing.png"), damaged}) {
    INFO(path);
    try {
      open_texture_file(path, where);
      FAIL("no error");
    } catch (const IoError& e) {
      CHECK(e.loc().line == 3);
      CHECK(e.loc().column == 7);
      CHECK_THAT(e.message(), Catch::Contains("cannot read the texture '" + path + "'"));
    }
  }
}
