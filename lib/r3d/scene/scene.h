// A scene is plain data: objects with materials, an optional camera, lights.
#pragma once

#include "r3d/core/error.h"
#include "r3d/geometry/mesh.h"
#include "r3d/scene/camera.h"
#include "r3d/scene/light.h"
#include "r3d/scene/material.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace r3d {

struct Object {
  std::shared_ptr<const Mesh> mesh;  // world space
  Material material;
  std::string name;
  SourceLoc loc;  // where the object was made, for messages
  // Drawn from both sides, without back-face culling: for surfaces that do not bound a
  // volume (open or inconsistently oriented meshes). Closed meshes are culled.
  bool two_sided = false;
};

struct Scene {
  std::vector<Object> objects;
  std::optional<Camera> camera;  // none: fitted to the objects (SPEC §1)
  std::vector<Light> lights;     // none: the default light
  double axes = 0;               // axes(length): coordinate axes drawn this long; 0 = none

  Bounds bounds() const;
  // The same box, the points taken in chunks on up to `threads` threads (0 = all): a render
  // needs it before anything else, for every frame.
  Bounds bounds(unsigned threads) const;
  // Adds a world-space mesh; two_sided unless it is closed and oriented (closed_oriented).
  Object& add(Mesh mesh, Material material = {}, std::string name = {});
};

}  // namespace r3d
