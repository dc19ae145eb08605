// Text as flat triangles, for labels drawn in a 3D view (the coordinate axes' X, Y and Z);
// text() in the language makes 2D shapes instead (text_shape.h, then csg/).
#pragma once

#include "r3d/geometry/mesh.h"

#include <string>

namespace r3d::text {

// The union of text's glyphs in the default font, triangulated at z = 0 (counter-clockwise
// seen from +z), capital height about 1, centred on the origin. Throws r3d::Error when no
// font can be loaded.
Mesh label_mesh(const std::string& text);

}  // namespace r3d::text
