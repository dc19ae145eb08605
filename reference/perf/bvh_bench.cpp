// The ray tracer's BVH build (Embree, through the plugin) for a 1M-triangle sphere, 2 threads:
// prints "bvh_1m <median wall ms> <triangles> <median CPU ms>" over seven builds with the
// default rule (BvhBuild::automatic: Morton's), then the same for each builder and the time to trace a
// 1920 x 1080 frame of the sphere (camera rays and a shadow ray per hit) on its BVH:
// "bvh_1m_<fast|thorough> <build wall ms> <triangles> <build CPU ms> <trace wall ms> <trace CPU ms>".
#include "r3d/raytrace/ray_tracer.h"

#include <glm/gtc/matrix_transform.hpp>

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

struct Times {
  double wall = 0, cpu = 0;  // medians, ms
};

template <class F>
Times median_of(int runs, F&& f) {
  using Clock = std::chrono::steady_clock;
  std::vector<double> ms, cpu_ms;
  for (int run = 0; run < runs; ++run) {
    const auto t0 = Clock::now();
    const std::clock_t c0 = std::clock();
    f();
    ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
    cpu_ms.push_back(1000.0 * double(std::clock() - c0) / CLOCKS_PER_SEC);
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  return {ms[ms.size() / 2], cpu_ms[cpu_ms.size() / 2]};
}

int main() {
  TraceSetup setup;
  setup.width = 1920;
  setup.height = 1080;
  setup.threads = 2;
  setup.objects.push_back({std::make_shared<const Mesh>(uv_sphere(1000, 500)), Material{}, true});
  const std::size_t triangles = setup.objects[0].mesh->triangles.size();
  // The sphere seen from 3 radii, lit by a shadowing light from the side.
  const glm::dvec3 eye(0, -3, 1);
  setup.world_to_clip = glm::perspective(radians(40.0), 1920.0 / 1080.0, 0.5, 10.0) *
                        glm::lookAt(eye, glm::dvec3(0), glm::dvec3(0, 0, 1));
  setup.eye = glm::vec3(eye);
  setup.forward = glm::normalize(-glm::vec3(eye));
  TraceLight light;
  light.light.direction = glm::normalize(glm::vec3(-1, -1, 1));
  light.light.shadows = true;
  setup.lights = {light};
  { RayTracer warm(setup); }  // the first build also loads the plugin (Embree, TBB): left out
  // CPU time (both threads together) tells a loaded machine's result apart from the build's cost.
  const Times automatic = median_of(7, [&] { RayTracer tracer(setup); });  // floats and the BVH
  std::printf("bvh_1m %.1f %zu %.1f\n", automatic.wall, triangles, automatic.cpu);
  for (BvhBuild b : {BvhBuild::fast, BvhBuild::thorough}) {
    setup.bvh = b;
    const Times build = median_of(7, [&] { RayTracer tracer(setup); });
    RayTracer tracer(setup);
    Image color(setup.width, setup.height, 4);
    const Times trace = median_of(3, [&] { tracer.trace_rows(0, setup.height, {&color}, setup.threads); });
    std::printf("bvh_1m_%s %.1f %zu %.1f %.1f %.1f\n", b == BvhBuild::fast ? "fast" : "thorough", build.wall,
                triangles, build.cpu, trace.wall, trace.cpu);
  }
}
