// Input meshes whose shells touch: the closed surfaces of solids that share an edge or a
// vertex (two squares extruded to one edge, tangent circles extruded, cubes meeting at a
// corner) in one mesh. Such a mesh is not a 2-manifold, but each shell is.
#include "r3d/csg/cgal/exact_mesh_impl.h"

#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <map>
#include <numeric>
#include <string>
#include <utility>

namespace r3d::csg::cgal {

namespace PMP = CGAL::Polygon_mesh_processing;

// The shells are the sets of triangles connected across edges that have exactly two
// triangles: an edge of more (where shells touch) joins none of them, and a vertex where
// shells touch joins nothing by itself. Each shell must be a closed 2-manifold on its own.
TouchingShells touching_shells(const std::vector<Point>& points, std::vector<std::array<std::size_t, 3>>& polys) {
  TouchingShells out;
  std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> edges;  // -> triangles
  for (std::size_t t = 0; t < polys.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const std::size_t a = polys[t][k], b = polys[t][(k + 1) % 3];
      edges[std::minmax(a, b)].push_back(t);
    }
  std::size_t border = 0;
  for (const auto& [edge, tris] : edges) border += tris.size() == 1;
  if (border) {
    out.problem = "the mesh is not closed (" + std::to_string(border) + " edge" + (border == 1 ? " has" : "s have") +
                  " a triangle on one side only)";
    return out;
  }
  std::vector<std::size_t> parent(polys.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [edge, tris] : edges)
    if (tris.size() == 2) parent[find(tris[1])] = find(tris[0]);
  std::map<std::size_t, std::size_t> shell_of;  // root -> shell, in order of first triangle
  for (std::size_t t = 0; t < polys.size(); ++t) {
    auto [it, added] = shell_of.emplace(find(t), out.shells.size());
    if (added) out.shells.emplace_back();
    out.shells[it->second].push_back(t);
  }

  for (const auto& shell : out.shells) {
    // The shell alone, its vertices numbered from 0.
    std::map<std::size_t, std::size_t> local;
    std::vector<Point> pts;
    std::vector<std::array<std::size_t, 3>> tris;
    for (std::size_t t : shell) {
      std::array<std::size_t, 3> tri;
      for (int k = 0; k < 3; ++k) {
        auto [it, added] = local.emplace(polys[t][k], pts.size());
        if (added) pts.push_back(points[polys[t][k]]);
        tri[k] = it->second;
      }
      tris.push_back(tri);
    }
    if (!PMP::is_polygon_soup_a_polygon_mesh(tris)) {
      // Its winding can be made consistent, as for a whole mesh; a shell that meets itself
      // at an edge or a vertex cannot be split this way.
      if (!PMP::orient_polygon_soup(pts, tris) || !PMP::is_polygon_soup_a_polygon_mesh(tris)) {
        out.problem = "the mesh is not a 2-manifold (a surface meets itself at an edge or a vertex)";
        return out;
      }
      std::vector<std::size_t> global(pts.size());
      for (const auto& [g, l] : local) global[l] = g;
      for (std::size_t i = 0; i < shell.size(); ++i)
        for (int k = 0; k < 3; ++k) polys[shell[i]][k] = global[tris[i][k]];
    }
    SurfaceMesh sm;
    PMP::polygon_soup_to_polygon_mesh(pts, tris, sm);
    if (!CGAL::is_closed(sm)) {
      out.problem = "the mesh is not a 2-manifold (an edge has more than two triangles, and the surfaces meeting "
                    "there are not each closed: a repeated triangle?)";
      return out;
    }
  }
  return out;
}

}  // namespace r3d::csg::cgal
