#include "r3d/scene/scene.h"

#include "r3d/core/thread_pool.h"

#include <algorithm>

namespace r3d {

Bounds Scene::bounds() const {
  Bounds b;
  for (const auto& o : objects) b.add(o.mesh->bounds());
  return b;
}

Bounds Scene::bounds(unsigned threads) const {
  constexpr std::size_t kChunk = 65536;
  struct Span { const std::vector<vec3>* points; std::size_t begin, end; };
  std::vector<Span> spans;
  for (const auto& o : objects)
    for (std::size_t i = 0; i < o.mesh->positions.size(); i += kChunk)
      spans.push_back({&o.mesh->positions, i, std::min(o.mesh->positions.size(), i + kChunk)});
  std::vector<Bounds> parts(spans.size());
  parallel_for(spans.size(), threads, [&](std::size_t k) {
    for (std::size_t i = spans[k].begin; i < spans[k].end; ++i) parts[k].add((*spans[k].points)[i]);
  });
  // Minimum and maximum do not depend on the grouping: the box bounds() gives, exactly.
  Bounds b;
  for (const auto& part : parts) b.add(part);
  return b;
}

Object& Scene::add(Mesh mesh, Material material, std::string name) {
  const bool closed = closed_oriented(mesh);
  objects.push_back({std::make_shared<const Mesh>(std::move(mesh)), material, std::move(name), {}, !closed});
  return objects.back();
}

}  // namespace r3d
