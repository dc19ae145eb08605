// render3d.views and render3d.write_views: three-view drawings (r3d::draw_views) and their
// SVG/PNG writers, with render3d.Drawing holding the sheet's lines.
#include "common.h"

#include "r3d/drawing/drawing_writer.h"
#include "r3d/drawing/multiview.h"

#include <cmath>
#include <memory>

namespace r3d::py_bind {
namespace {

using DrawingPtr = std::shared_ptr<Drawing>;

// A view of the drawing by its name: KeyError when it has no such view.
const SheetView& sheet_view(const Drawing& d, const std::string& name) {
  const auto kind = parse_sheet_view(name);
  const SheetView* v = kind ? d.view(*kind) : nullptr;
  if (!v) throw py::key_error("no view '" + name + "' in this drawing");
  return *v;
}

DrawingOptions drawing_options(const std::string& angle, bool iso, bool dimensions, bool hidden, py::handle scale,
                               double crease_angle, bool merge) {
  DrawingOptions o;
  if (angle == "third") o.angle = ProjectionAngle::third;
  else if (angle == "first") o.angle = ProjectionAngle::first;
  else throw UsageError("angle: expected 'third' or 'first', got '" + angle + "'");
  o.iso = iso;
  o.dimensions = dimensions;
  o.hidden = hidden;
  if (!scale.is_none()) {
    if (py::isinstance<py::str>(scale)) {
      o.scale = parse_scale(py::cast<std::string>(scale));
    } else {
      o.scale = to_finite(scale, "scale");
      if (!(o.scale > 0)) throw UsageError("scale: expected a positive factor or a ratio like '1:2'");
    }
  }
  if (!(crease_angle >= 0 && crease_angle <= 180)) throw UsageError("crease_angle: expected 0..180 degrees");
  o.crease_degrees = crease_angle;
  o.merge = merge;
  return o;
}

// The drawing of a Scene or Solid, or of a scene or mesh file (loaded as load_scene loads it);
// what it warns about goes to Python's warnings.
DrawingPtr make_drawing(py::object source, const DrawingOptions& o, py::handle defines, py::handle library_paths,
                        double t, py::handle echo) {
  if (py::isinstance(source, py::module_::import("render3d._render3d").attr("Solid"))) {
    // A solid (r3d.cube(10) - r3d.cylinder(...)): drawn as the scene holding it alone.
    py::object scene = py::module_::import("render3d._render3d").attr("Scene")();
    scene.attr("add")(source);
    source = scene;
  }
  Diagnostics found;
  DrawingPtr d;
  if (py::isinstance<Scene>(source)) {
    const Scene scene = py::cast<const Scene&>(source);  // a copy: the GIL is released below
    d = without_gil([&] { return std::make_shared<Drawing>(draw_views(scene, o, found)); });
  } else {
    const std::string path = to_path(source);
    const Scene scene = load_scene_checked(path, load_options(defines, library_paths, t), echo);
    d = without_gil(path, [&] { return std::make_shared<Drawing>(draw_views(scene, o, found)); });
  }
  for (const Diagnostic& w : found.all()) warn(w.message);
  return d;
}

}  // namespace

void declare_views(py::module_& m) {
  py::class_<Drawing, DrawingPtr>(m, "Drawing", R"doc(
A three-view drawing on a sheet (millimetres, origin top-left, y down): the views' lines,
dimension lines and texts. Made by render3d.views(); written by write_views() or .svg().
Shows itself inline in Jupyter (SVG).)doc")
      .def_property_readonly("width", [](const Drawing& d) { return d.width; }, "Sheet width, mm.")
      .def_property_readonly("height", [](const Drawing& d) { return d.height; }, "Sheet height, mm.")
      .def_property_readonly("scale", [](const Drawing& d) { return d.scale; }, "Sheet mm per world unit.")
      .def_property_readonly("scale_label", [](const Drawing& d) { return scale_label(d.scale); }, "The scale as printed: '2:1', '1:5'.")
      .def_property_readonly("angle", [](const Drawing& d) { return d.angle == ProjectionAngle::third ? "third" : "first"; },
                             "'third' or 'first' angle projection.")
      .def_property_readonly("view_names", [](const Drawing& d) {
            std::vector<std::string> names;
            for (const auto& v : d.views) names.push_back(sheet_view_name(v.kind));
            return names;
          }, "The views drawn: 'front', 'top', 'right' and, with iso=True, 'iso'.")
      .def("view_box", [](const Drawing& d, const std::string& name) {
            const SheetView& v = sheet_view(d, name);
            return py::make_tuple(v.lo.x, v.lo.y, v.hi.x, v.hi.y);
          }, py::arg("name"), "The view's box on the sheet: (x0, y0, x1, y1) in mm.")
      .def("lines", [](const Drawing& d, py::object view, py::object kind) {
            std::size_t first = 0, count = d.lines.size();
            if (!view.is_none()) {
              const SheetView& v = sheet_view(d, py::cast<std::string>(view));
              first = v.first_line;
              count = v.line_count;
            }
            const std::optional<LineKind> want =
                kind.is_none() ? std::nullopt : std::optional(parse_line_kind(py::cast<std::string>(kind), "kind"));
            std::vector<double> flat;
            for (std::size_t i = first; i < first + count; ++i) {
              const SheetLine& l = d.lines[i];
              if (want && *want != l.kind) continue;
              flat.insert(flat.end(), {l.a.x, l.a.y, l.b.x, l.b.y});
            }
            py::array_t<double> out({py::ssize_t(flat.size() / 4), py::ssize_t(4)});
            std::copy(flat.begin(), flat.end(), out.mutable_data());
            return out;
          }, py::arg("view") = py::none(), py::arg("kind") = py::none(),
          "The sheet's lines as an (N, 4) float64 array of x1, y1, x2, y2 (mm), optionally of one\n"
          "view ('front', 'top', 'right', 'iso') and one kind ('visible', 'hidden', 'thin', 'center').")
      .def("count", [](const Drawing& d, const std::string& kind) { return d.count(parse_line_kind(kind, "kind")); },
           py::arg("kind"), "How many lines of a kind the sheet has.")
      .def_property_readonly("texts", [](const Drawing& d) {
            std::vector<std::string> out;
            for (const auto& t : d.texts) out.push_back(t.text);
            return out;
          }, "The texts on the sheet: view labels, dimensions, the title line.")
      .def("svg", [](const Drawing& d) { return svg_drawing(d); }, "The SVG document (what write_views writes to .svg).")
      .def("to_image", [](const Drawing& d, double dpi) {
            return without_gil([&] { return std::make_shared<Image>(raster_drawing(d, dpi)); });
          }, py::arg("dpi") = 150.0, "The drawing rasterized: white sheet, black lines, dpi pixels per inch.")
      .def("_repr_svg_", [](const Drawing& d) { return svg_drawing(d); })
      .def("__repr__", [](const Drawing& d) {
        return "<render3d.Drawing " + std::to_string(d.views.size()) + " views, " + std::to_string(d.lines.size()) +
               " lines, scale " + scale_label(d.scale) + ">";
      });

  m.def("views",
        [](py::object source, const std::string& angle, bool iso, bool dimensions, bool hidden, py::object scale,
           double crease_angle, bool merge, py::object defines, py::object library_paths, double t, py::object echo) {
          return make_drawing(source, drawing_options(angle, iso, dimensions, hidden, scale, crease_angle, merge),
                              defines, library_paths, t, echo);
        },
        py::arg("source"), py::kw_only(), py::arg("angle") = "third", py::arg("iso") = false,
        py::arg("dimensions") = false, py::arg("hidden") = true, py::arg("scale") = py::none(),
        py::arg("crease_angle") = 40.0, py::arg("merge") = true, py::arg("defines") = py::none(),
        py::arg("library_paths") = py::none(), py::arg("t") = 0.0, py::arg("echo") = py::none(),
        R"doc(The three-view drawing of a Scene, a Solid or a scene/mesh file, as `render3d views` makes it.

angle: 'third' (ANSI: top view above the front view, right view on its right) or 'first'
  (ISO method E: top view below, right view on the left).
iso: add an isometric view (visible lines only). dimensions: overall width, depth, height.
hidden: hidden edges as dashed lines (default True).
scale: sheet mm per world unit, or a ratio '1:2'; None: the largest standard scale that fits A4.
crease_angle: degrees; edges between faces meeting at more are drawn, smaller ones are facets
  of a curved surface (drawn where they form its silhouette).
merge: draw the union of the scene's closed objects (lines where they meet, none inside one
  another), as OpenSCAD unions the top level; False draws each object on its own.
defines, library_paths, t, echo: as load_scene, for a file.
Edges are clipped exactly against the occluding triangles (vector hidden-line removal).)doc");

  m.def("write_views",
        [](py::object source, py::object path, double dpi, const std::string& angle, bool iso, bool dimensions,
           bool hidden, py::object scale, double crease_angle, bool merge, py::object defines, py::object library_paths,
           double t, py::object echo) {
          const std::string out = to_path(path);
          DrawingPtr d = py::isinstance<Drawing>(source)
                             ? py::cast<DrawingPtr>(source)
                             : make_drawing(source, drawing_options(angle, iso, dimensions, hidden, scale,
                                                                    crease_angle, merge),
                                            defines, library_paths, t, echo);
          without_gil(out, [&] { write_drawing(*d, out, dpi); });
          return d;
        },
        py::arg("source"), py::arg("path"), py::kw_only(), py::arg("dpi") = 150.0, py::arg("angle") = "third",
        py::arg("iso") = false, py::arg("dimensions") = false, py::arg("hidden") = true,
        py::arg("scale") = py::none(), py::arg("crease_angle") = 40.0, py::arg("merge") = true,
        py::arg("defines") = py::none(), py::arg("library_paths") = py::none(), py::arg("t") = 0.0,
        py::arg("echo") = py::none(),
        R"doc(Writes a three-view drawing to .svg (vector) or .png/.jpg/.tif (rasterized at dpi).

source: a Drawing (the options are then ignored), a Scene, a Solid or a scene/mesh file path; the
options are those of views(). The file appears only when complete. Returns the Drawing.)doc");
}

}  // namespace r3d::py_bind
