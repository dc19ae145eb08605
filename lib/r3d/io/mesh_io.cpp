#include "r3d/io/mesh_io.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"

#include "r3d/geometry/openmesh_traits.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace r3d {
namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<detail::OpenMeshTraits>;

// OpenMesh reports on its own streams; the CLI reports itself.
struct QuietOpenMesh {
  QuietOpenMesh() { omerr().disable(); omlog().disable(); omout().disable(); }
  ~QuietOpenMesh() { omerr().enable(); }
};

// Counts the faces declared in an OFF/PLY/OBJ/STL file, to tell the user how many OpenMesh
// dropped. Cheap enough for the files we read; 0 when unknown.
std::size_t declared_faces(const std::string& path, const std::string& ext) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  std::size_t n = 0;
  if (ext == ".obj") {
    while (std::getline(in, line)) n += line.size() > 1 && line[0] == 'f' && std::isspace((unsigned char)line[1]);
  } else if (ext == ".stl") {
    char header[80];
    std::uint32_t count = 0;
    if (in.read(header, 80) && in.read(reinterpret_cast<char*>(&count), 4) &&
        std::string(header, 5) != "solid")
      return count;
    in.clear();
    in.seekg(0);
    while (std::getline(in, line)) n += line.find("facet normal") != std::string::npos;
  } else if (ext == ".off") {
    std::size_t v = 0, f = 0;
    std::string magic;
    if (in >> magic && (in >> v >> f)) n = f;
  } else if (ext == ".ply") {
    while (std::getline(in, line) && line.rfind("end_header", 0) != 0)
      if (line.rfind("element face ", 0) == 0) n = std::stoul(line.substr(13));
  }
  return n;
}

}  // namespace

bool is_mesh_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".stl" || ext == ".obj" || ext == ".off" || ext == ".ply";
}

Mesh read_mesh(const std::string& path, MeshReadInfo* info) {
  if (!std::filesystem::exists(path)) throw IoError("cannot open '" + path + "': no such file");
  if (std::filesystem::is_directory(path)) throw IoError("cannot read '" + path + "': is a directory");
  const std::string ext = lower_extension(path);
  if (!is_mesh_path(path))
    throw IoError("cannot read '" + path + "': unknown mesh format (use .stl .obj .off .ply)");
  { std::ifstream probe(path); if (!probe) throw IoError("cannot open '" + path + "'"); }
  PolyMesh pm;
  pm.request_vertex_normals();
  OpenMesh::IO::Options opt = OpenMesh::IO::Options::VertexNormal;
  bool ok;
  {
    QuietOpenMesh quiet;
    try {
      ok = OpenMesh::IO::read_mesh(pm, path, opt);
    } catch (const std::exception& e) {
      throw IoError("cannot read mesh '" + path + "': " + e.what());
    }
  }
  if (!ok) throw IoError("cannot read mesh '" + path + "': not a valid " + ext.substr(1) + " file");
  Mesh mesh;
  mesh.positions.reserve(pm.n_vertices());
  for (auto v : pm.vertices()) {
    const auto& p = pm.point(v);
    mesh.positions.emplace_back(p[0], p[1], p[2]);
  }
  bool normals = opt.check(OpenMesh::IO::Options::VertexNormal);
  if (normals) {
    mesh.normals.reserve(pm.n_vertices());
    for (auto v : pm.vertices()) {
      const auto& n = pm.normal(v);
      vec3 d(n[0], n[1], n[2]);
      const double len = glm::length(d);
      if (!(len > 0) || !std::isfinite(len)) { normals = false; break; }
      mesh.normals.push_back(d / len);
    }
    if (!normals) mesh.normals.clear();
  }
  for (auto f : pm.faces()) {
    std::vector<std::uint32_t> idx;
    for (auto v : pm.fv_range(f)) idx.push_back(std::uint32_t(v.idx()));
    for (std::size_t i = 1; i + 1 < idx.size(); ++i) mesh.triangles.emplace_back(idx[0], idx[i], idx[i + 1]);
  }
  for (const auto& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw GeometryError("mesh '" + path + "' has a vertex that is not a finite number");
  if (mesh.triangles.empty()) throw GeometryError("mesh '" + path + "' has no faces");
  if (info) {
    const std::size_t declared = declared_faces(path, ext);
    info->dropped_faces = declared > pm.n_faces() ? declared - pm.n_faces() : 0;
  }
  return mesh;
}

namespace {

// Binary STL written directly: every triangle as it is, whatever its topology (OpenMesh's
// writers need a manifold halfedge mesh and would drop faces where two solids touch).
void write_binary_stl(const Mesh& mesh, const std::string& path) {
  write_atomically(path, [&](const std::string& temp) {
    std::ofstream out(temp, std::ios::binary);
    char header[80] = "render3d binary STL";
    out.write(header, 80);
    const auto count = std::uint32_t(mesh.triangles.size());
    out.write(reinterpret_cast<const char*>(&count), 4);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      float v[12];
      const vec3 n = mesh.face_normal(t);
      for (int k = 0; k < 3; ++k) v[k] = float(n[k]);
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) v[3 + 3 * c + k] = float(mesh.positions[mesh.triangles[t][c]][k]);
      out.write(reinterpret_cast<const char*>(v), sizeof v);
      const std::uint16_t attributes = 0;
      out.write(reinterpret_cast<const char*>(&attributes), 2);
    }
    out.close();
    if (!out) throw IoError("cannot write '" + path + "'");
  });
}

}  // namespace

void write_mesh(const Mesh& mesh, const std::string& path) {
  if (!is_mesh_path(path)) throw IoError("cannot write '" + path + "': unknown mesh format");
  if (lower_extension(path) == ".stl") return write_binary_stl(mesh, path);
  PolyMesh pm;
  for (const auto& p : mesh.positions) pm.add_vertex(PolyMesh::Point(p.x, p.y, p.z));
  {
    QuietOpenMesh quiet;
    for (const auto& t : mesh.triangles)
      pm.add_face(PolyMesh::VertexHandle(int(t.x)), PolyMesh::VertexHandle(int(t.y)),
                  PolyMesh::VertexHandle(int(t.z)));
  }
  OpenMesh::IO::Options opt;
  write_atomically(path, [&](const std::string& temp) {
    // OpenMesh picks the writer from the extension, and the temporary name keeps it.
    QuietOpenMesh quiet;
    if (!OpenMesh::IO::write_mesh(pm, temp, opt, 17))
      throw IoError("cannot write '" + path + "'");
  });
}

}  // namespace r3d
