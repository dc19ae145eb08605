// import() of meshes (STL, OFF, OBJ, PLY through OpenMesh) and DXF drawings, and the DXF
// functions dxf_dim() and dxf_cross(), as OpenSCAD 2021.01 has them. A mesh becomes a leaf as
// it is: an open one is drawn (with a warning) but fails clearly in a boolean.
#include "r3d/core/cancel.h"
#include "r3d/csg/evaluate.h"
#include "r3d/csg/evaluate_2d.h"
#include "r3d/io/dxf_io.h"
#include "r3d/io/mesh_io.h"
#include "r3d/io/off_io.h"
#include "r3d/lang/solid_modules.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace r3d::lang {
namespace {

std::string extension_of(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return ext;
}

bool exists(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

vec2 vec2_or(const Value& v, vec2 def) {
  double x, y, z;
  if (v.is_vector() && v.get_vec3(x, y, z, 0.0)) return vec2(x, y);
  return def;
}

DxfReadOptions dxf_options(const Value& layer, const Value& origin, const Value& scale, const Resolution& res) {
  DxfReadOptions o;
  if (layer.is_string()) o.layer = layer.as_string();
  o.origin = vec2_or(origin, vec2(0.0));
  if (scale.is_number()) o.scale = scale.as_number();
  o.fragments = [res](double r) { return circle_fragments(r, res); };
  return o;
}

Polygon2d read_dxf_shape(ModuleCall& c, const std::string& path, const Value& layer, const Value& origin,
                         const Value& scale) {
  DxfDrawing d;
  Diagnostics found;
  try {
    d = read_dxf(path, dxf_options(layer, origin, scale, c.resolution()), found);
  } catch (const Error& e) {
    rethrow_if_cancelled();  // a deadline is not the file's error
    c.fail(e.what());
  }
  for (const Diagnostic& w : found.all()) c.warn(w.message);
  const std::size_t open = std::count_if(d.paths.begin(), d.paths.end(), [](const DxfPath& p) { return !p.closed; });
  if (open)
    c.warn(c.name() + "(): " + std::to_string(open) + " open path" + (open == 1 ? "" : "s") + " in '" + path +
           "' closed from the last point to the first (as OpenSCAD does)");
  return dxf_shape(d);
}

}  // namespace

Polygon2d extrude_file_shape(ModuleCall& c, const Value& file, const Value& layer, const Value& origin,
                             const Value& scale) {
  c.warn("DEPRECATED: Support for reading files in " + c.name() +
         " will be removed in future releases. Use a child import() instead.");
  c.warn_if_children();
  if (!file.is_string()) c.fail(c.name() + "(file=...) needs the name of a DXF file");
  const std::string path = c.ev.data_file(file.as_string(), c.loc());
  if (!exists(path)) c.fail("cannot open the DXF file '" + path + "'");
  if (extension_of(path) != ".dxf") c.fail(c.name() + "(file=...) reads DXF files only, not '" + path + "'");
  // Cleaned as a child's shape would be (the drawing's paths may overlap or nest).
  return csg::evaluate_2d(csg::leaf2d(read_dxf_shape(c, path, layer, origin, scale), c.loc(), c.name()),
                          c.ev.diagnostics());
}

csg::NodePtr m_import(ModuleCall& c) {
  auto a = c.bind({"file", "layer", "convexity", "origin", "scale"},
                  {"width", "height", "filename", "layername", "center", "dpi", "id"});
  Value file = a[0];
  if (file.is_undef() && a[7].is_string()) {
    c.warn("import(filename=...) is deprecated; use file=...");
    file = a[7];
  }
  Value layer = a[1];
  if (layer.is_undef() && a[8].is_string()) layer = a[8];
  c.warn_if_children();
  if (!file.is_string()) c.fail("import() needs file = \"name\" (STL, OFF, OBJ, PLY or DXF)");
  const std::string path = c.ev.data_file(file.as_string(), c.loc());
  if (!exists(path)) c.fail("cannot open the imported file '" + path + "'");
  const std::string ext = extension_of(path);
  if (ext == ".dxf") {
    Polygon2d shape = read_dxf_shape(c, path, layer, a[3], a[4]);
    if (shape.empty()) return nullptr;
    return csg::leaf2d(std::move(shape), c.loc(), "import");
  }
  if (!is_mesh_path(path)) c.fail("import(): cannot read '" + ext + "' files (STL, OFF, OBJ, PLY and DXF are supported)");
  Mesh mesh;
  MeshReadInfo info;
  try {
    mesh = ext == ".off" ? read_off(path) : read_mesh(path, &info);
  } catch (const Error& e) {
    rethrow_if_cancelled();  // a deadline is not the file's error
    // A place in the file is the error's own, the call a note under it.
    if (e.loc().line > 0) c.ev.fail(e.message(), e.loc(), {Note("imported", c.loc())});
    c.fail(std::string("cannot import '") + path + "': " + e.message());
  }
  if (info.dropped_faces)
    c.warn("import(): " + std::to_string(info.dropped_faces) + " face" + (info.dropped_faces == 1 ? "" : "s") + " of '" +
           path + "' could not be used (non-manifold or degenerate)");
  mesh.normals.clear();  // a solid's normals come from its faces
  // Closed means each edge met as often one way as the other, between vertices joined by
  // position (texture seams split them, and so does OpenMesh's reader at an edge of more than
  // two faces): solids touching at an edge (an export of two cubes that share one) are closed
  // too, and booleans take them, split per solid.
  if (!closed_surface(mesh, welded_ids(mesh))) {
    const MeshTopology topo = analyze_topology(mesh.has_uvs() ? welded(mesh) : mesh);
    c.warn("import(): '" + path + "' is not a closed surface (" + std::to_string(topo.boundary_edges) +
           " boundary edges); it is drawn as it is, but booleans with it will fail");
  }
  return csg::leaf(std::move(mesh), c.loc(), "import");
}

namespace {

struct DxfFunctionArgs {
  std::string path;
  DxfReadOptions options;
  Value name;
};

DxfFunctionArgs dxf_function_args(FunctionCall& c, const char* fname) {
  auto a = bind_args(c.ev, c.args, {"file", "layer", "origin", "scale", "name"});
  if (!a[0].is_string()) c.ev.fail(std::string(fname) + "() needs file = \"name.dxf\"", c.args.loc);
  DxfFunctionArgs out;
  out.path = c.ev.data_file(a[0].as_string(), c.args.loc);
  if (!exists(out.path)) c.ev.fail("cannot open the DXF file '" + out.path + "'", c.args.loc);
  Resolution res;
  out.options = dxf_options(a[1], a[2], a[3], res);
  out.name = a[4];
  return out;
}

DxfDrawing read_or_fail(FunctionCall& c, const DxfFunctionArgs& a) {
  Diagnostics ignored;  // dxf_dim() and dxf_cross() read the drawing for numbers only
  try {
    return read_dxf(a.path, a.options, ignored);
  } catch (const Error& e) {
    rethrow_if_cancelled();  // a deadline is not the file's error
    c.ev.fail(e.what(), c.args.loc);
  }
}

double angle_of(vec2 v) { return std::atan2(v.y, v.x); }

}  // namespace

Value f_dxf_dim(FunctionCall& c) {
  const DxfFunctionArgs a = dxf_function_args(c, "dxf_dim");
  const DxfDrawing d = read_or_fail(c, a);
  const std::string name = a.name.is_string() ? a.name.as_string() : "";
  for (const auto& dim : d.dimensions) {
    if (dim.name != name) continue;
    const vec2* p = dim.point;
    const vec2 span = p[4] - p[3];
    switch (dim.type & 7) {
      case 0: {  // linear, measured along the dimension's angle
        const double t = dim.angle * 3.14159265358979323846 / 180;
        return Value::number(std::abs(span.x * std::cos(t) + span.y * std::sin(t)));
      }
      case 1: return Value::number(glm::length(span));  // aligned
      case 2: {  // angle between the lines 13 -> 14 and 15 -> 10
        double deg = std::abs(angle_of(span) - angle_of(p[0] - p[5])) * 180 / 3.14159265358979323846;
        return Value::number(deg);
      }
      case 3:  // diameter
      case 4:  // radius
        return Value::number(glm::length(p[5] - p[0]));
      case 5: {  // angle at 15 between 13 and 14
        double deg = std::abs(angle_of(p[3] - p[5]) - angle_of(p[4] - p[5])) * 180 / 3.14159265358979323846;
        return Value::number(deg);
      }
      case 6: {  // ordinate: x or y of 13 from the origin 10
        const vec2 v = p[3] - p[0];
        return Value::number((dim.type & 64) ? v.x : v.y);
      }
    }
    c.warn("dxf_dim(): dimension '" + name + "' in '" + a.path + "' has an unknown type " + std::to_string(dim.type));
    return {};
  }
  c.warn("Can't find dimension '" + name + "' in '" + a.path + "', layer '" + a.options.layer + "'!");
  return {};
}

Value f_dxf_cross(FunctionCall& c) {
  const DxfFunctionArgs a = dxf_function_args(c, "dxf_cross");
  const DxfDrawing d = read_or_fail(c, a);
  // The first two single lines of the layer.
  std::vector<const DxfPath*> lines;
  for (const auto& p : d.paths)
    if (!p.closed && p.points.size() == 2 && lines.size() < 2) lines.push_back(&p);
  if (lines.size() == 2) {
    const vec2 p = lines[0]->points[0], r = lines[0]->points[1] - p;
    const vec2 q = lines[1]->points[0], s = lines[1]->points[1] - q;
    const double den = r.x * s.y - r.y * s.x;
    if (den != 0) {
      const double t = ((q.x - p.x) * s.y - (q.y - p.y) * s.x) / den;
      const vec2 x = p + r * t;
      return Value::vector({Value::number(x.x), Value::number(x.y)});
    }
  }
  c.warn("Can't find cross in '" + a.path + "', layer '" + a.options.layer + "'!");
  return {};
}

}  // namespace r3d::lang
