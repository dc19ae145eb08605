// The CSG benchmark's library side: two $fn=100 spheres (about 10k triangles each), union,
// intersection and difference, timed through csg::evaluate with the corefinement fast path and
// with the Nef-only path. Prints "<op> <corefine_ms> <nef_ms> <triangles>".
#include "r3d/csg/evaluate.h"
#include "r3d/modeling/primitives.h"

#include <glm/gtc/matrix_transform.hpp>

#include <chrono>
#include <cstdio>

int main() {
  using namespace r3d;
  Resolution res;
  res.fn = 100;
  const csg::NodePtr a = csg::leaf(make_sphere(1.0, res), {}, "sphere");
  const csg::NodePtr b = csg::transformed(csg::leaf(make_sphere(1.0, res), {}, "sphere"),
                                          glm::translate(mat4(1.0), vec3(0.5, 0.3, 0.2)));
  const std::pair<const char*, csg::Op> ops[] = {
      {"union", csg::Op::union_op}, {"intersection", csg::Op::intersection}, {"difference", csg::Op::difference}};
  for (const auto& [name, op] : ops) {
    const csg::NodePtr root = csg::make(op, {a, b});
    double ms[2];
    std::size_t tris = 0;
    for (int nef = 0; nef < 2; ++nef) {
      Diagnostics d;
      csg::EvaluateOptions o;
      o.force_nef = nef;
      const auto t0 = std::chrono::steady_clock::now();
      const auto parts = csg::evaluate(root, d, o);
      ms[nef] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if (!nef) for (const auto& p : parts) tris += p.mesh.triangles.size();
    }
    std::printf("%s %.1f %.1f %zu\n", name, ms[0], ms[1], tris);
  }
}
