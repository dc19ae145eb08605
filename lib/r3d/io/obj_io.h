// Wavefront OBJ meshes read by our own reader: every number and every face corner is checked
// as it is read (OpenMesh's reader wrote past its arrays on files found by tests/fuzz).
// `v` lines give the vertices, `f` lines the faces (corners v, v/vt, v//vn or v/vt/vn, negative
// numbers counting back from the last one defined), split into fans; `vn` normals are kept when
// every corner names one, `vt` texture coordinates (u, v) likewise: a vertex used with two
// different normals (a hard edge) or coordinates (a texture seam) becomes two vertices.
// `mtllib` and the first `usemtl` name the material whose `map_Kd` is the texture; other
// statements (o, g, s, l, ...) are read past.
#pragma once

#include "r3d/geometry/mesh.h"

#include <string>

namespace r3d {

// Throws IoError with the file and the line that is wrong.
// texture_file: when given, set to the diffuse texture (map_Kd) of the first material the faces
// use, as a path from the working folder, or empty (no mtllib, material or map_Kd, or an
// .mtl file that cannot be read).
Mesh read_obj(const std::string& path, std::string* texture_file = nullptr);

}  // namespace r3d
