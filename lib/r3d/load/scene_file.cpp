#include "r3d/load/scene_file.h"

#include "r3d/csg/evaluate_2d.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/mesh_io.h"

#include <algorithm>
#include <filesystem>

namespace r3d {
namespace {

LoadResult load_mesh_file(const std::string& path, Diagnostics& diagnostics) {
  LoadResult r;
  MeshReadInfo info;
  Mesh mesh = read_mesh(path, &info);
  if (info.dropped_faces)
    diagnostics.warn(std::to_string(info.dropped_faces) +
                         " faces could not be used (non-manifold or degenerate) and were dropped",
                     SourceLoc{path, 0, 0});
  Object& obj = r.scene.add(std::move(mesh), Material{}, std::filesystem::path(path).stem().string());
  obj.loc = SourceLoc{path, 0, 0};
  r.files = {path};
  return r;
}

LoadResult load_language_file(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics) {
  lang::EvalResult eval = lang::evaluate_file(path, options.eval, diagnostics);
  LoadResult r;
  r.echo = std::move(eval.echo);
  r.files = std::move(eval.files);
  r.scene.camera = eval.camera;
  r.scene.lights = std::move(eval.lights);
  r.scene.axes = eval.axes;
  if (!options.geometry) return r;
  if (eval.root && csg::operating_dimension(*eval.root) == 2) {
    r.two_dimensional = true;
    r.top_level = eval.root->loc;
    r.shape = csg::evaluate_2d(eval.root, diagnostics);
  }
  for (auto& part : csg::evaluate(eval.root, diagnostics, options.csg)) {
    if (part.mesh.triangles.empty()) continue;
    Object& obj = r.scene.add(std::move(part.mesh), part.material, part.name);
    obj.loc = part.loc;
  }
  if (r.empty()) diagnostics.warn("Current top level object is empty", SourceLoc{path, 0, 0});
  return r;
}

}  // namespace

bool is_scene_language_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".scad" || ext == ".r3d";
}

LoadResult load_scene_file(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics) {
  if (is_scene_language_path(path)) return load_language_file(path, options, diagnostics);
  if (is_mesh_path(path)) return load_mesh_file(path, diagnostics);
  if (!std::filesystem::exists(path)) throw IoError("cannot open '" + path + "': no such file");
  throw IoError("cannot read '" + path + "': unknown scene format (use .scad .r3d .stl .obj .off .ply)");
}

}  // namespace r3d
