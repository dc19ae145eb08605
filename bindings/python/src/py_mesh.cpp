// render3d.Mesh: the flat triangle arrays every module exchanges, from and to numpy.
#include "common.h"

#include "r3d/geometry/mesh.h"
#include "r3d/io/mesh_io.h"

#include <cmath>
#include <memory>

namespace r3d::py_bind {
namespace {

using MeshPtr = std::shared_ptr<Mesh>;

std::string dtype_name(const py::array& a) { return std::string(py::str(a.dtype())); }

// numpy.asarray(value) as a 2-D (N, 3) numeric array, or a ValueError naming `what`.
py::array as_rows3(py::handle value, const char* what, const char* rows_name) {
  py::array a;
  try {
    a = py::module_::import("numpy").attr("asarray")(value);
  } catch (const py::error_already_set& e) {
    std::string msg(what);
    msg += ": cannot read as an array of numbers (";
    msg += py::str(e.value()).cast<std::string>();
    msg += ")";
    throw UsageError(msg);
  }
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw UsageError(std::string(what) + ": expected numbers, got dtype " + dtype_name(a));
  if (a.ndim() != 2 || a.shape(1) != 3) {
    std::string shape = "(";
    for (py::ssize_t i = 0; i < a.ndim(); ++i) shape += (i ? ", " : "") + std::to_string(a.shape(i));
    if (a.ndim() == 1) shape += ",";
    throw UsageError(std::string(what) + ": expected shape (" + rows_name + ", 3), got " + shape + ")");
  }
  return a;
}

std::vector<vec3> to_points(py::handle value, const char* what) {
  const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(as_rows3(value, what, "N"));
  const std::size_t n = std::size_t(a.shape(0));
  const double* p = a.data();
  std::vector<vec3> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(p[3 * i]) || !std::isfinite(p[3 * i + 1]) || !std::isfinite(p[3 * i + 2]))
      throw UsageError(std::string(what) + ": row " + std::to_string(i) + " is not finite (" + std::to_string(p[3 * i]) +
                       ", " + std::to_string(p[3 * i + 1]) + ", " + std::to_string(p[3 * i + 2]) + ")");
    out[i] = vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]);
  }
  return out;
}

std::vector<uvec3> to_triangles(py::handle value, std::size_t vertex_count) {
  py::array raw = as_rows3(value, "faces", "M");
  if (raw.dtype().kind() == 'f') {
    // Whole numbers stored as floats are fine; anything else is a mistake.
    const auto f = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(raw);
    for (py::ssize_t i = 0; i < f.size(); ++i)
      if (f.data()[i] != std::floor(f.data()[i]))
        throw UsageError("faces: expected integer vertex indices, got " + std::to_string(f.data()[i]) + " in face " +
                         std::to_string(i / 3));
  }
  const auto a = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(raw);
  const std::size_t m = std::size_t(a.shape(0));
  const long long* p = a.data();
  std::vector<uvec3> out(m);
  for (std::size_t t = 0; t < m; ++t) {
    for (int k = 0; k < 3; ++k) {
      const long long v = p[3 * t + k];
      if (v < 0 || std::size_t(v) >= vertex_count)
        throw UsageError("faces: face " + std::to_string(t) + " has vertex index " + std::to_string(v) +
                         ", outside 0.." + (vertex_count ? std::to_string(vertex_count - 1) : std::string("(no vertices)")));
    }
    out[t] = uvec3(std::uint32_t(p[3 * t]), std::uint32_t(p[3 * t + 1]), std::uint32_t(p[3 * t + 2]));
  }
  return out;
}

py::object bounds_tuple(const Bounds& b) {
  if (b.empty()) return py::none();
  return py::make_tuple(to_tuple(b.min), to_tuple(b.max));
}

}  // namespace

void declare_mesh(py::module_& m) {
  py::class_<Mesh, MeshPtr>(m, "Mesh", R"doc(
A triangle mesh in world units: vertices (N, 3), faces (M, 3) indices into the vertices,
counter-clockwise seen from outside (right-handed), optional unit vertex normals (N, 3).
Meshes are immutable: the array properties are read-only zero-copy numpy views.)doc")
      .def(py::init([](py::handle vertices, py::handle faces, py::handle normals, py::handle uvs) {
             auto mesh = std::make_shared<Mesh>();
             mesh->positions = to_points(vertices, "vertices");
             mesh->triangles = to_triangles(faces, mesh->positions.size());
             if (!normals.is_none()) {
               mesh->normals = to_points(normals, "normals");
               if (mesh->normals.size() != mesh->positions.size())
                 throw UsageError("normals: expected one per vertex (" + std::to_string(mesh->positions.size()) +
                                  "), got " + std::to_string(mesh->normals.size()));
             }
             if (!uvs.is_none()) {
               const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(
                   py::module_::import("numpy").attr("asarray")(uvs, "float64"));
               if (!a || a.ndim() != 2 || a.shape(1) != 2 || std::size_t(a.shape(0)) != mesh->positions.size())
                 throw UsageError("uvs: expected shape (" + std::to_string(mesh->positions.size()) +
                                  ", 2), one (u, v) per vertex");
               mesh->uvs.resize(mesh->positions.size());
               for (std::size_t i = 0; i < mesh->uvs.size(); ++i) {
                 mesh->uvs[i] = vec2(a.data()[2 * i], a.data()[2 * i + 1]);
                 if (!std::isfinite(mesh->uvs[i].x) || !std::isfinite(mesh->uvs[i].y))
                   throw UsageError("uvs: row " + std::to_string(i) + " is not finite");
               }
             }
             return mesh;
           }),
           py::arg("vertices"), py::arg("faces"), py::arg("normals") = py::none(), py::arg("uvs") = py::none(), R"doc(
vertices: (N, 3) array-like of numbers (any float or integer dtype), world units, finite.
faces: (M, 3) array-like of integer indices in 0..N-1, counter-clockwise seen from outside.
normals: optional (N, 3) unit vertex normals. uvs: optional (N, 2) texture coordinates (u to
the right, v up the image) for Texture(mapping='uv'). Raises ValueError on wrong shapes, dtypes,
non-finite values or out-of-range indices.)doc")
      .def_property_readonly("vertices", [](py::object self) {
        const Mesh& mesh = py::cast<const Mesh&>(self);
        return readonly_view(&mesh.positions.data()->x, mesh.positions.size(), 3, self);
      }, "(N, 3) float64 vertex positions, world units (read-only view).")
      .def_property_readonly("faces", [](py::object self) {
        const Mesh& mesh = py::cast<const Mesh&>(self);
        return readonly_view(&mesh.triangles.data()->x, mesh.triangles.size(), 3, self);
      }, "(M, 3) uint32 vertex indices per triangle (read-only view).")
      .def_property_readonly("normals", [](py::object self) -> py::object {
        const Mesh& mesh = py::cast<const Mesh&>(self);
        if (!mesh.has_normals()) return py::none();
        return readonly_view(&mesh.normals.data()->x, mesh.normals.size(), 3, self);
      }, "(N, 3) float64 unit vertex normals (read-only view), or None when the mesh has none.")
      .def_property_readonly("uvs", [](py::object self) -> py::object {
        const Mesh& mesh = py::cast<const Mesh&>(self);
        if (!mesh.has_uvs()) return py::none();
        return readonly_view(&mesh.uvs.data()->x, mesh.uvs.size(), 2, self);
      }, "(N, 2) float64 texture coordinates (read-only view), or None when the mesh has none.")
      .def_property_readonly("vertex_count", &Mesh::vertex_count, "N")
      .def_property_readonly("triangle_count", &Mesh::triangle_count, "M")
      .def_property_readonly("has_normals", &Mesh::has_normals)
      .def("bounds", [](const Mesh& mesh) { return bounds_tuple(mesh.bounds()); },
           "((xmin, ymin, zmin), (xmax, ymax, zmax)) in world units, or None for an empty mesh.")
      .def("transformed", [](const Mesh& mesh, py::handle matrix) {
             auto out = std::make_shared<Mesh>(mesh);
             out->transform(to_mat4(matrix, "matrix"));
             return out;
           },
           py::arg("matrix"),
           "A copy with an affine 4x4 matrix (rows first, column vectors: p' = M p) applied to the positions "
           "and (inverse transpose) to the normals.")
      .def("with_vertex_normals", [](const Mesh& mesh, double crease_degrees) {
             return std::make_shared<Mesh>(without_gil([&] { return with_vertex_normals(mesh, crease_degrees); }));
           },
           py::arg("crease_degrees") = 30.0,
           "A copy with area-weighted vertex normals from OpenMesh, split where faces meet at more than "
           "crease_degrees (>= 180 never splits, 0 gives flat normals).")
      .def("topology", [](const Mesh& mesh) {
             const MeshTopology t = without_gil([&] { return analyze_topology(mesh); });
             py::dict d;
             d["closed"] = t.closed;
             d["boundary_edges"] = t.boundary_edges;
             d["rejected_faces"] = t.rejected_faces;
             return d;
           },
           "OpenMesh's view: {'closed': bool, 'boundary_edges': int, 'rejected_faces': int}.")
      .def("__len__", &Mesh::triangle_count)
      .def("__repr__", [](const Mesh& mesh) {
        return "<render3d.Mesh " + std::to_string(mesh.vertex_count()) + " vertices, " +
               std::to_string(mesh.triangle_count()) + " triangles" + (mesh.has_normals() ? ", normals>" : ">");
      });

  m.def("read_mesh", [](py::handle path) {
          const std::string p = to_path(path);
          return std::make_shared<Mesh>(without_gil(p, [&] { return read_mesh(p); }));
        },
        py::arg("path"),
        "Reads a mesh file (.stl .obj .off .ply), polygons triangulated as fans, keeping its vertex normals. "
        "Raises IoError (missing or unreadable) or GeometryError (no faces).");
  m.def("write_mesh", [](const Mesh& mesh, py::handle path) {
          const std::string p = to_path(path);
          without_gil(p, [&] { write_mesh(mesh, p); });
        },
        py::arg("mesh"), py::arg("path"),
        "Writes a mesh (.stl binary, .obj, .off, .ply by extension); the file appears only when complete.");
}

}  // namespace r3d::py_bind
