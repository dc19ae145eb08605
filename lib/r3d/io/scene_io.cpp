#include "r3d/io/scene_io.h"

#include "r3d/io/mesh_io.h"

#include <filesystem>

namespace r3d {

LoadResult load_scene_file(const std::string& path) {
  if (!is_mesh_path(path)) {
    if (!std::filesystem::exists(path)) throw IoError("cannot open '" + path + "': no such file");
    throw IoError("cannot read '" + path + "': unknown scene format (use .stl .obj .off .ply)");
  }
  LoadResult r;
  MeshReadInfo info;
  Mesh mesh = read_mesh(path, &info);
  if (info.dropped_faces)
    r.warnings.push_back(path + ": warning: " + std::to_string(info.dropped_faces) +
                         " faces could not be used (non-manifold or degenerate) and were dropped");
  Object& obj = r.scene.add(std::move(mesh), Material{}, std::filesystem::path(path).stem().string());
  obj.loc = SourceLoc{path, 0, 0};
  return r;
}

}  // namespace r3d
