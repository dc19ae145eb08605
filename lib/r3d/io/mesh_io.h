// Mesh files: OBJ, OFF, PLY and binary STL of oriented manifolds by our own readers, other
// STL through OpenMesh; written directly (STL, OFF) or through OpenMesh (OBJ, PLY).
#pragma once

#include "r3d/geometry/mesh.h"

#include <string>

namespace r3d {

struct MeshReadInfo {
  std::size_t dropped_faces = 0;  // faces the reader could not use (non-manifold, degenerate)
  std::string texture_file;       // OBJ: its material's map_Kd (obj_io.h), else empty
};

// Reads a mesh, triangulating polygons as fans; keeps the file's vertex normals and texture
// coordinates (OBJ vt, PLY u,v or s,t) when it has them. Throws IoError when the file is missing or unreadable, GeometryError when it has no
// faces.
Mesh read_mesh(const std::string& path, MeshReadInfo* info = nullptr);

// Writes a mesh (STL binary, OBJ, OFF, PLY by extension); the file appears only when complete.
void write_mesh(const Mesh& mesh, const std::string& path);

bool is_mesh_path(const std::string& path);

namespace detail {
// An STL file read by OpenMesh, whatever it holds: what io/stl_io.cpp's reader must give for
// the files it takes (tests compare).
Mesh read_stl_through_openmesh(const std::string& path, MeshReadInfo* info = nullptr);
}  // namespace detail

}  // namespace r3d
