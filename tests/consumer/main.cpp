// A program built against the installed render3d package with nothing but its public
// headers, as a user would build one: a mesh from arrays rendered, a boolean of two meshes,
// and a .scad scene (CSG and the installed standard library) loaded and rendered.
// Run with the install prefix as argument from the prefix's bin/: the library and the
// standard library must be found there.
#include <r3d/csg/evaluate.h>
#include <r3d/lang/library_folder.h>
#include <r3d/load/scene_file.h>
#include <r3d/render/renderer.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

int failed(const char* what) {
  std::printf("FAILED: %s\n", what);
  return 1;
}

// An axis-aligned box from arrays: 8 corners, 12 outward triangles.
r3d::Mesh box(r3d::vec3 lo, r3d::vec3 hi) {
  r3d::Mesh m;
  for (int i = 0; i < 8; ++i)
    m.positions.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  m.triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                 {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  return m;
}

double volume(const r3d::Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(glm::dvec3(m.positions[t.x]), glm::cross(glm::dvec3(m.positions[t.y]),
                                                            glm::dvec3(m.positions[t.z])));
  return v / 6;
}

}  // namespace

int main(int argc, char** argv) {
  // A triangle from arrays, rendered.
  r3d::Mesh triangle;
  triangle.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
  triangle.triangles = {{0, 1, 2}};
  r3d::Scene scene;
  scene.add(triangle);
  r3d::Camera cam;
  cam.eye = {0, 0, 3};
  cam.up = {0, 1, 0};
  scene.camera = cam;
  r3d::RenderOptions opt;
  opt.width = 64;
  opt.height = 48;
  opt.transparent = true;
  const r3d::RenderResult r = r3d::render(scene, opt);
  std::printf("triangle: centre alpha %.1f\n", r.color.at(32, 24, 3));
  if (r.color.at(32, 24, 3) != 1.0f) return failed("the triangle covers the centre");

  // An exact boolean: a 2-cube minus a 1 x 1 x 3 bar through it leaves 8 - 2 = 6.
  r3d::Diagnostics diagnostics;
  const auto difference = r3d::csg::make(r3d::csg::Op::difference,
      {r3d::csg::leaf(box({0, 0, 0}, {2, 2, 2})), r3d::csg::leaf(box({0.5f, 0.5f, -1}, {1.5f, 1.5f, 3}))});
  const std::vector<r3d::csg::Part> parts = r3d::csg::evaluate(difference, diagnostics);
  double v = 0;
  for (const auto& part : parts) v += volume(part.mesh);
  std::printf("difference: %zu part(s), volume %.6f\n", parts.size(), v);
  if (parts.size() != 1 || std::abs(v - 6) > 1e-9) return failed("the difference has volume 6");

  if (argc > 1) {
    // The installed standard library is found next to the installed library.
    const std::string folder = r3d::lang::standard_library_folder();
    const std::string expected =
        std::filesystem::weakly_canonical(std::string(argv[1]) + "/share/render3d/libraries").string();
    std::printf("standard library %s\n", folder.c_str());
    if (folder != expected) return failed(("the standard library is at " + expected).c_str());
    // A .scad scene with CSG and a library module, loaded and rendered.
    const std::string path = std::string(argv[1]) + "/consumer_scene.scad";
    std::ofstream(path) << "use <render3d/gear.scad>\n"
                           "difference() { gear(teeth = 8); cylinder(r = 1, h = 20, center = true); }\n";
    const r3d::LoadResult loaded = r3d::load_scene_file(path, r3d::LoadOptions{}, diagnostics);
    std::printf("gear scene: %zu object(s), %zu warning(s)\n", loaded.scene.objects.size(),
                diagnostics.warnings());
    if (loaded.scene.objects.empty()) return failed("the gear scene makes an object");
    const r3d::RenderResult gear = r3d::render(loaded.scene, opt);
    std::size_t covered = 0;
    for (int y = 0; y < gear.color.height(); ++y)
      for (int x = 0; x < gear.color.width(); ++x) covered += gear.color.at(x, y, 3) > 0;
    std::printf("gear render: %zu of %d pixels covered\n", covered, 64 * 48);
    if (covered < 64 * 48 / 10) return failed("the gear covers a tenth of the image");
  }
  return 0;
}
