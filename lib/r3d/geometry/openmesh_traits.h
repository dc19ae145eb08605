// The OpenMesh traits render3d's halfedge views use: double precision points and normals,
// like r3d::Mesh (internal to geometry/ and io/).
#pragma once

#include <OpenMesh/Core/Mesh/Traits.hh>
#include <OpenMesh/Core/System/omstream.hh>

namespace r3d::detail {

// OpenMesh reports refused faces and unreadable files on its own streams (omerr, omlog,
// omout), which write to std::cerr; render3d reports these itself. Switched off once, for
// good, before the first OpenMesh call: nothing is swapped per call, so there is nothing to
// restore when a call throws and no race between threads.
inline void silence_openmesh() {
  [[maybe_unused]] static const bool silenced = [] {
    omerr().disable();
    omlog().disable();
    omout().disable();
    return true;
  }();
}

struct OpenMeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
};

}  // namespace r3d::detail
