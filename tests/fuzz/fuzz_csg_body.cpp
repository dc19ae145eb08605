// fuzz_csg's body (fuzz_bodies.h): the exact booleans of csg/cgal on small solids the input
// describes. A file of its own, so that the other targets do not link CGAL's booleans through
// it and keep their binaries when it changes.
//
// The input is a little stack program, one byte an instruction:
//   0: push the convex hull of 4-11 points, 1: push a box, both on a half-unit grid of
//   [0, 4]^3, so that coplanar faces, shared edges and touching corners are common;
//   2: move the top solid (translate on the grid, rotate, scale or mirror), exactly;
//   3: combine the top two solids (at most three times an input);
//   4 (a byte that is 4 modulo 8; every other byte b means b % 4, as before 4 was added, so
//   the inputs found before replay as they were): push a polyhedron, 4-11 grid points and
//   4-19 triangles of any of them, as a user may write one: unused points, touching shells,
//   any winding, or no solid at all, which from_mesh must refuse with a GeometryError.
// Each combination computes the union, intersection and difference both by corefinement and
// by Nef polyhedra, and the exact volumes must agree with each other and with the set
// identities; every result must round to a closed, consistently oriented surface (its parts,
// one per material, together), without intersecting triangles where rounding moved nothing.
#include "fuzz_bodies.h"

#include "r3d/core/error.h"
#include "r3d/csg/cgal/exact_mesh.h"
#include "r3d/csg/solids.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace r3d::fuzz {
namespace {

using csg::cgal::BoolOp;
using csg::cgal::ExactMesh;

struct Reader {
  const std::uint8_t* data;
  std::size_t size;
  std::size_t at = 0;
  bool more() const { return at < size; }
  int next() { return at < size ? data[at++] : 0; }
  double grid() { return (next() % 9) * 0.5; }  // 0, 0.5, ..., 4
  // x, then y, then z. Never several reads in one call's arguments: their order is unspecified
  // (GCC read them right to left, clang left to right, so the unit tests replayed other solids
  // than the fuzzer had found).
  vec3 point() {
    vec3 p;
    for (int d = 0; d < 3; ++d) p[d] = grid();
    return p;
  }
};

struct Solid {
  ExactMesh exact;
  double volume = 0;
  bool on_grid = true;  // never rotated: every vertex is exactly a double
};

// Exact volumes rounded once: equal up to a few rounding steps of the largest involved.
bool near(double a, double b, double scale) { return std::abs(a - b) <= 1e-9 * (1 + scale); }

const char* name_of(BoolOp op) {
  return op == BoolOp::union_op ? "union" : op == BoolOp::intersection ? "intersection" : "difference";
}

using VertexSet = std::set<std::array<double, 3>>;

VertexSet vertex_set(const Mesh& mesh) {
  VertexSet out;
  for (const auto& p : mesh.positions) out.insert({p.x, p.y, p.z});
  return out;
}

// The solid rounded to doubles, its parts (one per material) in one mesh.
Mesh rounded(const ExactMesh& solid, const std::string& what) {
  Mesh all;
  if (solid.empty()) return all;
  for (const auto& part : csg::cgal::to_meshes(solid, false).parts) {
    for (const auto& t : part.mesh.triangles)
      for (int k = 0; k < 3; ++k)
        if (t[k] >= part.mesh.positions.size()) bug(what + ": a triangle's vertex index is out of range");
    all.append(part.mesh);
  }
  return all;
}

// A result must close (its parts together, welded). `inputs` are the operands' vertices when
// neither was rotated (all exactly doubles), else null. When the result has no vertex the
// boolean made, rounding moved none (new vertices are rationals of small denominators: none
// rounds onto an input vertex without being it), the double mesh is the exact one, and any
// pair of its triangles that intersect (other than at shared vertices) is a defect of the
// conversion, such as a face that lost a touching corner or edge. Returns whether it was so.
bool check_result(const ExactMesh& solid, const VertexSet* inputs, const std::string& what) {
  const Mesh mesh = rounded(solid, what);
  if (!solid.empty() && !closed_surface(mesh, welded_ids(mesh)))
    bug(what + ": the rounded result is not a closed, oriented surface");
  if (!inputs) return false;
  for (const auto& v : vertex_set(mesh))
    if (!inputs->count(v)) return false;
  const std::size_t n = csg::cgal::count_self_intersections(mesh);
  if (n != 0) bug(what + ": " + std::to_string(n) + " intersecting triangles, with no vertex moved by rounding");
  return true;
}

// Solids take materials 0, 1, 2 in turn, so results mix them (the Nef path finds each
// triangle's material geometrically, corefinement carries it).
Solid push(const Mesh& mesh, int material) {
  const csg::cgal::FromMeshResult r = csg::cgal::from_mesh(mesh, material, {"fuzz solid", {}});
  if (r.reoriented) bug("a convex hull or box came out inside out");
  return {r.solid, csg::cgal::volume(r.solid), true};
}

Mesh box(Reader& in) {
  double lo[3], hi[3];
  for (int d = 0; d < 3; ++d) {
    const double a = in.grid(), b = in.grid();
    lo[d] = std::min(a, b);
    hi[d] = std::max(a, b);
  }
  std::vector<vec3> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back(i & 1 ? hi[0] : lo[0], i & 2 ? hi[1] : lo[1], i & 4 ? hi[2] : lo[2]);
  return csg::convex_hull(corners);  // empty for a flat box
}

Mesh polyhedron(Reader& in) {
  Mesh m;
  m.positions.resize(4 + in.next() % 8);
  for (auto& p : m.positions) p = in.point();
  m.triangles.resize(4 + in.next() % 16);
  for (auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) t[k] = in.next() % m.positions.size();
  return m;
}

// Signed volume of a double mesh (outward triangles count positive).
double mesh_volume(const Mesh& m) {
  double v = 0;
  for (const auto& t : m.triangles)
    v += glm::dot(m.positions[t.x], glm::cross(m.positions[t.y], m.positions[t.z])) / 6;
  return v;
}

// A polyhedron that from_mesh accepts is a solid: positive volume, that of the mesh unless it
// was reoriented, and it rounds to a closed surface.
void push_polyhedron(const Mesh& mesh, int material, std::vector<Solid>& stack) {
  csg::cgal::FromMeshResult r;
  try {
    r = csg::cgal::from_mesh(mesh, material, {"fuzz polyhedron", {}});
  } catch (const GeometryError&) {
    return;  // no solid, and said so
  }
  const double v = csg::cgal::volume(r.solid);
  if (!(v > 0)) bug("an accepted polyhedron has volume " + std::to_string(v));
  if (!r.reoriented && !near(v, mesh_volume(mesh), v))
    bug("an accepted polyhedron's volume " + std::to_string(v) + " is not the mesh's " + std::to_string(mesh_volume(mesh)));
  check_result(r.solid, nullptr, "polyhedron");
  stack.push_back({r.solid, v, true});
}

Mesh hull(Reader& in) {
  std::vector<vec3> points(4 + in.next() % 8);
  for (auto& p : points) p = in.point();
  return csg::convex_hull(points);  // empty when the points span no volume
}

mat4 motion(Reader& in) {
  const int kind = in.next() % 4;
  if (kind == 0) return glm::translate(mat4(1.0), in.point() - vec3(2));
  if (kind == 1) {
    vec3 axis(0.0);
    axis[in.next() % 3] = 1;
    return glm::rotate(mat4(1.0), glm::radians(in.next() * 15.0), axis);  // multiples of 90 degrees are exact
  }
  if (kind == 2) {
    const double sx = 1 + in.next() % 3;
    const double sz = 0.5 + in.next() % 2;
    return glm::scale(mat4(1.0), vec3(sx, 1, sz));
  }
  vec3 mirror(1.0);
  mirror[in.next() % 3] = -1;
  return glm::scale(mat4(1.0), mirror);
}

// a op b both ways; returns the corefinement's result of `keep`.
Solid combine(const Solid& a, const Solid& b, BoolOp keep) {
  const double scale = a.volume + b.volume;
  double volume[3] = {};
  Solid kept;
  VertexSet inputs;
  if (a.on_grid && b.on_grid) {
    inputs = vertex_set(rounded(a.exact, "operand"));
    inputs.merge(vertex_set(rounded(b.exact, "operand")));
  }
  const VertexSet* grid_inputs = a.on_grid && b.on_grid ? &inputs : nullptr;
  for (BoolOp op : {BoolOp::union_op, BoolOp::intersection, BoolOp::difference}) {
    const std::string what = std::string(name_of(op));
    ExactMesh fast, nef;
    try {
      fast = csg::cgal::boolean(a.exact, b.exact, op, false, {what, {}});
      nef = csg::cgal::boolean(a.exact, b.exact, op, true, {what, {}});
    } catch (const Error& e) {
      bug(what + " of two valid solids failed: " + e.formatted());
    }
    const double vf = csg::cgal::volume(fast), vn = csg::cgal::volume(nef);
    if (!near(vf, vn, scale))
      bug(what + ": corefinement's volume " + std::to_string(vf) + ", Nef's " + std::to_string(vn));
    if (vf < -1e-9 * (1 + scale)) bug(what + ": negative volume " + std::to_string(vf));
    const bool exact = check_result(fast, grid_inputs, what + " (corefinement)");
    check_result(nef, grid_inputs, what + " (Nef)");
    volume[int(op)] = vf;
    if (op == keep) kept = {fast, vf, exact};
  }
  const double vu = volume[int(BoolOp::union_op)], vi = volume[int(BoolOp::intersection)],
               vd = volume[int(BoolOp::difference)];
  if (!near(vu + vi, a.volume + b.volume, scale))
    bug("|A u B| + |A n B| = " + std::to_string(vu + vi) + ", |A| + |B| = " + std::to_string(a.volume + b.volume));
  if (!near(vd, a.volume - vi, scale))
    bug("|A - B| = " + std::to_string(vd) + ", |A| - |A n B| = " + std::to_string(a.volume - vi));
  return kept;
}

}  // namespace

void csg_one(const std::uint8_t* data, std::size_t size) {
  Reader in{data, size};
  std::vector<Solid> stack;
  int combinations = 0, pushed = 0;
  while (in.more() && stack.size() < 6) {
    const int byte = in.next();
    const int op = byte % 8 == 4 ? 4 : byte % 4;
    if (op == 4) {
      push_polyhedron(polyhedron(in), pushed++ % 3, stack);
    } else if (op <= 1) {
      const Mesh mesh = op == 0 ? hull(in) : box(in);
      if (!mesh.triangles.empty()) stack.push_back(push(mesh, pushed++ % 3));
    } else if (op == 2 && !stack.empty()) {
      const mat4 m = motion(in);
      Solid& top = stack.back();
      top.exact = csg::cgal::transformed(top.exact, m);
      const double expected = std::abs(glm::determinant(mat3(m))) * top.volume;
      const double moved = csg::cgal::volume(top.exact);
      if (!near(moved, expected, expected)) bug("moving a solid changed its volume by more than the map's determinant");
      top.volume = moved;
      top.on_grid = top.on_grid && glm::determinant(mat3(m)) != 0 && m[0][1] == 0 && m[0][2] == 0 &&
                    m[1][0] == 0 && m[1][2] == 0 && m[2][0] == 0 && m[2][1] == 0;  // no rotation
      check_result(top.exact, nullptr, "moved solid");
    } else if (op == 3 && stack.size() >= 2 && combinations < 3) {
      ++combinations;
      const BoolOp keep = static_cast<BoolOp>(in.next() % 3);
      const Solid b = stack.back();
      stack.pop_back();
      stack.back() = combine(stack.back(), b, keep);
    }
  }
}

}  // namespace r3d::fuzz
