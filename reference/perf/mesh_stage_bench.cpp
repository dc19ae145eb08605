// The stages of `render3d render MESH -o x.png --imgsize 1920,1080` timed in one process
// (docs/performance.md, "Mesh files"): read_mesh, Scene::add (the culling decision), render,
// and the PNG written; the median of `runs` runs of each, wall and process CPU, in ms.
//     mesh_stage_bench FILE [runs] [threads]
#include "r3d/io/image_io.h"
#include "r3d/io/mesh_io.h"
#include "r3d/render/renderer.h"
#include "r3d/scene/scene.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace {

struct Clock {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t cpu = std::clock();
  void lap(std::vector<double>& wall_ms, std::vector<double>& cpu_ms) {
    const auto w = std::chrono::steady_clock::now();
    const std::clock_t c = std::clock();
    wall_ms.push_back(std::chrono::duration<double, std::milli>(w - wall).count());
    cpu_ms.push_back(1000.0 * double(c - cpu) / CLOCKS_PER_SEC);
    wall = w, cpu = c;
  }
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: mesh_stage_bench FILE [runs] [threads]\n");
    return 2;
  }
  const int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  r3d::RenderOptions options;
  options.width = 1920, options.height = 1080;
  options.threads = argc > 3 ? unsigned(std::atoi(argv[3])) : 0;
  const char* stages[] = {"read_mesh", "Scene::add", "render", "write PNG", "free"};
  std::vector<std::vector<double>> wall(5), cpu(5);
  for (int i = 0; i < runs; ++i) {
    Clock clock;
    {
      r3d::Mesh mesh = r3d::read_mesh(argv[1]);
      clock.lap(wall[0], cpu[0]);
      r3d::Scene scene;
      scene.add(std::move(mesh), r3d::Material{}, "mesh");
      clock.lap(wall[1], cpu[1]);
      const r3d::RenderResult result = r3d::render(scene, options);
      clock.lap(wall[2], cpu[2]);
      r3d::write_image(result.color, "/tmp/mesh_stage_bench.png");
      clock.lap(wall[3], cpu[3]);
    }
    clock.lap(wall[4], cpu[4]);
  }
  std::printf("| stage | wall ms | CPU ms |\n|---|---|---|\n");
  for (int s = 0; s < 5; ++s) std::printf("| %s | %.1f | %.1f |\n", stages[s], median(wall[s]), median(cpu[s]));
  return 0;
}
