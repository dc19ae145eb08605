// The OpenMesh traits render3d's halfedge views use: double precision points and normals,
// like r3d::Mesh (internal to geometry/ and io/).
#pragma once

#include <OpenMesh/Core/Mesh/Traits.hh>

namespace r3d::detail {

struct OpenMeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};

}  // namespace r3d::detail
