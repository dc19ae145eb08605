// render3d.Texture: an image (a file or a numpy array) placed by a mapping, or the checker
// pattern; Material(texture=...) takes one (scene/texture.h).
#include "common.h"

#include "r3d/image/color.h"
#include "r3d/io/texture_file.h"

#include <cmath>

namespace r3d::py_bind {
namespace {

using TexturePtr = std::shared_ptr<Texture>;

TextureMapping parse_mapping(const std::string& name) {
  if (name == "uv") return TextureMapping::uv;
  if (name == "planar") return TextureMapping::planar;
  if (name == "cylindrical") return TextureMapping::cylindrical;
  if (name == "spherical") return TextureMapping::spherical;
  throw UsageError("mapping: expected 'uv', 'planar', 'cylindrical' or 'spherical', got '" + name + "'");
}

const char* mapping_name(TextureMapping m) {
  switch (m) {
    case TextureMapping::planar: return "planar";
    case TextureMapping::cylindrical: return "cylindrical";
    case TextureMapping::spherical: return "spherical";
    default: return "uv";
  }
}

TextureWrap parse_wrap(const std::string& name) {
  if (name == "repeat") return TextureWrap::repeat;
  if (name == "clamp") return TextureWrap::clamp;
  if (name == "black") return TextureWrap::black;
  throw UsageError("wrap: expected 'repeat', 'clamp' or 'black', got '" + name + "'");
}

// One positive number for every axis, or a sequence of 2 or 3.
vec3 to_scale(py::handle value, const char* what) {
  vec3 s(1.0);
  if (py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)) {
    s = vec3(to_finite(value, what));
  } else {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    if (!py::isinstance<py::sequence>(value) || (seq.size() != 2 && seq.size() != 3))
      throw UsageError(std::string(what) + ": expected a number or 2 or 3 numbers");
    for (std::size_t i = 0; i < seq.size(); ++i) s[int(i)] = to_finite(seq[i], what);
  }
  for (int i = 0; i < 3; ++i)
    if (!(s[i] > 0)) throw UsageError(std::string(what) + ": must be positive");
  return s;
}

const char* filter_name(TextureFilter f) {
  switch (f) {
    case TextureFilter::trilinear: return "trilinear";
    case TextureFilter::bilinear: return "bilinear";
    case TextureFilter::closest: return "closest";
    default: return "anisotropic";
  }
}

TexturePtr image_texture(py::handle source, const std::string& mapping, py::handle scale, const std::string& wrap,
                         const std::string& filter) {
  auto t = std::make_shared<Texture>();
  t->mapping = parse_mapping(mapping);
  t->scale = to_scale(scale, "scale");
  t->wrap = parse_wrap(wrap);
  const auto f = parse_texture_filter(filter);
  if (!f) throw UsageError("filter: expected 'anisotropic', 'trilinear', 'bilinear' or 'closest', got '" + filter + "'");
  t->filter = *f;
  TextureFile file;
  if (py::isinstance<py::array>(source)) {
    const std::shared_ptr<Image> pixels = image_from_array(py::reinterpret_borrow<py::array>(source));
    file = without_gil([&] { return texture_from_pixels(*pixels); });
    t->file = "<array>";
  } else {
    t->file = to_path(source);
    file = without_gil(t->file, [&] { return open_texture_file(t->file); });
  }
  t->image = std::move(file.sampler);
  t->srgb = file.srgb;
  return t;
}

}  // namespace

std::shared_ptr<const Texture> to_texture(py::handle value) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<Texture>(value)) return py::cast<TexturePtr>(value);
  return image_texture(value, "uv", py::int_(1), "repeat", "anisotropic");
}

void declare_texture(py::module_& m) {
  py::class_<Texture, TexturePtr>(m, "Texture", R"doc(
What colours a surface point by point: an image placed by a mapping, or the checker pattern
(Texture.checker). Give it to Material(texture=...). Mappings, in the object's own frame:
'uv' (the mesh's texture coordinates, Mesh(uvs=...) or an OBJ's vt), 'planar' (the image on
the x-y plane, one copy per unit square), 'cylindrical' (round z), 'spherical'. scale: the
size of one copy (a number or per axis). wrap: 'repeat', 'clamp' or 'black' outside the image.
The image goes through OpenImageIO's TextureSystem; filter: 'anisotropic' (MIP-mapped, along
the footprint), 'trilinear', 'bilinear' or 'closest' (the full-size image at one point, as
POV-Ray's image_map).)doc")
      .def(py::init(&image_texture), py::arg("source"), py::kw_only(), py::arg("mapping") = "uv",
           py::arg("scale") = 1, py::arg("wrap") = "repeat", py::arg("filter") = "anisotropic",
           "source: an image file (str or os.PathLike; sRGB files are decoded as OpenImageIO says) or a float "
           "array (H, W) or (H, W, C) of linear values, row 0 the image's top. Raises IoError for a missing "
           "or damaged file.")
      .def_static("checker", [](py::handle colors, py::handle size) {
             auto t = std::make_shared<Texture>();
             const py::sequence seq = py::reinterpret_borrow<py::sequence>(colors);
             if (!py::isinstance<py::sequence>(colors) || seq.size() != 2)
               throw UsageError("colors: expected two (r, g, b) colours");
             for (int i = 0; i < 2; ++i) t->colors[i] = glm::vec3(to_vec3(seq[std::size_t(i)], "colors"));
             t->mapping = TextureMapping::planar;
             t->scale = to_scale(size, "size");
             return t;
           },
           py::kw_only(), py::arg("colors") = py::make_tuple(py::make_tuple(1, 1, 1), py::make_tuple(0, 0, 0)),
           py::arg("size") = 1,
           "POV-Ray's checker: cubes of side `size`, alternately colors[0] and colors[1] (linear RGB), "
           "colors[0] in the cube at the origin.")
      .def_property_readonly("file", [](const Texture& t) -> py::object {
        if (t.is_checker()) return py::none();
        return py::str(t.file);
      }, "the image file ('<array>' for pixels from an array), None for the checker")
      .def_property_readonly("mapping", [](const Texture& t) { return mapping_name(t.mapping); })
      .def_property_readonly("scale", [](const Texture& t) { return to_tuple(t.scale); })
      .def_property_readonly("filter", [](const Texture& t) { return filter_name(t.filter); })
      .def("__repr__", [](const Texture& t) {
        if (t.is_checker())
          return std::string(py::str("Texture.checker(colors=({}, {}), size={})")
                                 .format(to_tuple(vec3(t.colors[0])), to_tuple(vec3(t.colors[1])), to_tuple(t.scale)));
        return std::string(py::str("Texture({!r}, mapping='{}', scale={})").format(t.file, mapping_name(t.mapping),
                                                                                    to_tuple(t.scale)));
      });
}

}  // namespace r3d::py_bind
