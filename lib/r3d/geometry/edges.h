// Which triangle edges a line drawing shows.
#pragma once

#include "r3d/geometry/mesh.h"

#include <cstdint>
#include <vector>

namespace r3d {

// Per triangle, bit i set when edge (v[i], v[i+1]) is a feature: a boundary, an edge with
// more than two faces, or one whose faces meet at more than `angle_degrees`. Edges inside a
// flat region (the diagonal of a quad) are not features.
std::vector<std::uint8_t> feature_edges(const Mesh& mesh, double angle_degrees);

}  // namespace r3d
