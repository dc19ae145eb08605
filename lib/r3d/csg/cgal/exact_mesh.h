// The project's own face of CGAL: exact solids and booleans on them. This header includes no
// CGAL; only csg/cgal/*.cpp do (exact_mesh.cpp: corefinement, checks, rounding; nef_boolean.cpp:
// the Nef_polyhedron_3 fallback; coplanar_faces.cpp: results back to the solid's own faces;
// rounded_repair.cpp: the doubles made a clean surface; exact_cut.cpp: sections). Private to the csg module: not API (lib/CMakeLists.txt
// installs every header; excluding csg/cgal/ there would keep CGAL out of the install).
//
// An ExactMesh is a closed solid with coordinates exact rationals (CGAL's EPECK), so chains of
// booleans never round in between; it rounds to double only in to_meshes(). Each face carries
// the integer material id of the input face it came from, through every boolean.
#pragma once

#include "r3d/core/error.h"
#include "r3d/csg/plane_section.h"
#include "r3d/geometry/mesh.h"

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace r3d::csg::cgal {

enum class BoolOp { union_op, intersection, difference };

// Who a solid or an operation came from, for GeometryError messages.
struct Origin {
  std::string name;  // e.g. "sphere", "difference"
  SourceLoc loc;
};

struct Impl;  // defined in exact_mesh_impl.h (CGAL)

class ExactMesh {
 public:
  ExactMesh();
  explicit ExactMesh(std::shared_ptr<const Impl> impl);
  ~ExactMesh();
  ExactMesh(const ExactMesh&);
  ExactMesh& operator=(const ExactMesh&);
  ExactMesh(ExactMesh&&) noexcept;
  ExactMesh& operator=(ExactMesh&&) noexcept;

  bool empty() const;
  std::size_t face_count() const;
  // Bounding box of the exact coordinates (world units), rounded outward to doubles.
  Bounds bounds() const;
  // True when the solid is not a 2-manifold (e.g. two cubes sharing an edge) and so is held
  // as a Nef polyhedron: later booleans with it take the Nef path.
  bool non_manifold() const;

  const std::shared_ptr<const Impl>& impl() const { return impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

struct FromMeshResult {
  ExactMesh solid;
  bool reoriented = false;  // the input was inside out and has been turned outward
};

// Checks and converts a world-space triangle mesh whose faces all get `material`. Throws
// GeometryError naming `origin` when the mesh does not bound a volume: open (boundary edges),
// non-manifold, degenerate triangles or self-intersecting. An inside-out mesh is reoriented.
// valid_by_construction: the mesh cannot cross itself (render3d's own primitives, hulls,
// extrusions), so the self-intersection test, the costliest check, is skipped.
FromMeshResult from_mesh(const Mesh& mesh, int material, const Origin& origin, bool valid_by_construction = false);

// Solids apart from each other (no common point) as one solid, exactly: their surfaces side
// by side. A boolean with it does the work of one boolean with each.
ExactMesh side_by_side(const std::vector<ExactMesh>& apart);

struct BooleanInfo {
  bool used_nef = false;          // corefinement refused (or force_nef): Nef_polyhedron_3 ran
  bool corefine_refused = false;  // corefinement returned false (non-manifold result)
};

// a op b, exact. Corefinement first; when it refuses (a non-manifold result) or force_nef, the
// regularized Nef_polyhedron_3 boolean. CGAL failures become GeometryError naming `origin`.
ExactMesh boolean(const ExactMesh& a, const ExactMesh& b, BoolOp op, bool force_nef, const Origin& origin,
                  BooleanInfo* info = nullptr);

// The solid moved by an affine map, exactly: the matrix's doubles are taken as exact
// rationals, so faces coplanar before stay coplanar. A mirroring map (negative determinant)
// turns the faces back outward. The map must be invertible.
ExactMesh transformed(const ExactMesh& solid, const mat4& m);

// The solid rounded to doubles: one mesh per material id present (vertices shared within
// each), triangles counter-clockwise from outside. A 2-manifold solid gives a closed
// 2-manifold: where rounding made vertices coincide or triangles flat, those are collapsed
// and flipped away (unless that fails; self_intersections then counts what is left).
struct MaterialMesh {
  int material = 0;
  Mesh mesh;
};
struct Rounded {
  std::vector<MaterialMesh> parts;
  // Pairs of triangles that intersect (or degenerate triangles) after rounding to doubles,
  // counted over all parts together; 0 when rounding kept the surface clean.
  std::size_t self_intersections = 0;
};
Rounded to_meshes(const ExactMesh& solid, bool check_self_intersections = true);

// The section of the solid by the plane z = 0 (csg/plane_section.h), computed on the exact
// points and rounded at the end (exact_cut.cpp).
CutPieces cut_z0(const ExactMesh& solid);

// Exact enclosed volume, rounded at the end (world units cubed).
double volume(const ExactMesh& solid);

// Self-intersecting triangle pairs (plus degenerate triangles) of a double mesh, with exact
// predicates; triangles sharing vertices (by exact position) are allowed to touch there.
std::size_t count_self_intersections(const Mesh& mesh);

}  // namespace r3d::csg::cgal
