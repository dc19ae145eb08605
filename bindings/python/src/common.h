// Shared helpers of the Python bindings: argument conversion with clear ValueErrors, error
// translation, and the declare_xxx(m) entry points (one .cpp per class, as OpenImageIO does).
#pragma once

#include "r3d/core/error.h"
#include "r3d/image/image.h"
#include "r3d/math/types.h"
#include "r3d/load/scene_file.h"
#include "r3d/scene/material.h"
#include "r3d/scene/scene.h"

#include <memory>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

namespace r3d::py_bind {

namespace py = pybind11;

void declare_errors(py::module_& m);
void declare_image(py::module_& m);
void declare_compare(py::module_& m);
void declare_mesh(py::module_& m);
void declare_scene(py::module_& m);
void declare_render(py::module_& m);
void declare_solid(py::module_& m);
void declare_views(py::module_& m);



// A path argument: str or os.PathLike.
std::string to_path(py::handle value);

// PNG file bytes of an image (through r3d::write_image, so exactly what a .png file holds).
py::bytes png_bytes(const Image& image);

// An object of a scene, by index: reads and writes go to the scene itself (render3d.Object).
struct ObjectRef {
  std::shared_ptr<Scene> scene;
  std::size_t index = 0;
  Object& get() const {
    if (index >= scene->objects.size()) throw UsageError("the object was removed from its scene");
    return scene->objects[index];
  }
};

// PNG bytes of the scene rendered at a small default size (Scene._repr_png_).
py::bytes scene_png(const Scene& scene);

// load_scene / render_file: r3d::load_scene_file with LoadOptions from keywords (defines: a
// dict of Python values or "name=value" strings; library_paths; t = $t). Diagnostics become
// SceneWarnings; echo lines go to `echo` (None: print, a callable, or False: dropped). When
// `files` is a list, the files the scene read are appended to it (LoadResult::files).
LoadOptions load_options(py::handle defines, py::handle library_paths, double t);
Scene load_scene_checked(const std::string& path, const LoadOptions& options, py::handle echo,
                         py::handle files = py::none());

// Issues a Python warning of category render3d.SceneWarning.
void warn(const std::string& message);
// The same for a diagnostic: the SceneWarning has .message, .file, .line, .column, .notes.
void warn(const Diagnostic& d);

// Sets the Python exception matching `e` (render3d.ParseError, IoError, ...) with .file, .line,
// .column, .notes and .message, then throws py::error_already_set. `file` fills .file when
// the library's error names no location (an IoError about the path the caller passed).
void set_error(const Error& e, const std::string& file = {});
[[noreturn]] void raise_error(const Error& e, const std::string& file = {});

// Runs f() with the GIL released; an r3d::Error it throws becomes the Python exception with
// .file set to `path` when the error carries no location of its own.
template <class F>
auto without_gil(const std::string& path, F&& f) -> decltype(f()) {
  try {
    py::gil_scoped_release release;
    return f();
  } catch (const Error& e) {
    raise_error(e, path);  // the GIL is held again here: `release` is gone
  }
}
template <class F>
auto without_gil(F&& f) -> decltype(f()) {
  return without_gil(std::string(), std::forward<F>(f));
}

// A sequence of 3 (or `n`) finite numbers: tuples, lists, numpy arrays. Throws ValueError
// (r3d::UsageError) naming `what` otherwise.
vec3 to_vec3(py::handle value, const char* what);
vec4 to_vec(py::handle value, std::size_t n, const char* what);
py::tuple to_tuple(const vec3& v);
// A 4x4 (or 3x4 affine) matrix, rows first as written on paper: m[row][col].
mat4 to_mat4(py::handle value, const char* what);
// A read-only numpy view of `rows` x `cols` elements at `data`, kept alive by `owner`.
template <class T>
py::array readonly_view(const T* data, std::size_t rows, std::size_t cols, py::handle owner) {
  py::array_t<T> a({py::ssize_t(rows), py::ssize_t(cols)},
                   {py::ssize_t(sizeof(T) * cols), py::ssize_t(sizeof(T))}, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}
double to_finite(py::handle value, const char* what);

// A colour: (r, g, b) or (r, g, b, a) linear 0..1, or a string r3d::parse_color understands
// ("#rrggbb", "red", "0.1,0.2,0.3"). Alpha defaults to 1.
glm::vec4 to_color(py::handle value, const char* what);

}  // namespace r3d::py_bind
