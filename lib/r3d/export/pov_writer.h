// Writes the POV-Ray 3.7 scene equivalent to a render: the exact triangles as mesh2, the same
// camera, lights and finish (docs/pipeline.md and shared POVRAY.md give the correspondence).
#pragma once

#include "r3d/render/renderer.h"

#include <string>

namespace r3d {

// The scene text for rendering `scene` as `options` would.
std::string pov_scene(const Scene& scene, const RenderOptions& options);

// Writes pov_scene to a file, atomically. Throws IoError.
void write_pov(const Scene& scene, const RenderOptions& options, const std::string& path);

}  // namespace r3d
