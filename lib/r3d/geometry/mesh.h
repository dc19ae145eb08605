// The triangle mesh every module exchanges: flat arrays, world units.
#pragma once

#include "r3d/math/types.h"

#include <string>
#include <vector>

namespace r3d {

struct Mesh {
  std::vector<vec3> positions;
  // Unit vertex normals, one per position, or empty when the mesh carries none.
  std::vector<vec3> normals;
  // Texture coordinates (u, v), one per position, or empty: u to the right and v up the
  // image, as OBJ's vt and PLY's u,v (so v = 0 is the image's bottom row).
  std::vector<vec2> uvs;
  // Counter-clockwise seen from outside (right-handed), indices into positions.
  std::vector<uvec3> triangles;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return triangles.size(); }
  bool has_normals() const { return !normals.empty() && normals.size() == positions.size(); }
  bool has_uvs() const { return !uvs.empty() && uvs.size() == positions.size(); }
  Bounds bounds() const;
  // Applies an affine transform to positions and (inverse-transpose) normals.
  void transform(const mat4& m);
  // Appends another mesh (normals and texture coordinates are kept when both have them).
  void append(const Mesh& other);
  // Unit normal of triangle t from its positions (zero for a degenerate triangle).
  vec3 face_normal(std::size_t t) const;
};

// Topological facts OpenMesh tells us about a mesh.
struct MeshTopology {
  bool closed = false;       // every edge has two faces and the surface is oriented
  std::size_t boundary_edges = 0;
  std::size_t rejected_faces = 0;  // faces OpenMesh could not add (non-manifold, degenerate)
};

MeshTopology analyze_topology(const Mesh& mesh);

// One id per vertex, equal for vertices at the same position (-0 and +0 alike): the surface
// of a mesh whose vertices were split (for hard-edged normals, per face) joined up again.
std::vector<std::uint32_t> welded_ids(const Mesh& mesh);

// The surface with the vertices at one position joined (welded_ids), without normals and
// texture coordinates: a mesh split at texture seams made whole again, as booleans need it.
Mesh welded(const Mesh& mesh);

// The mesh without texture coordinates, vertices that then differ in nothing (position and
// normal) joined, in the order of their first use: what a mesh split at texture seams was
// before (an OBJ's vertices in the file's order), for drawing it untextured.
Mesh without_uvs(const Mesh& mesh);

// Whether every edge between the vertices' ids (welded_ids, or the indices themselves when
// `ids` is empty) is met as often in one direction as in the other, triangles degenerate
// under the ids left out: a closed, consistently oriented surface. False for no triangles.
bool closed_surface(const Mesh& mesh, const std::vector<std::uint32_t>& ids = {});

// Whether every edge is used exactly once in each direction and no triangle is degenerate:
// closed and consistently oriented, with no edge shared by more than two faces (what
// analyze_topology calls closed, but vertices where two sheets only touch are allowed). No
// half-edge mesh is built: this is what Scene::add decides back-face culling by.
bool closed_oriented(const Mesh& mesh);

// Whether the mesh is an oriented manifold, closed or not: every edge used at most once in each
// direction, no triangle degenerate, and the triangles around each vertex one fan (a disk, or
// a half-disk at a boundary). OpenMesh adds every face of such a mesh, in any order.
bool manifold_oriented(const Mesh& mesh);

// For a mesh that is manifold_oriented, the half-edge structure as flat corners: corner
// 3 i + c stands for the edge of triangle i that leads into its corner c (from corner c - 1);
// opposite[3 i + c] is the corner whose edge is the same edge the other way, or kNoCorner at a
// boundary. Empty for any other mesh.
constexpr std::uint32_t kNoCorner = 0xFFFFFFFFu;
std::vector<std::uint32_t> opposite_corners(const Mesh& mesh);

// The connected pieces of a mesh, joined through shared vertex ids (`ids`: welded_ids, or the
// indices themselves when empty), in the order of their first triangles; each piece keeps its
// vertices' normals.
std::vector<Mesh> connected_pieces(const Mesh& mesh, const std::vector<std::uint32_t>& ids = {});

// Returns the mesh with area-weighted vertex normals computed through OpenMesh's halfedge
// structure. Around each vertex, faces meeting across an edge whose dihedral angle exceeds
// crease_degrees get separate normals (the vertex is split). crease_degrees >= 180 never splits;
// 0 gives one normal per face (flat).
Mesh with_vertex_normals(const Mesh& mesh, double crease_degrees = 30.0);

namespace detail {
// with_vertex_normals of a mesh without texture coordinates, always through OpenMesh's
// half-edge mesh: what the flat half-edges of an oriented manifold must give (tests compare).
Mesh vertex_normals_through_openmesh(const Mesh& mesh, double crease_degrees);
}  // namespace detail

}  // namespace r3d
