// render3d.Error and its subclasses, translated from r3d::Error with the source location.
#include "common.h"

#include "r3d/image/color.h"

#include <cmath>

namespace r3d::py_bind {
namespace {

// The exception classes, created once at import (module lifetime).
struct ErrorTypes {
  PyObject* error = nullptr;
  PyObject* parse = nullptr;
  PyObject* eval = nullptr;
  PyObject* geometry = nullptr;
  PyObject* io = nullptr;
  PyObject* usage = nullptr;
  PyObject* warning = nullptr;
};
ErrorTypes g_types;

PyObject* new_type(py::module_& m, const char* name, py::tuple bases, const char* doc) {
  const std::string qualified = std::string("render3d.") + name;
  PyObject* t = PyErr_NewExceptionWithDoc(qualified.c_str(), doc, bases.ptr(), nullptr);
  if (!t) throw py::error_already_set();
  m.add_object(name, py::handle(t));  // steals nothing: add_object increfs
  return t;
}

PyObject* type_for(const Error& e) {
  if (dynamic_cast<const ParseError*>(&e)) return g_types.parse;
  if (dynamic_cast<const EvalError*>(&e)) return g_types.eval;
  if (dynamic_cast<const GeometryError*>(&e)) return g_types.geometry;
  if (dynamic_cast<const IoError*>(&e)) return g_types.io;
  if (dynamic_cast<const UsageError*>(&e)) return g_types.usage;
  return g_types.error;
}

}  // namespace

void set_error(const Error& e, const std::string& file) {
  // str(exc) is the library's text: "file:line:col: message", then "note:" lines.
  std::string text = e.what();
  std::vector<std::string> notes;
  for (const auto& n : e.notes()) notes.push_back(n.text());
  for (const auto& n : notes) text += "\nnote: " + n;
  PyObject* type = type_for(e);
  py::object exc = py::reinterpret_borrow<py::object>(type)(text);
  const SourceLoc& loc = e.loc();
  const std::string& f = loc.known() ? loc.file : file;
  exc.attr("message") = e.message();
  exc.attr("file") = f.empty() ? py::object(py::none()) : py::object(py::str(f));
  exc.attr("line") = loc.line;
  exc.attr("column") = loc.column;
  exc.attr("notes") = py::list(py::cast(notes));
  PyErr_SetObject(type, exc.ptr());
}

void warn(const std::string& message) {
  if (PyErr_WarnEx(g_types.warning, message.c_str(), 1) < 0) throw py::error_already_set();
}

void warn(const Diagnostic& d) {
  // A SceneWarning instance carrying the place, as render3d.Error does.
  py::object w = py::reinterpret_borrow<py::object>(g_types.warning)(d.formatted());
  w.attr("message") = d.message;
  w.attr("severity") = d.severity_name();
  w.attr("file") = d.loc.file.empty() ? py::object(py::none()) : py::object(py::str(d.loc.file));
  w.attr("line") = d.loc.line;
  w.attr("column") = d.loc.column;
  py::list notes;
  for (const auto& n : d.notes) notes.append(n.text());
  w.attr("notes") = notes;
  // warnings.warn with an instance takes its class as the category; stacklevel 1 is the
  // Python line that called into the module (C++ has no frames).
  py::module_::import("warnings").attr("warn")(w, py::arg("stacklevel") = 1);
}

void raise_error(const Error& e, const std::string& file) {
  set_error(e, file);
  throw py::error_already_set();
}

vec4 to_vec(py::handle value, std::size_t n, const char* what) {
  auto fail = [&]() -> UsageError {
    return UsageError(std::string(what) + ": expected a sequence of " + std::to_string(n) + " numbers, got " +
                      std::string(py::repr(value)));
  };
  if (py::isinstance<py::str>(value) || py::isinstance<py::bytes>(value) || !py::hasattr(value, "__len__"))
    throw fail();
  py::sequence seq;
  try {
    seq = py::reinterpret_borrow<py::sequence>(py::module_::import("builtins").attr("list")(value));
  } catch (const py::error_already_set&) {
    throw fail();
  }
  if (seq.size() != n) throw fail();
  vec4 out(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    py::handle item = seq[i];
    if (py::isinstance<py::str>(item) || py::isinstance<py::bool_>(item)) throw fail();
    double v;
    try {
      v = py::cast<double>(item);
    } catch (const py::cast_error&) {
      throw fail();
    }
    if (!std::isfinite(v)) throw UsageError(std::string(what) + ": expected finite numbers, got " + std::string(py::repr(value)));
    out[int(i)] = v;
  }
  return out;
}

vec3 to_vec3(py::handle value, const char* what) { return vec3(to_vec(value, 3, what)); }

py::tuple to_tuple(const vec3& v) { return py::make_tuple(v.x, v.y, v.z); }

mat4 to_mat4(py::handle value, const char* what) {
  const auto fail = [&] {
    return UsageError(std::string(what) + ": expected a 4x4 (or 3x4) matrix of finite numbers, got " +
                      std::string(py::repr(value)));
  };
  if (py::isinstance<py::str>(value) || !py::hasattr(value, "__len__")) throw fail();
  const std::size_t rows = py::len(value);
  if (rows != 3 && rows != 4) throw fail();
  mat4 m(1.0);
  py::list list = py::module_::import("builtins").attr("list")(value);
  for (std::size_t r = 0; r < rows; ++r) {
    vec4 row;
    try {
      row = to_vec(list[r], 4, what);
    } catch (const UsageError&) {
      throw fail();
    }
    for (int c = 0; c < 4; ++c) m[c][int(r)] = row[c];  // glm: m[column][row]
  }
  return m;
}

double to_finite(py::handle value, const char* what) {
  double v;
  if (py::isinstance<py::str>(value) || py::isinstance<py::bool_>(value))
    throw UsageError(std::string(what) + ": expected a number, got " + std::string(py::repr(value)));
  try {
    v = py::cast<double>(value);
  } catch (const py::cast_error&) {
    throw UsageError(std::string(what) + ": expected a number, got " + std::string(py::repr(value)));
  }
  if (!std::isfinite(v)) throw UsageError(std::string(what) + ": expected a finite number, got " + std::to_string(v));
  return v;
}

glm::vec4 to_color(py::handle value, const char* what) {
  if (py::isinstance<py::str>(value)) {
    const auto c = parse_color(py::cast<std::string>(value));
    if (!c) throw UsageError(std::string(what) + ": cannot read colour '" + py::cast<std::string>(value) + "'");
    return *c;
  }
  const std::size_t n = py::hasattr(value, "__len__") ? py::len(value) : 0;
  if (n == 4) return glm::vec4(to_vec(value, 4, what));
  return glm::vec4(glm::vec3(to_vec3(value, what)), 1.0f);
}

void declare_errors(py::module_& m) {
  py::tuple base = py::make_tuple(py::handle(PyExc_Exception));
  g_types.error = new_type(m, "Error", base,
                           "Base of every render3d error. Attributes: message (str), file (str or None), line and "
                           "column (1-based; 0 = unknown), notes (list of str: the macro expansion trace).");
  py::handle err(g_types.error);
  // Class-level defaults, so instances raised from Python code have the attributes too.
  err.attr("message") = "";
  err.attr("file") = py::none();
  err.attr("line") = 0;
  err.attr("column") = 0;
  err.attr("notes") = py::tuple();
  g_types.parse = new_type(m, "ParseError", py::make_tuple(err), "The scene text could not be parsed.");
  g_types.eval = new_type(m, "EvalError", py::make_tuple(err), "The scene parsed but could not be evaluated.");
  g_types.geometry = new_type(m, "GeometryError", py::make_tuple(err),
                              "Geometry is invalid: a mesh that cannot be used, a failed boolean.");
  g_types.io = new_type(m, "IoError", py::make_tuple(err, py::handle(PyExc_OSError)),
                        "A file could not be read or written (also an OSError; .file names it).");
  g_types.usage = new_type(m, "UsageError", py::make_tuple(err, py::handle(PyExc_ValueError)),
                           "An argument is wrong (also a ValueError).");

  g_types.warning = PyErr_NewExceptionWithDoc("render3d.SceneWarning",
      "Warnings from loading or evaluating a scene (dropped faces, rounding). Attributes as render3d.Error: "
      "message, file (or None), line, column, notes; severity is 'warning' or 'note'.", PyExc_UserWarning, nullptr);
  if (!g_types.warning) throw py::error_already_set();
  m.add_object("SceneWarning", py::handle(g_types.warning));
  py::handle warning(g_types.warning);
  warning.attr("message") = "";
  warning.attr("severity") = "warning";
  warning.attr("file") = py::none();
  warning.attr("line") = 0;
  warning.attr("column") = 0;
  warning.attr("notes") = py::tuple();

  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      set_error(e, {});
    }
  });
}

}  // namespace r3d::py_bind
