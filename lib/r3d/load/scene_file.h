// From a file to a Scene: mesh files (STL, OBJ, OFF, PLY) and scenes in the language
// (.scad, .r3d: evaluated, then CSG evaluated exactly).
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/csg/evaluate.h"
#include "r3d/lang/interpreter.h"
#include "r3d/scene/scene.h"

#include <string>
#include <vector>

namespace r3d {

struct LoadOptions {
  lang::EvalOptions eval;     // -D overrides, library paths, recursion limit, echo callback
  csg::EvaluateOptions csg;   // progress bar, Nef-only
  // False: evaluate the language only (echo, assert, camera, lights) and make no geometry.
  bool geometry = true;
};

struct LoadResult {
  Scene scene;
  std::vector<std::string> echo;  // "ECHO: ..." lines of a scene file
  // The scene's top level is 2D (drawn flat at z = 0; not a solid to export as a mesh).
  bool two_dimensional = false;
  SourceLoc top_level;  // where that top level was made
  Polygon2d shape;      // that top level's clean shape (for DXF/SVG export)
  // The files read: the mesh file, or a scene file and what it read (lang::EvalResult::files).
  std::vector<std::string> files;

  bool empty() const { return scene.objects.empty() && shape.empty(); }
};

bool is_scene_language_path(const std::string& path);

// Throws IoError (missing or unreadable file), ParseError, EvalError, GeometryError, each with
// its location. Warnings (dropped faces, rounding problems) go to diagnostics, and a scene
// file whose top level makes no geometry warns "Current top level object is empty" (OpenSCAD).
LoadResult load_scene_file(const std::string& path, const LoadOptions& options, Diagnostics& diagnostics);

}  // namespace r3d
