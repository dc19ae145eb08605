// Frames (image files of one size) assembled into one animation: a GIF through the OpenImageIO
// plugin, or an animated PNG (APNG) made here from the frames' own PNG data (libpng and
// OpenImageIO write no APNG). Used by `render3d batch --animate N --assemble F`.
#pragma once

#include <string>
#include <vector>

namespace r3d {

// .gif or .png (any case).
bool is_animation_path(const std::string& path);

// Writes `path` (atomically) from `frames`, in order, at `fps` frames a second, looping
// forever. Throws IoError (a frame unreadable, frames of different sizes, no plugin for GIF).
void write_animation(const std::vector<std::string>& frames, const std::string& path, double fps);

}  // namespace r3d
