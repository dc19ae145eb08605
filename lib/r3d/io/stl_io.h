// Binary STL read by our own reader, in parallel: the triangle soup welded where corners have
// the same coordinates (as floats, -0 as 0), vertices in the order of their first corner, the
// mesh OpenMesh's STL reader makes (which welds through a std::map, 3 s for 1M triangles).
#pragma once

#include "r3d/geometry/mesh.h"

#include <optional>
#include <string>

namespace r3d {

// The welded mesh of a whole binary STL file (size 84 + 50 n, a header not starting with
// "solid"), without its degenerate triangles (counted in `degenerate`); nullopt for any other
// file, and for meshes OpenMesh would read otherwise: not finite, or not an oriented manifold
// (OpenMesh then gives faces of their own vertices), which the caller reads through OpenMesh.
std::optional<Mesh> read_binary_stl(const std::string& path, std::size_t& degenerate);

}  // namespace r3d
