// Vertex normals and topology through OpenMesh's halfedge structure, or, for oriented manifolds
// (which OpenMesh takes whole), through flat half-edges of our own.
#include "r3d/core/cancel.h"
#include "r3d/core/huge_pages.h"
#include "r3d/core/thread_pool.h"
#include "r3d/core/uninit_vector.h"
#include "r3d/geometry/mesh.h"

#include "r3d/geometry/openmesh_traits.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace r3d {
namespace {

using OmMesh = OpenMesh::TriMesh_ArrayKernelT<detail::OpenMeshTraits>;

// Builds the OpenMesh view of the mesh. faces[i] is the OpenMesh face of triangle i, or
// invalid when OpenMesh refused it (a non-manifold edge or vertex, or a repeated index).
OmMesh build(const Mesh& mesh, std::vector<OmMesh::FaceHandle>& faces) {
  detail::silence_openmesh();
  OmMesh om;
  om.reserve(mesh.positions.size(), mesh.triangles.size() * 3 / 2, mesh.triangles.size());
  for (const auto& p : mesh.positions) om.add_vertex(OmMesh::Point(p.x, p.y, p.z));
  faces.resize(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if ((i & 0xFFFF) == 0) check_cancelled();  // millions of faces take seconds
    const auto& t = mesh.triangles[i];
    if (t.x == t.y || t.y == t.z || t.x == t.z) continue;
    faces[i] = om.add_face(OmMesh::VertexHandle(int(t.x)), OmMesh::VertexHandle(int(t.y)),
                           OmMesh::VertexHandle(int(t.z)));
  }
  return om;
}

}  // namespace

MeshTopology analyze_topology(const Mesh& mesh) {
  std::vector<OmMesh::FaceHandle> faces;
  OmMesh om = build(mesh, faces);
  MeshTopology topo;
  for (const auto& f : faces) topo.rejected_faces += !f.is_valid();
  for (const auto& e : om.edges()) topo.boundary_edges += e.is_boundary();
  topo.closed = !mesh.triangles.empty() && topo.rejected_faces == 0 && topo.boundary_edges == 0;
  return topo;
}

namespace {

Mesh normals_by_corner(const Mesh& mesh, double crease_degrees) {
  std::vector<OmMesh::FaceHandle> faces;
  OmMesh om = build(mesh, faces);

  // Area-weighted face normals (the cross product's length is twice the area).
  std::vector<vec3> weighted(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    weighted[i] = glm::cross(mesh.positions[t.y] - mesh.positions[t.x],
                             mesh.positions[t.z] - mesh.positions[t.x]);
  }
  std::vector<int> triangle_of(om.n_faces(), -1);
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (faces[i].is_valid()) triangle_of[faces[i].idx()] = int(i);

  const double cos_crease = std::cos(radians(std::min(crease_degrees, 180.0)));
  auto unit = [](vec3 v) { double l = glm::length(v); return l > 0 ? v / l : v; };
  // Faces on both sides of halfedge h meet smoothly when neither is missing and their
  // dihedral angle is within the crease angle.
  auto smooth_across = [&](OmMesh::HalfedgeHandle h) {
    if (om.is_boundary(om.edge_handle(h))) return false;
    if (crease_degrees >= 180.0) return true;
    vec3 a = unit(weighted[triangle_of[om.face_handle(h).idx()]]);
    vec3 b = unit(weighted[triangle_of[om.opposite_face_handle(h).idx()]]);
    return glm::dot(a, b) >= cos_crease;
  };

  Mesh out;
  out.triangles.resize(mesh.triangles.size());
  // For every corner (halfedge pointing into the vertex), walk the fan of faces around the
  // vertex in both directions until a crease or a boundary, and give the corner the
  // normalised sum of their area-weighted normals. Corners of one smooth fan share a vertex.
  std::vector<int> corner_vertex(om.n_halfedges(), -1);
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    if ((i & 0xFFFF) == 0) check_cancelled();
    if (!faces[i].is_valid()) {
      // A face OpenMesh refused keeps its own flat normal.
      const auto& t = mesh.triangles[i];
      vec3 n = unit(weighted[i]);
      for (int k = 0; k < 3; ++k) {
        out.triangles[i][k] = std::uint32_t(out.positions.size());
        out.positions.push_back(mesh.positions[t[k]]);
        out.normals.push_back(n);
      }
      continue;
    }
    const auto& tri = mesh.triangles[i];
    for (int c = 0; c < 3; ++c) {
      // The halfedge of this face that points into vertex tri[c].
      OmMesh::HalfedgeHandle in;
      for (auto h : om.fh_range(faces[i]))
        if (om.to_vertex_handle(h).idx() == int(tri[c])) in = h;
      if (corner_vertex[in.idx()] < 0) {
        std::vector<OmMesh::HalfedgeHandle> fan{in};
        vec3 sum = weighted[i];
        // Rotate one way: across the edge (in) to the neighbouring face.
        auto h = in;
        bool full_circle = false;
        while (smooth_across(h)) {
          h = om.prev_halfedge_handle(om.opposite_halfedge_handle(h));
          if (h == in) { full_circle = true; break; }
          fan.push_back(h);
          sum += weighted[triangle_of[om.face_handle(h).idx()]];
        }
        // Unless the fan closed, walk the other way too, across the face's outgoing edge (also
        // when the first step was already blocked: h is then still `in`).
        if (!full_circle) {
          h = in;
          for (;;) {
            auto out_edge = om.next_halfedge_handle(h);
            if (!smooth_across(out_edge)) break;
            h = om.opposite_halfedge_handle(out_edge);
            if (h == in) break;
            fan.push_back(h);
            sum += weighted[triangle_of[om.face_handle(h).idx()]];
          }
        }
        const int v = int(out.positions.size());
        out.positions.push_back(mesh.positions[tri[c]]);
        out.normals.push_back(unit(sum));
        for (auto f : fan) corner_vertex[f.idx()] = v;
      }
      out.triangles[i][c] = std::uint32_t(corner_vertex[in.idx()]);
    }
  }
  return out;
}

// normals_by_corner without OpenMesh, for a mesh it adds every face of (an oriented manifold:
// opposite_corners gives its half-edges): the same walks over the same half-edges in the same
// order, so the same vertices, numbers and sums, without building a half-edge mesh (which was
// most of the time: 1M triangles in 0.4 s against 0.1 s).
// Corner h = 3 i + c is the half-edge of triangle i into its corner c.
Mesh normals_by_fans(const Mesh& mesh, const std::vector<std::uint32_t>& opposite, double crease_degrees) {
  const std::size_t n = mesh.triangles.size();
  UninitVector<vec3> weighted;
  reserve_huge(weighted, n);
  weighted.resize(n);
  parallel_ranges(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto& t = mesh.triangles[i];
      weighted[i] = glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]);
    }
  });
  const double cos_crease = std::cos(radians(std::min(crease_degrees, 180.0)));
  auto unit = [](vec3 v) { double l = glm::length(v); return l > 0 ? v / l : v; };
  // Whether the fans go on across each half-edge, decided for all of them at once in
  // parallel: the walk below, serial, then only follows the half-edges (the two unit
  // normals and their dot product per step were most of its time).
  UninitVector<std::uint8_t> smooth;
  reserve_huge(smooth, 3 * n);
  smooth.resize(3 * n);
  parallel_ranges(3 * n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t h = begin; h < end; ++h)
      smooth[h] = opposite[h] != kNoCorner &&
                  (crease_degrees >= 180.0 ||
                   glm::dot(unit(weighted[h / 3]), unit(weighted[opposite[h] / 3])) >= cos_crease);
  });
  auto smooth_across = [&](std::uint32_t h) { return smooth[h] != 0; };
  auto prev = [](std::uint32_t h) { return h - h % 3 + (h % 3 + 2) % 3; };
  auto next = [](std::uint32_t h) { return h - h % 3 + (h % 3 + 1) % 3; };
  Mesh out;
  reserve_huge(out.triangles, n);
  out.triangles.resize(n);
  reserve_huge(out.positions, mesh.positions.size());
  reserve_huge(out.normals, mesh.positions.size());
  UninitVector<std::uint32_t> corner_vertex;
  reserve_huge(corner_vertex, 3 * n);
  corner_vertex.resize(3 * n);
  parallel_ranges(3 * n, [&](std::size_t begin, std::size_t end) {
    std::fill(corner_vertex.begin() + long(begin), corner_vertex.begin() + long(end), kNoCorner);
  });
  std::vector<std::uint32_t> fan;
  for (std::size_t i = 0; i < n; ++i) {
    if ((i & 0xFFFF) == 0) check_cancelled();
    for (std::uint32_t c = 0; c < 3; ++c) {
      const auto in = std::uint32_t(3 * i + c);
      if (corner_vertex[in] == kNoCorner) {
        fan.assign(1, in);
        vec3 sum = weighted[i];
        std::uint32_t h = in;
        bool full_circle = false;
        while (smooth_across(h)) {
          h = prev(opposite[h]);
          if (h == in) { full_circle = true; break; }
          fan.push_back(h);
          sum += weighted[h / 3];
        }
        if (!full_circle) {
          h = in;
          for (;;) {
            const std::uint32_t out_edge = next(h);
            if (!smooth_across(out_edge)) break;
            h = opposite[out_edge];
            if (h == in) break;
            fan.push_back(h);
            sum += weighted[h / 3];
          }
        }
        const auto v = std::uint32_t(out.positions.size());
        out.positions.push_back(mesh.positions[mesh.triangles[i][c]]);
        out.normals.push_back(unit(sum));
        for (std::uint32_t f : fan) corner_vertex[f] = v;
      }
      out.triangles[i][c] = corner_vertex[in];
    }
  }
  return out;
}

Mesh normals_by_corner_of(const Mesh& mesh, double crease_degrees) {
  const std::vector<std::uint32_t> opposite = opposite_corners(mesh);
  if (!opposite.empty()) return normals_by_fans(mesh, opposite, crease_degrees);
  return normals_by_corner(mesh, crease_degrees);
}

}  // namespace

Mesh detail::vertex_normals_through_openmesh(const Mesh& mesh, double crease_degrees) {
  return normals_by_corner(mesh, crease_degrees);
}

Mesh with_vertex_normals(const Mesh& mesh, double crease_degrees) {
  if (!mesh.has_uvs()) return normals_by_corner_of(mesh, crease_degrees);
  // A texture seam splits vertices that are one point of the surface: smooth over it by
  // finding the normals on the surface joined up again, then give each corner its own
  // vertex's position and texture coordinates with the normal found there.
  const std::vector<std::uint32_t> ids = welded_ids(mesh);
  Mesh joined;
  joined.positions.resize(mesh.positions.size());
  for (std::size_t v = 0; v < ids.size(); ++v) joined.positions[ids[v]] = mesh.positions[v];
  std::uint32_t distinct = 0;
  for (std::uint32_t id : ids) distinct = std::max(distinct, id + 1);
  joined.positions.resize(distinct);
  joined.triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) joined.triangles.emplace_back(ids[t.x], ids[t.y], ids[t.z]);
  const Mesh smooth = normals_by_corner_of(joined, crease_degrees);
  Mesh out;
  out.triangles.resize(mesh.triangles.size());
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> vertex_of;  // (vertex, normal vertex)
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const std::uint32_t v = mesh.triangles[i][c], nv = smooth.triangles[i][c];
      auto [it, added] = vertex_of.try_emplace({v, nv}, std::uint32_t(out.positions.size()));
      if (added) {
        out.positions.push_back(mesh.positions[v]);
        out.uvs.push_back(mesh.uvs[v]);
        out.normals.push_back(smooth.normals[nv]);
      }
      out.triangles[i][c] = it->second;
    }
  return out;
}

}  // namespace r3d
