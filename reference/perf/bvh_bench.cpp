// The ray tracer's BVH build (Embree, through the plugin) for a 1M-triangle sphere, 2 threads:
// prints "bvh_1m <median wall ms> <triangles> <median CPU ms>" over seven builds.
#include "r3d/raytrace/ray_tracer.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

namespace {

using namespace r3d;

// 999,000 triangles: 1000 slices x 500 stacks, shared poles.
Mesh uv_sphere(int slices, int stacks) {
  Mesh m;
  for (int i = 0; i <= stacks; ++i) {
    const double th = kPi * i / stacks;
    for (int j = 0; j < slices; ++j) {
      const double ph = 2.0 * kPi * j / slices;
      m.positions.emplace_back(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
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

}  // namespace

int main() {
  TraceSetup setup;
  setup.width = setup.height = 1;
  setup.threads = 2;
  setup.objects.push_back({std::make_shared<const Mesh>(uv_sphere(1000, 500)), Material{}, true});
  using Clock = std::chrono::steady_clock;
  std::vector<double> ms, cpu_ms;
  for (int run = 0; run < 8; ++run) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    RayTracer tracer(setup);  // converts to floats and builds the BVH
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    cpu_ms.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  // The first build also loads the plugin (Embree, TBB): left out.
  ms.erase(ms.begin());
  cpu_ms.erase(cpu_ms.begin());
  std::sort(ms.begin(), ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  // CPU time (both threads together) tells a loaded machine's result apart from the build's cost.
  std::printf("bvh_1m %.1f %zu %.1f\n", ms[ms.size() / 2], setup.objects[0].mesh->triangles.size(),
              cpu_ms[cpu_ms.size() / 2]);
}
