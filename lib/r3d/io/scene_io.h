// Loading a scene file: mesh files (STL, OBJ, OFF, PLY) become one-object scenes.
#pragma once

#include "r3d/scene/scene.h"

#include <string>
#include <vector>

namespace r3d {

struct LoadResult {
  Scene scene;
  std::vector<std::string> warnings;
};

// Throws IoError for missing or unreadable files, GeometryError for unusable meshes.
LoadResult load_scene_file(const std::string& path);

}  // namespace r3d
