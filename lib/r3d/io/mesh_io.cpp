#include "r3d/io/mesh_io.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/obj_io.h"
#include "r3d/io/off_io.h"
#include "r3d/io/ply_io.h"
#include "r3d/io/stl_io.h"

#include "r3d/geometry/openmesh_traits.h"

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>

namespace r3d {
namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<detail::OpenMeshTraits>;

// Counts the faces declared in an STL file, to tell the user how many OpenMesh dropped.
// Cheap enough for the files we read; 0 when unknown.
std::size_t declared_stl_faces(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char header[80];
  std::uint32_t count = 0;
  if (in.read(header, 80) && in.read(reinterpret_cast<char*>(&count), 4) && std::string(header, 5) != "solid")
    return count;
  in.clear();
  in.seekg(0);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) n += line.find("facet normal") != std::string::npos;
  return n;
}

// OpenMesh reads a truncated STL file as far as it goes without a word: a file that does not
// hold what it announces is refused here as unreadable (as the other readers refuse theirs).
void check_stl_is_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(84, '\0');
  in.read(head.data(), 84);
  head.resize(std::size_t(in.gcount()));
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  const std::size_t first = head.find_first_not_of(" \t\r\n");
  const bool solid = first != std::string::npos && head.compare(first, 5, "solid") == 0;
  std::uint32_t count = 0;
  if (head.size() == 84) std::memcpy(&count, head.data() + 80, 4);
  const std::uintmax_t binary_size = 84 + 50 * std::uintmax_t(count);
  if (head.size() == 84 && size == binary_size) return;  // a whole binary file
  if (solid) {  // ASCII: it must end with its "endsolid NAME" line
    const std::uintmax_t tail = std::min<std::uintmax_t>(size, 4096);
    std::string text(tail, '\0');
    in.clear();
    in.seekg(std::streamoff(size - tail));
    in.read(text.data(), std::streamsize(tail));
    if (text.find("endsolid") == std::string::npos)
      throw IoError("the ASCII STL file ends before its 'endsolid'", SourceLoc{path});
    return;
  }
  if (head.size() < 84 || size < binary_size)
    throw IoError("the binary STL file ends early: " + std::to_string(size) + " bytes where its header announces " +
                      std::to_string(count) + " triangles (" + std::to_string(binary_size) + " bytes)",
                  SourceLoc{path});
}

// What every reader's mesh goes through: faces naming a vertex twice enclose nothing and are
// dropped (as OpenMesh drops them), vertices must be finite numbers, and there must be a face.
Mesh checked(Mesh mesh, const std::string& path, MeshReadInfo* info, std::size_t dropped_before) {
  const std::size_t read = mesh.triangles.size();
  std::erase_if(mesh.triangles, [](const auto& t) { return t.x == t.y || t.y == t.z || t.z == t.x; });
  for (const auto& p : mesh.positions)
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      throw GeometryError("the mesh has a vertex that is not a finite number", SourceLoc{path});
  if (mesh.triangles.empty()) throw GeometryError("the mesh has no faces", SourceLoc{path});
  if (info) info->dropped_faces = dropped_before + (read - mesh.triangles.size());
  return mesh;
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
  // OFF, PLY and OBJ are read by our own readers (io/off_io.cpp, ply_io.cpp, obj_io.cpp), which
  // check every count and index as they read: OpenMesh's took 16.9 GB on a 372-byte OFF file
  // with bad indices, looped or crashed on malformed PLY headers, wrote past its arrays on OBJ
  // files (tests/fuzz/regressions/mesh/), and stopped at a comment line inside the Stanford
  // bunny's bun_zipper_res4.ply. Binary STL files of oriented manifolds are read by our own
  // reader (io/stl_io.cpp), in parallel, as OpenMesh reads them; other STL files by OpenMesh
  // (which welds its triangle soup, giving faces it cannot join vertices of their own).
  if (ext == ".off") return checked(read_off(path), path, info, 0);
  if (ext == ".ply") return checked(read_ply(path), path, info, 0);
  if (ext == ".obj") return checked(read_obj(path, info ? &info->texture_file : nullptr), path, info, 0);
  check_stl_is_whole(path);
  std::size_t degenerate = 0;
  if (std::optional<Mesh> mesh = read_binary_stl(path, degenerate)) return checked(std::move(*mesh), path, info, degenerate);
  return detail::read_stl_through_openmesh(path, info);
}

Mesh detail::read_stl_through_openmesh(const std::string& path, MeshReadInfo* info) {
  const std::string ext = lower_extension(path);
  PolyMesh pm;
  // No vertex normals asked for: STL has none, and OpenMesh's STL reader leaves the option set
  // without writing them, so they were whatever the allocation held (caught under ASan).
  OpenMesh::IO::Options opt;
  bool ok;
  {
    detail::silence_openmesh();
    try {
      ok = OpenMesh::IO::read_mesh(pm, path, opt);
    } catch (const std::exception& e) {
      throw IoError(std::string("cannot read the mesh: ") + e.what(), SourceLoc{path});
    }
  }
  if (!ok) throw IoError("not a valid " + ext.substr(1) + " file", SourceLoc{path});
  Mesh mesh;
  mesh.positions.reserve(pm.n_vertices());
  for (auto v : pm.vertices()) {
    const auto& p = pm.point(v);
    mesh.positions.emplace_back(p[0], p[1], p[2]);
  }
  for (auto f : pm.faces()) {
    std::vector<std::uint32_t> idx;
    for (auto v : pm.fv_range(f)) idx.push_back(std::uint32_t(v.idx()));
    for (std::size_t i = 1; i + 1 < idx.size(); ++i) mesh.triangles.emplace_back(idx[0], idx[i], idx[i + 1]);
  }
  const std::size_t declared = info ? declared_stl_faces(path) : 0;
  return checked(std::move(mesh), path, info, declared > pm.n_faces() ? declared - pm.n_faces() : 0);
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

// OFF written directly too: every triangle (OpenMesh drops those at non-manifold edges) and
// coordinates that read back as the same doubles (17 significant digits; OpenMesh's writer
// printed fewer, merging vertices one unit in the last place apart).
void write_off(const Mesh& mesh, const std::string& path) {
  write_atomically(path, [&](const std::string& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "w");
    if (!f) throw IoError("cannot write '" + path + "'");
    bool ok = std::fprintf(f, "OFF\n%zu %zu 0\n", mesh.positions.size(), mesh.triangles.size()) > 0;
    for (const auto& p : mesh.positions) ok = ok && std::fprintf(f, "%.17g %.17g %.17g\n", p.x, p.y, p.z) > 0;
    for (const auto& t : mesh.triangles) ok = ok && std::fprintf(f, "3 %u %u %u\n", t.x, t.y, t.z) > 0;
    ok = std::fclose(f) == 0 && ok;
    if (!ok) throw IoError("cannot write '" + path + "'");
  });
}

}  // namespace

void write_mesh(const Mesh& mesh, const std::string& path) {
  if (!is_mesh_path(path)) throw IoError("cannot write '" + path + "': unknown mesh format");
  if (lower_extension(path) == ".stl") return write_binary_stl(mesh, path);
  if (lower_extension(path) == ".off") return write_off(mesh, path);
  PolyMesh pm;
  for (const auto& p : mesh.positions) pm.add_vertex(PolyMesh::Point(p.x, p.y, p.z));
  {
    detail::silence_openmesh();
    for (const auto& t : mesh.triangles)
      pm.add_face(PolyMesh::VertexHandle(int(t.x)), PolyMesh::VertexHandle(int(t.y)),
                  PolyMesh::VertexHandle(int(t.z)));
  }
  OpenMesh::IO::Options opt;
  write_atomically(path, [&](const std::string& temp) {
    // OpenMesh picks the writer from the extension, and the temporary name keeps it.
    if (!OpenMesh::IO::write_mesh(pm, temp, opt, 17))
      throw IoError("cannot write '" + path + "'");
  });
}

}  // namespace r3d
