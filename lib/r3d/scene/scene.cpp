#include "r3d/scene/scene.h"

namespace r3d {

Bounds Scene::bounds() const {
  Bounds b;
  for (const auto& o : objects) b.add(o.mesh->bounds());
  return b;
}

Object& Scene::add(Mesh mesh, Material material, std::string name) {
  // Texture seams split vertices of one closed surface.
  const bool closed = closed_oriented(mesh.has_uvs() ? welded(mesh) : mesh);
  objects.push_back({std::make_shared<const Mesh>(std::move(mesh)), material, std::move(name), {}, !closed});
  return objects.back();
}

}  // namespace r3d
