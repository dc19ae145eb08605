// render3d.Scene and its plain data: Camera, Light, Material, the scene's objects; load_scene.
#include "common.h"

#include "r3d/render/view.h"
#include "r3d/scene/scene.h"

#include <cmath>
#include <memory>

namespace r3d::py_bind {

namespace {

// A Python value as OpenSCAD source text, for -D style overrides.
std::string scad_literal(py::handle v, const std::string& name) {
  if (v.is_none()) return "undef";
  if (py::isinstance<py::bool_>(v)) return py::cast<bool>(v) ? "true" : "false";
  if (py::isinstance<py::int_>(v) || (py::hasattr(v, "__index__") && !py::hasattr(v, "__len__")))
    return py::cast<std::string>(py::str(py::module_::import("operator").attr("index")(v)));
  if (py::isinstance<py::float_>(v) || (py::hasattr(v, "__float__") && !py::hasattr(v, "__len__"))) {
    const double d = py::cast<double>(v);
    if (!std::isfinite(d)) throw UsageError("defines: " + name + " must be finite");
    return py::cast<std::string>(py::repr(py::float_(d)));
  }
  if (py::isinstance<py::str>(v)) {
    std::string out = "\"";
    for (char c : py::cast<std::string>(v)) {
      if (c == '"' || c == '\\') out += '\\';
      if (c == '\n') { out += "\\n"; continue; }
      out += c;
    }
    return out + "\"";
  }
  if (py::hasattr(v, "__len__")) {
    std::string out = "[";
    bool first = true;
    for (py::handle item : py::reinterpret_borrow<py::iterable>(v)) {
      out += (first ? "" : ", ") + scad_literal(item, name);
      first = false;
    }
    return out + "]";
  }
  throw UsageError("defines: cannot write " + name + " = " + std::string(py::repr(v)) + " in the scene language");
}

Projection to_projection(const std::string& s) { return parse_projection(s, "projection"); }

double to_fov(py::handle v) {
  const double fov = to_finite(v, "fov");
  if (!(fov > 0 && fov < 180)) throw UsageError("fov: expected degrees in (0, 180), got " + std::to_string(fov));
  return fov;
}

double non_negative(py::handle v, const char* what) {
  const double d = to_finite(v, what);
  if (d < 0) throw UsageError(std::string(what) + ": must not be negative");
  return d;
}

py::tuple color3(const glm::vec4& c) { return py::make_tuple(c.r, c.g, c.b); }

// The ray tracer's parts of a material and light, checked as the language checks them.
void set_ray_finish(Material& m, float reflect, float ior) {
  if (!(reflect >= 0 && reflect <= 1)) throw UsageError("Material: reflect must be between 0 and 1");
  if (!(ior > 0) || !std::isfinite(ior)) throw UsageError("Material: ior must be a positive number (glass: 1.5)");
  m.reflect = reflect;
  m.ior = ior;
}

void set_area(Light& l, double size, int samples) {
  if (!(size >= 0) || !std::isfinite(size)) throw UsageError("Light: size must be a number >= 0");
  if (size > 0 && l.kind != Light::Kind::point) throw UsageError("Light: an area light (size > 0) needs position=");
  if (samples < 1 || samples > 64) throw UsageError("Light: samples must be 1..64 (per side of the square)");
  l.size = size;
  l.samples = samples;
}

void set_material_color(Material& m, py::handle value) {
  const bool has_alpha = !py::isinstance<py::str>(value) && py::hasattr(value, "__len__") && py::len(value) == 4;
  const glm::vec4 c = to_color(value, "color");
  m.color = glm::vec4(c.r, c.g, c.b, (has_alpha || py::isinstance<py::str>(value)) ? c.a : m.color.a);
}

}  // namespace

LoadOptions load_options(py::handle defines, py::handle library_paths, double t) {
  LoadOptions o;
  if (!defines.is_none()) {
    if (py::isinstance<py::dict>(defines)) {
      for (auto [k, v] : py::reinterpret_borrow<py::dict>(defines)) {
        const std::string name = py::cast<std::string>(k);
        o.eval.defines.push_back(name + "=" + scad_literal(v, name));
      }
    } else if (!py::isinstance<py::str>(defines)) {
      for (py::handle d : py::reinterpret_borrow<py::iterable>(defines)) {
        const std::string text = py::cast<std::string>(d);
        if (text.find('=') == std::string::npos) throw UsageError("defines: expected name=value, got '" + text + "'");
        o.eval.defines.push_back(text);
      }
    } else {
      throw UsageError("defines: expected a dict or a list of 'name=value' strings");
    }
  }
  if (!library_paths.is_none())
    for (py::handle p : py::reinterpret_borrow<py::iterable>(library_paths)) o.eval.library_paths.push_back(to_path(p));
  if (!std::isfinite(t)) throw UsageError("t: expected a finite number");
  o.eval.time = t;
  return o;
}

Scene load_scene_checked(const std::string& path, const LoadOptions& options, py::handle echo, py::handle files) {
  if (!files.is_none() && !py::isinstance<py::list>(files))
    throw UsageError("files: expected a list (the files the scene reads are appended to it)");
  Diagnostics diagnostics;
  LoadResult r;
  auto report = [&] {
    for (const auto& d : diagnostics.all()) warn(d);
  };
  try {
    py::gil_scoped_release release;
    r = load_scene_file(path, options, diagnostics);
  } catch (const Error& e) {
    report();  // what was said before the error, as the CLI prints it
    raise_error(e, path);
  }
  report();
  if (echo.is_none()) {
    py::object print = py::module_::import("builtins").attr("print");
    for (const auto& line : r.echo) print(line);
  } else if (!(py::isinstance<py::bool_>(echo) && !py::cast<bool>(echo))) {
    for (const auto& line : r.echo) echo(line);
  }
  if (!files.is_none())
    for (const auto& f : r.files) files.attr("append")(py::str(f));
  return std::move(r.scene);
}

void declare_scene(py::module_& m) {
  py::class_<Camera>(m, "Camera", R"doc(
Where the scene is seen from, world units, Z up. fov is the vertical field of view in degrees
(perspective); view_height the visible height in world units for a parallel camera (0: what
the perspective camera sees at the centre's distance); near_plane/far_plane are distances from
the eye (0: fitted to the scene).)doc")
      .def(py::init([](py::handle eye, py::handle center, py::handle up, py::handle fov, const std::string& projection,
                       py::handle view_height, py::handle near_plane, py::handle far_plane, py::handle vanishing) {
             Camera c;
             c.vanishing = to_vec3(vanishing, "vanishing");
             c.eye = to_vec3(eye, "eye");
             c.center = to_vec3(center, "center");
             c.up = to_vec3(up, "up");
             if (c.eye == c.center) throw UsageError("Camera: eye and center must differ");
             if (glm::length(c.up) == 0) throw UsageError("Camera: up must not be zero");
             c.fov = to_fov(fov);
             c.projection = to_projection(projection);
             c.view_height = non_negative(view_height, "view_height");
             c.near_plane = non_negative(near_plane, "near_plane");
             c.far_plane = non_negative(far_plane, "far_plane");
             return c;
           }),
           py::kw_only(), py::arg("eye") = py::make_tuple(1, -1, 1), py::arg("center") = py::make_tuple(0, 0, 0),
           py::arg("up") = py::make_tuple(0, 0, 1), py::arg("fov") = 45.0, py::arg("projection") = "perspective",
           py::arg("view_height") = 0.0, py::arg("near_plane") = 0.0, py::arg("far_plane") = 0.0,
           py::arg("vanishing") = py::make_tuple(0, 0, 0),
           "eye, center, up: (x, y, z) world units; fov: vertical degrees; projection: 'perspective' or 'parallel';\n"
           "vanishing: (d1, d2, d3), the 1/2/3-point perspective of camera(vanishing=...) (0 = none).")
      .def_static("from_values", [](const std::vector<double>& values) {
                    auto c = camera_from_values(values);
                    if (!c) throw UsageError("Camera.from_values: expected ex,ey,ez,cx,cy,cz[,ux,uy,uz] or OpenSCAD's tx,ty,tz,rx,ry,rz,dist");
                    return *c;
                  },
                  py::arg("values"),
                  "OpenSCAD's --camera forms: 6 values eye+center, 7 values tx,ty,tz,rx,ry,rz,dist (degrees), "
                  "or 9 values eye+center+up.")
      .def_property("eye", [](const Camera& c) { return to_tuple(c.eye); },
                    [](Camera& c, py::handle v) { c.eye = to_vec3(v, "eye"); }, "(x, y, z) world units")
      .def_property("center", [](const Camera& c) { return to_tuple(c.center); },
                    [](Camera& c, py::handle v) { c.center = to_vec3(v, "center"); }, "(x, y, z) world units: the look-at point")
      .def_property("up", [](const Camera& c) { return to_tuple(c.up); },
                    [](Camera& c, py::handle v) { c.up = to_vec3(v, "up"); }, "(x, y, z) direction")
      .def_property("fov", [](const Camera& c) { return c.fov; }, [](Camera& c, py::handle v) { c.fov = to_fov(v); },
                    "vertical field of view, degrees")
      .def_property("projection", [](const Camera& c) { return projection_name(c.projection); },
                    [](Camera& c, const std::string& s) { c.projection = to_projection(s); }, "'perspective' or 'parallel'")
      .def_property("view_height", [](const Camera& c) { return c.view_height; },
                    [](Camera& c, py::handle v) { c.view_height = non_negative(v, "view_height"); },
                    "parallel projection: visible height, world units (0 = from fov)")
      .def_property("near_plane", [](const Camera& c) { return c.near_plane; },
                    [](Camera& c, py::handle v) { c.near_plane = non_negative(v, "near_plane"); }, "world units, 0 = fitted")
      .def_property("far_plane", [](const Camera& c) { return c.far_plane; },
                    [](Camera& c, py::handle v) { c.far_plane = non_negative(v, "far_plane"); }, "world units, 0 = fitted")
      .def_property("vanishing", [](const Camera& c) { return to_tuple(c.vanishing); },
                    [](Camera& c, py::handle v) { c.vanishing = to_vec3(v, "vanishing"); },
                    "(d1, d2, d3): lines along world axis i converge towards -d_i on it (0 = none); the view is then parallel, fitted")
      .def_property_readonly("distance", &Camera::distance, "eye to center, world units")
      .def("__repr__", [](const Camera& c) {
        return std::string(py::str("Camera(eye={}, center={}, up={}, fov={}, projection='{}')")
                               .format(to_tuple(c.eye), to_tuple(c.center), to_tuple(c.up), c.fov,
                                       projection_name(c.projection)));
      });

  py::class_<Light>(m, "Light", R"doc(
A directional light (direction: towards the light, world space) or a point light (position:
world units). color is linear RGB; the light adds intensity * (diffuse + specular) terms.)doc")
      .def(py::init([](py::handle direction, py::handle position, py::handle color, py::handle intensity, bool shadows,
                       double size, int samples) {
             Light l;
             if (!direction.is_none() && !position.is_none())
               throw UsageError("Light: give direction= or position=, not both");
             if (!position.is_none()) {
               l.kind = Light::Kind::point;
               l.position = to_vec3(position, "position");
             } else if (!direction.is_none()) {
               l.direction = to_vec3(direction, "direction");
               if (glm::length(l.direction) == 0) throw UsageError("Light: direction must not be zero");
             }
             l.color = vec3(glm::vec3(to_color(color, "color")));
             l.intensity = non_negative(intensity, "intensity");
             l.shadows = shadows;
             set_area(l, size, samples);
             return l;
           }),
           py::kw_only(), py::arg("direction") = py::none(), py::arg("position") = py::none(),
           py::arg("color") = py::make_tuple(1, 1, 1), py::arg("intensity") = 1.0, py::arg("shadows") = true,
           py::arg("size") = 0.0, py::arg("samples") = 1,
           "direction=(dx, dy, dz) (towards the light) or position=(x, y, z); neither: directional from +z. "
           "size > 0 (point lights): an area light, a square of that side sampled samples x samples (ray traced).")
      .def_property_readonly("kind", [](const Light& l) { return l.kind == Light::Kind::point ? "point" : "directional"; },
                             "'directional' or 'point'")
      .def_property("direction", [](const Light& l) { return to_tuple(l.direction); },
                    [](Light& l, py::handle v) { l.direction = to_vec3(v, "direction"); }, "towards the light, world space")
      .def_property("position", [](const Light& l) { return to_tuple(l.position); },
                    [](Light& l, py::handle v) { l.position = to_vec3(v, "position"); }, "point light, world units")
      .def_property("color", [](const Light& l) { return to_tuple(l.color); },
                    [](Light& l, py::handle v) { l.color = vec3(glm::vec3(to_color(v, "color"))); }, "linear RGB")
      .def_property("intensity", [](const Light& l) { return l.intensity; },
                    [](Light& l, py::handle v) { l.intensity = non_negative(v, "intensity"); })
      .def_readwrite("shadows", &Light::shadows)
      .def_property_readonly("size", [](const Light& l) { return l.size; }, "area light side (0: a point)")
      .def_property_readonly("samples", [](const Light& l) { return l.samples; }, "area light samples per side")
      .def("__repr__", [](const Light& l) {
        return std::string(py::str("Light({}={}, color={}, intensity={}, shadows={})")
                               .format(l.kind == Light::Kind::point ? "position" : "direction",
                                       to_tuple(l.kind == Light::Kind::point ? l.position : l.direction),
                                       to_tuple(l.color), l.intensity, l.shadows));
      });

  py::class_<Material>(m, "Material", R"doc(
Surface appearance, the seed's lighting model (POV-Ray's finish):
I = ambient*C + sum over lights intensity*(diffuse*C*(N.L) + specular*(N.H)^shininess),
C = color (linear RGB, 0..1), specular untinted. alpha is the opacity (0..1).)doc")
      .def(py::init([](py::handle color, float ambient, float diffuse, float specular, float shininess,
                       py::handle alpha, const std::string& shading, float reflect, float ior) {
             Material mat;
             if (!color.is_none()) set_material_color(mat, color);
             if (!alpha.is_none()) mat.color.a = float(to_finite(alpha, "alpha"));
             mat.ambient = ambient;
             mat.diffuse = diffuse;
             mat.specular = specular;
             mat.shininess = shininess;
             set_shading(mat, parse_shading(shading, "shading"));
             set_ray_finish(mat, reflect, ior);
             return mat;
           }),
           py::kw_only(), py::arg("color") = py::none(), py::arg("ambient") = 0.1f, py::arg("diffuse") = 0.7f,
           py::arg("specular") = 0.3f, py::arg("shininess") = 32.0f, py::arg("alpha") = py::none(),
           py::arg("shading") = "phong", py::arg("reflect") = 0.0f, py::arg("ior") = 1.0f,
           "color: (r, g, b[, a]) linear 0..1 or a colour string ('#f9d72c', 'red'; sRGB as OpenSCAD's color()); "
           "default OpenSCAD's yellow. shading: 'flat', 'gouraud', 'phong', 'wireframe' or 'hidden-line'.")
      .def_property("color", [](const Material& mat) { return color3(mat.color); },
                    [](Material& mat, py::handle v) { set_material_color(mat, v); }, "(r, g, b) linear 0..1")
      .def_property("alpha", [](const Material& mat) { return mat.color.a; },
                    [](Material& mat, py::handle v) { mat.color.a = float(to_finite(v, "alpha")); }, "opacity 0..1")
      .def_property("reflect", [](const Material& mat) { return mat.reflect; },
                    [](Material& mat, float v) { set_ray_finish(mat, v, mat.ior); },
                    "fraction of the mirrored ray added (ray traced; POV-Ray's reflection)")
      .def_property("ior", [](const Material& mat) { return mat.ior; },
                    [](Material& mat, float v) { set_ray_finish(mat, mat.reflect, v); },
                    "index of refraction of a see-through material (ray traced; Fresnel)")
      .def_readwrite("ambient", &Material::ambient)
      .def_readwrite("diffuse", &Material::diffuse)
      .def_readwrite("specular", &Material::specular)
      .def_readwrite("shininess", &Material::shininess, "specular exponent (POV-Ray roughness = 1/shininess)")
      .def_property("shading", [](const Material& mat) { return shading_name(mat); },
                    [](Material& mat, const std::string& s) { set_shading(mat, parse_shading(s, "shading")); })
      .def("__repr__", [](const Material& mat) {
        return std::string(py::str("Material(color={}, alpha={}, ambient={}, diffuse={}, specular={}, shininess={}, shading='{}')")
                               .format(color3(mat.color), mat.color.a, mat.ambient, mat.diffuse, mat.specular,
                                       mat.shininess, shading_name(mat)));
      });

  py::class_<ObjectRef>(m, "Object", R"doc(
An object of a scene (a view: reads and writes go to the scene). Its mesh is in world units;
material returns a copy, so assign a whole Material to change it.)doc")
      .def_property_readonly("mesh", [](const ObjectRef& o) { return std::const_pointer_cast<Mesh>(o.get().mesh); },
                             "the world-space Mesh (shared with the scene, read-only)")
      .def_property("material", [](const ObjectRef& o) { return o.get().material; },
                    [](const ObjectRef& o, const Material& mat) { o.get().material = mat; })
      .def_property("name", [](const ObjectRef& o) { return o.get().name; },
                    [](const ObjectRef& o, const std::string& n) { o.get().name = n; })
      .def_property("two_sided", [](const ObjectRef& o) { return o.get().two_sided; },
                    [](const ObjectRef& o, bool b) { o.get().two_sided = b; },
                    "drawn from both sides without back-face culling (set for open meshes)")
      .def_property_readonly("index", [](const ObjectRef& o) { return o.index; }, "position in scene.objects")
      .def_property_readonly("source", [](const ObjectRef& o) -> py::object {
        const SourceLoc& l = o.get().loc;
        if (!l.known()) return py::none();
        return py::make_tuple(l.file, l.line, l.column);
      }, "(file, line, column) where the object was made, or None")
      .def("__repr__", [](const ObjectRef& o) {
        const Object& obj = o.get();
        return "<render3d.Object " + std::to_string(o.index) + " '" + obj.name + "': " +
               std::to_string(obj.mesh->triangle_count()) + " triangles>";
      });

  py::class_<Scene, std::shared_ptr<Scene>>(m, "Scene", R"doc(
Plain data: objects (meshes with materials), an optional camera, lights. Without a camera the
render fits OpenSCAD's default view to the objects; without lights it uses the default light.
camera and lights return copies: assign to change them.)doc")
      .def(py::init([] { return std::make_shared<Scene>(); }), "An empty scene.")
      .def("add", [](const std::shared_ptr<Scene>& self, const Mesh& mesh, std::optional<Material> material,
                     std::string name) {
             // Scene::add (OpenMesh's topology check) runs on a scratch scene without the GIL;
             // the object joins `self` with the GIL held, so no other thread sees it half made.
             Scene scratch;
             without_gil([&] { scratch.add(mesh, material.value_or(Material{}), std::move(name)); });
             self->objects.push_back(std::move(scratch.objects.back()));
             return ObjectRef{self, self->objects.size() - 1};
           },
           py::arg("mesh"), py::arg("material") = py::none(), py::arg("name") = "", R"doc(
Adds a world-space Mesh (copied) or a Solid (evaluated with exact CSG; one object per
material) with a Material (default OpenSCAD's yellow). Returns the (last) Object added.)doc")
      .def_property_readonly("objects", [](const std::shared_ptr<Scene>& self) {
        py::list out;
        for (std::size_t i = 0; i < self->objects.size(); ++i) out.append(ObjectRef{self, i});
        return out;
      }, "list of Object views")
      .def_property("camera", [](const Scene& s) { return s.camera; },
                    [](Scene& s, std::optional<Camera> c) { s.camera = c; }, "Camera or None (a copy)")
      .def_property("lights", [](const Scene& s) { return s.lights; },
                    [](Scene& s, std::vector<Light> l) { s.lights = std::move(l); },
                    "list of Light (a copy; an empty list means the default light)")
      .def("bounds", [](const Scene& s) -> py::object {
        const Bounds b = s.bounds();
        if (b.empty()) return py::none();
        return py::make_tuple(to_tuple(b.min), to_tuple(b.max));
      }, "((xmin, ymin, zmin), (xmax, ymax, zmax)) of all objects, world units; None when empty")
      .def("copy", [](const Scene& s) { return std::make_shared<Scene>(s); }, "A copy (meshes are shared).")
      .def("__len__", [](const Scene& s) { return s.objects.size(); })
      .def("__repr__", [](const Scene& s) {
        std::size_t tris = 0;
        for (const auto& o : s.objects) tris += o.mesh->triangle_count();
        return "<render3d.Scene " + std::to_string(s.objects.size()) + " objects, " + std::to_string(tris) +
               " triangles, " + std::to_string(s.lights.size()) + " lights" + (s.camera ? ", camera>" : ">");
      })
      .def("_repr_png_", [](const Scene& s) { return scene_png(s); },
           "PNG bytes of the scene rendered at 480 x 360 pixels with its own camera and lights, for Jupyter.");

  m.def("load_scene", [](py::handle path, py::handle defines, py::handle library_paths, double t, py::handle echo,
                         py::handle files) {
          const std::string p = to_path(path);
          return std::make_shared<Scene>(load_scene_checked(p, load_options(defines, library_paths, t), echo, files));
        },
        py::arg("path"), py::kw_only(), py::arg("defines") = py::none(), py::arg("library_paths") = py::none(),
        py::arg("t") = 0.0, py::arg("echo") = py::none(), py::arg("files") = py::none(), R"doc(
Loads a scene file (r3d::load_scene_file): .scad/.r3d scenes (evaluated, CSG evaluated exactly,
the GIL released) and mesh files (.stl .obj .off .ply, one object).

defines: OpenSCAD's -D overrides, a dict {name: value} of Python values (numbers, bools,
strings, lists, None = undef) or a list of 'name=expression' strings.
library_paths: folders searched by include <f> / use <f>. t: $t.
echo: None prints the ECHO lines, a callable receives each, False drops them.
files: a list to which the files the scene read are appended (the scene, include/use files,
import() and surface() data), as `render3d -d` lists them (render3d.batch's up-to-date check).
Warnings go to the warnings module (SceneWarning). Raises IoError (missing or unreadable),
ParseError / EvalError (with file, line, column and notes) or GeometryError.)doc");
}

}  // namespace r3d::py_bind
