// render3d's side of the rasterization benchmark: the same four scenes as llvmpipe_bench.c
// (identical vertices and triangles, camera, light and Blinn-Phong finish), rendered by
// r3d::render at 1920x1080 with back-face culling and depth test, into linear float RGBA or,
// with --srgb8, 8-bit sRGB RGBA (as llvmpipe's RGBA8 target). Prints
// "<scene> <median_ms> <median_cpu_ms>": wall time per frame, and the process's CPU time per
// frame (all threads), which a shared machine's load disturbs less than the wall time.
#include "r3d/image/color.h"
#include "r3d/io/image_io.h"
#include "r3d/render/renderer.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace r3d;
constexpr int kWidth = 1920, kHeight = 1080;

Mesh uv_sphere(int slices, int stacks) {
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double ph = 2.0 * kPi * j / slices;
      // The C side stores floats; round the same way.
      const vec3 p(float(std::sin(th) * std::cos(ph)), float(std::sin(th) * std::sin(ph)), float(std::cos(th)));
      m.positions.push_back(p);
      m.normals.push_back(p);
    }
  }
  for (int i = 0; i < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = i * slices + j, b = i * slices + (j + 1) % slices;
      const std::uint32_t c = (i + 1) * slices + j, d = (i + 1) * slices + (j + 1) % slices;
      if (i != stacks - 1) m.triangles.emplace_back(a, c, d);
      if (i != 0) m.triangles.emplace_back(a, d, b);
    }
  return m;
}

Mesh grid(int nx, int nz) {
  Mesh m;
  const double h = 3.0 * std::tan(radians(22.5)), w = h * kWidth / kHeight;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i <= nx; ++i) {
      m.positions.emplace_back(float(-w + 2.0 * w * i / nx), 0.0, float(-h + 2.0 * h * k / nz));
      m.normals.emplace_back(0, -1, 0);
    }
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i) {
      const std::uint32_t v00 = k * (nx + 1) + i, v10 = v00 + 1, v01 = v00 + nx + 1, v11 = v01 + 1;
      m.triangles.emplace_back(v00, v10, v11);
      m.triangles.emplace_back(v00, v11, v01);
    }
  return m;
}

std::uint64_t fnv1a(const void* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

double cpu_ms() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

Scene make_scene(const std::string& name) {
  Mesh mesh;
  if (name == "sphere_1k") mesh = uv_sphere(32, 16);
  else if (name == "sphere_100k") mesh = uv_sphere(316, 158);
  else if (name == "sphere_1m") mesh = uv_sphere(1000, 500);
  else if (name == "grid_1m") mesh = grid(1000, 500);
  else { std::fprintf(stderr, "unknown scene %s\n", name.c_str()); std::exit(2); }
  Scene s;
  Material m;
  m.color = {0.8f, 0.5f, 0.2f, 1.0f};
  m.ambient = 0.1f; m.diffuse = 0.7f; m.specular = 0.3f; m.shininess = 32.0f;
  m.lighting = Lighting::phong;
  // One-sided like the GL scene (back faces culled), without a topology pass.
  s.objects.push_back({std::make_shared<const Mesh>(std::move(mesh)), m, name, {}, false});
  Camera cam;
  cam.eye = {0, -3, 0};
  cam.center = {0, 0, 0};
  cam.fov = 45;
  cam.near_plane = 0.1;
  cam.far_plane = 100;
  s.camera = cam;
  Light l;
  l.direction = {-1, -1, 1};
  l.shadows = false;  // the GL scene has none (render3d's lights cast shadows by default)
  s.lights = {l};
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 15;
  unsigned threads = 2;
  std::string dump;
  bool srgb8 = false;  // the frame as 8-bit sRGB (RenderOptions::srgb8), llvmpipe's RGBA8 analogue
  std::vector<std::string> scenes;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = unsigned(std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--dump") && i + 1 < argc) dump = argv[++i];
    else if (!std::strcmp(argv[i], "--srgb8")) srgb8 = true;
    else scenes.push_back(argv[i]);
  }
  if (scenes.empty()) scenes = {"sphere_1k", "sphere_100k", "sphere_1m", "grid_1m"};
  RenderOptions opt;
  opt.width = kWidth;
  opt.height = kHeight;
  opt.threads = threads;
  opt.background = {0, 0, 0, 1};
  opt.srgb8 = srgb8;
  for (const auto& name : scenes) {
    const Scene scene = make_scene(name);
    std::vector<double> ms, cpu;
    RenderResult r;
    for (int f = 0; f < 3 + frames; ++f) {
      const double c0 = cpu_ms();
      const auto t0 = std::chrono::steady_clock::now();
      render_into(scene, opt, r);  // the frame buffer is reused, as the GL side reuses its FBO
      const auto t1 = std::chrono::steady_clock::now();
      if (f < 3) continue;
      ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      cpu.push_back(cpu_ms() - c0);
    }
    std::printf("%s %.2f %.2f\n", name.c_str(), median(ms), median(cpu));
    std::fflush(stdout);
    if (!dump.empty()) {
      // Checksums of the frame's bits, to check a change leaves them alone; the 8-bit frame's
      // is the same with --srgb8 as without (there taken from the float frame).
      if (!opt.srgb8) {
        write_image(r.color, dump + "/" + name + ".png");
        std::fprintf(stderr, "%s float frame %016llx\n", name.c_str(),
                     (unsigned long long)fnv1a(r.color.data(), std::size_t(kWidth) * kHeight * 4 * sizeof(float)));
        r.srgb8.resize(std::size_t(kWidth) * kHeight * 4);
        premultiplied_to_srgb8(r.color.data(), std::size_t(kWidth) * kHeight, r.srgb8.data());
      }
      std::fprintf(stderr, "%s 8-bit frame %016llx\n", name.c_str(),
                   (unsigned long long)fnv1a(r.srgb8.data(), r.srgb8.size()));
    }
  }
}
