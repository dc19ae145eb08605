// CGAL types behind ExactMesh. Included only by csg/cgal/*.cpp (never by a header outside).
#pragma once

#include "r3d/csg/cgal/exact_mesh.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace r3d::csg::cgal {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Point = Kernel::Point_3;
using SurfaceMesh = CGAL::Surface_mesh<Point>;
using FaceIndex = SurfaceMesh::Face_index;
using MaterialMap = SurfaceMesh::Property_map<FaceIndex, int>;

// Name of the per-face property holding the material id.
inline constexpr const char* kMaterialProperty = "f:r3d_material";
// Name of the per-face property corefinement's result carries until its faces are merged:
// the input triangle each face lies in (a number per triangle of both operands; -1 unknown).
// Faces of one input triangle are coplanar without an exact test.
inline constexpr const char* kSourceFaceProperty = "f:r3d_source_face";
using SourceFaceMap = SurfaceMesh::Property_map<FaceIndex, std::int64_t>;

// A triangle of an exact soup, counter-clockwise from outside, with its material id.
struct SoupTriangle {
  std::array<std::uint32_t, 3> v;
  int material;
};

// The Nef_polyhedron_3 of a solid (defined in nef_boolean.cpp).
struct NefHolder;

struct Impl {
  // Manifold form: a closed, outward oriented triangle mesh with the material property.
  // Corefinement works on this form.
  bool manifold = true;
  SurfaceMesh sm;
  // Non-manifold form (only results of the Nef path): the boundary as an exact triangle soup,
  // vertices shared by exact position, outward oriented.
  std::vector<Point> points;
  std::vector<SoupTriangle> triangles;
  // The Nef polyhedron: always set for the non-manifold form; for the manifold form a cache
  // built on first use by the Nef path.
  mutable std::shared_ptr<NefHolder> nef;
  Bounds bounds;
  std::size_t face_count = 0;
};

// The material property of a mesh (adds it, default 0, when missing).
MaterialMap material_map(SurfaceMesh& sm);
// The source-face property of a mesh (adds it, default -1, when missing).
SourceFaceMap source_face_map(SurfaceMesh& sm);

// Merges edge-connected coplanar faces of one material into the flat polygons they form,
// drops the vertices the solid does not need (inside a polygon, or in the middle of a straight
// edge) and triangulates each polygon again from its boundary (coplanar_faces.cpp). Exact:
// the solid is unchanged, only fewer triangles describe it. False (mesh untouched) when
// there was nothing to merge.
bool merge_coplanar_faces(SurfaceMesh& sm);

// A closed solid's surface rounded to doubles (vertex i at points[i]), snapped clean where
// rounding left vertices at one point, triangles without a normal or (`crossing`, which the
// caller counted) triangles through one another (rounded_repair.cpp). Where solids touch at an
// edge or a vertex, each keeps its own copy of it. True when it changed the soup into a clean
// one; false (input untouched) when there was nothing to do or the repair could not finish
// cleanly.
bool repair_rounded(std::vector<vec3>& points, std::vector<SoupTriangle>& triangles, bool crossing);

// The triangles of either form as one soup (vertex indices into `points`).
void collect_soup(const Impl& m, std::vector<Point>& points, std::vector<SoupTriangle>& triangles);

// The regularized Nef boolean (nef_boolean.cpp). The result is the boundary of the marked
// volumes as an exact soup, vertices welded by exact position, each triangle with the material
// of the input face it lies in; `nef` receives the Nef polyhedron of the result.
struct NefResult {
  std::vector<Point> points;
  std::vector<SoupTriangle> triangles;
  std::shared_ptr<NefHolder> nef;
};
NefResult nef_boolean(const Impl& a, const Impl& b, BoolOp op);

// The shells of a closed mesh that is not a 2-manifold because shells touch one another at
// edges or vertices (touching_shells.cpp): triangle indices, each shell a closed 2-manifold
// on its own, wound consistently (polys is rewound where it was not). Otherwise `problem`
// says what is wrong with the mesh.
struct TouchingShells {
  std::vector<std::vector<std::size_t>> shells;
  std::string problem;
};
TouchingShells touching_shells(const std::vector<Point>& points, std::vector<std::array<std::size_t, 3>>& polys);

// The solid the shells bound (nef_boolean.cpp): inside where an odd number of them enclose,
// regularized, so shells that touch make one solid. Shells are triangle indices, each a
// closed 2-manifold; the triangles share one material.
NefResult nef_of_shells(const std::vector<Point>& points, const std::vector<SoupTriangle>& triangles,
                        const std::vector<std::vector<std::size_t>>& shells);

// The Nef polyhedron moved by an affine map (nef_boolean.cpp).
std::shared_ptr<NefHolder> transformed_nef(const NefHolder& n, const Kernel::Aff_transformation_3& t);

}  // namespace r3d::csg::cgal
