// 3D primitives, transforms and CSG operations -> csg::Node trees. Argument handling follows
// OpenSCAD 2021.01 (primitives.cc, transform.cc): positional orders, d/r rules, warnings.
#include "r3d/csg/evaluate.h"
#include "r3d/math/degree_trig.h"
#include "r3d/lang/evaluator.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

namespace r3d::lang {
namespace {

// OpenSCAD's lookup_radius: a diameter wins over a radius (with a warning when both are given).
Value radius(ModuleCall& c, const Value& d, const Value& r, const char* dname, const char* rname) {
  if (d.is_number()) {
    if (r.is_number())
      c.warn(std::string("Ignoring radius variable '") + rname + "' as diameter '" + dname + "' is defined too.");
    return Value::number(d.as_number() / 2.0);
  }
  if (r.is_number()) return r;
  return {};
}

bool center_arg(const Value& v) { return v.is_bool() && v.as_bool(); }

csg::NodePtr primitive(ModuleCall& c, const char* name, std::shared_ptr<const Mesh> mesh) {
  auto n = std::make_shared<csg::Node>();
  n->op = csg::Op::leaf;
  n->mesh = std::move(mesh);
  n->valid_solid = true;  // cube, sphere, cylinder
  n->loc = c.loc();
  n->name = name;
  return n;
}

csg::NodePtr m_cube(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"size", "center"});
  vec3 size(1.0);
  if (!a[0].is_undef()) {
    double x, y, z;
    if (a[0].is_number()) size = vec3(a[0].as_number());
    else if (a[0].get_vec3(x, y, z, 0.0)) size = vec3(x, y, z);
    else c.warn("Unable to convert cube(size=" + a[0].to_echo() + ", ...) parameter to a number or a vec3 of numbers");
  }
  const bool center = center_arg(a[1]);
  return primitive(c, "cube", c.ev.shared_mesh("cube", {size.x, size.y, size.z, double(center)},
                                               [&] { return make_cube(size, center); }));
}

csg::NodePtr m_sphere(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"r"}, {"d"});
  Value r = radius(c, a[1], a[0], "d", "r");
  const double rv = r.is_number() ? r.as_number() : 1.0;
  const Resolution res = c.resolution();
  return primitive(c, "sphere", c.ev.shared_mesh("sphere", {rv, res.fn, res.fa, res.fs}, [&] {
                     const std::uint64_t n = std::uint64_t(circle_fragments(rv, res));
                     c.ev.charge_triangles(c.loc(), "sphere", 2 * n * ((n + 1) / 2));
                     return make_sphere(rv, res);
                   }));
}

csg::NodePtr m_cylinder(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"h", "r1", "r2", "center"}, {"r", "d", "d1", "d2"});
  double h = a[0].is_number() ? a[0].as_number() : 1.0;
  double r1 = 1, r2 = 1;
  Value r = radius(c, a[5], a[4], "d", "r");
  Value v1 = radius(c, a[6], a[1], "d1", "r1");
  Value v2 = radius(c, a[7], a[2], "d2", "r2");
  if (r.is_number() && (v1.is_number() || v2.is_number())) c.warn("Cylinder parameters ambiguous");
  if (r.is_number()) r1 = r2 = r.as_number();
  if (v1.is_number()) r1 = v1.as_number();
  if (v2.is_number()) r2 = v2.as_number();
  const bool center = center_arg(a[3]);
  const Resolution res = c.resolution();
  return primitive(c, "cylinder",
                   c.ev.shared_mesh("cylinder", {h, r1, r2, double(center), res.fn, res.fa, res.fs},
                                    [&] {
                                      const int n = circle_fragments(std::fmax(r1, r2), res);
                                      c.ev.charge_triangles(c.loc(), "cylinder", 4 * std::uint64_t(n));
                                      return make_cylinder(h, r1, r2, center, res);
                                    }));
}

csg::NodePtr m_polyhedron(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"points", "faces", "convexity"}, {"triangles"});
  Value faces = a[1];
  if (faces.is_undef() && !a[3].is_undef()) {
    c.warn("polyhedron(triangles=[]) will be removed in future releases. Use polyhedron(faces=[]) instead.");
    faces = a[3];
  }
  if (!a[0].is_vector()) c.fail("Unable to convert points = " + a[0].to_echo() + " to a vector of coordinates");
  std::vector<vec3> points;
  const auto& pv = a[0].as_vector();
  for (std::size_t i = 0; i < pv.size(); ++i) {
    double x, y, z;
    if (!pv[i].get_vec3(x, y, z, 0.0) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      c.fail("Unable to convert points[" + std::to_string(i) + "] = " + pv[i].to_echo() + " to a vec3 of numbers");
    points.emplace_back(x, y, z);
  }
  if (!faces.is_vector()) c.fail("Unable to convert faces = " + faces.to_echo() + " to a vector of vector of point indices");
  std::vector<std::vector<int>> fl;
  const auto& fv = faces.as_vector();
  for (std::size_t i = 0; i < fv.size(); ++i) {
    if (!fv[i].is_vector())
      c.fail("Unable to convert faces[" + std::to_string(i) + "] = " + fv[i].to_echo() + " to a vector of numbers");
    std::vector<int> face;
    for (const auto& idx : fv[i].as_vector()) {
      if (!idx.is_number() || !(idx.as_number() >= 0) || idx.as_number() >= double(points.size()))
        c.fail("Point index " + idx.to_echo() + " is out of bounds (from faces[" + std::to_string(i) + "])");
      face.push_back(int(idx.as_number()));
    }
    if (!face.empty()) fl.push_back(std::move(face));
  }
  return csg::leaf(make_polyhedron(points, fl), c.loc(), "polyhedron");
}

// ---- transforms ----

csg::NodePtr transform_children(ModuleCall& c, const mat4& m) {
  auto g = group_of(c.children(), c.loc(), c.name());
  return g ? csg::transformed(g, m) : nullptr;
}

csg::NodePtr m_translate(ModuleCall& c) {
  auto a = c.bind({"v"});
  double x = 0, y = 0, z = 0;
  mat4 m(1.0);
  if (a[0].get_vec3(x, y, z, 0.0) && std::isfinite(x) && std::isfinite(y) && std::isfinite(z))
    m = glm::translate(mat4(1.0), vec3(x, y, z));
  else
    c.warn("Unable to convert translate(" + a[0].to_echo() + ") parameter to a vec3 or vec2 of numbers");
  return transform_children(c, m);
}

csg::NodePtr m_rotate(ModuleCall& c) {
  auto a = c.bind({"a", "v"});
  mat3 r(1.0);
  if (a[0].is_vector()) {
    const auto& v = a[0].as_vector();
    double ang[3] = {0, 0, 0};
    bool ok = v.size() <= 3;
    for (std::size_t i = 0; i < v.size() && i < 3; ++i) {
      if (v[i].is_number() && std::isfinite(v[i].as_number())) ang[i] = v[i].as_number();
      else ok = false;
    }
    if (!ok) c.warn("Problem converting rotate(a=" + a[0].to_echo() + ") parameter");
    else if (!a[1].is_undef())
      c.warn("When parameter a is supplied as vector, v is ignored rotate(a=" + a[0].to_echo() +
             ", v=" + a[1].to_echo() + ")");
    r = rotation_xyz_degrees(ang[0], ang[1], ang[2]);
  } else {
    double ang = 0;
    const bool a_ok = a[0].is_number() && std::isfinite(a[0].as_number());
    if (a_ok) ang = a[0].as_number();
    double x = 0, y = 0, z = 1;
    const bool v_ok = a[1].get_vec3(x, y, z, 0.0);
    if (!v_ok) x = 0, y = 0, z = 1;
    if (!a[1].is_undef() && !v_ok) c.warn("Problem converting rotate(..., v=" + a[1].to_echo() + ") parameter");
    else if (!a_ok) c.warn("Problem converting rotate(a=" + a[0].to_echo() + ") parameter");
    r = rotation_axis_degrees(ang, vec3(x, y, z));
  }
  return transform_children(c, mat4(r));
}

csg::NodePtr m_scale(ModuleCall& c) {
  auto a = c.bind({"v"});
  double x = 1, y = 1, z = 1;
  if (a[0].is_number()) {
    x = y = z = a[0].as_number();
  } else if (!a[0].get_vec3(x, y, z, 1.0)) {
    x = y = z = 1;
    c.warn("Unable to convert scale(" + a[0].to_echo() + ") parameter to a number, a vec3 or vec2 of numbers or a number");
  }
  return transform_children(c, glm::scale(mat4(1.0), vec3(x, y, z)));
}

csg::NodePtr m_mirror(ModuleCall& c) {
  auto a = c.bind({"v"});
  double x = 1, y = 0, z = 0;
  if (!a[0].get_vec3(x, y, z, 0.0)) {
    x = 1, y = 0, z = 0;
    c.warn("Unable to convert mirror(" + a[0].to_echo() + ") parameter to a vec3 or vec2 of numbers");
  }
  mat4 m(1.0);
  if (x != 0.0 || y != 0.0 || z != 0.0) {
    // Divided inside each element rather than normalising first: fewer rounding errors.
    const double n = x * x + y * y + z * z;
    const double rows[3][3] = {{1 - 2 * x * x / n, -2 * y * x / n, -2 * z * x / n},
                               {-2 * x * y / n, 1 - 2 * y * y / n, -2 * z * y / n},
                               {-2 * x * z / n, -2 * y * z / n, 1 - 2 * z * z / n}};
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) m[j][i] = rows[i][j];
  }
  return transform_children(c, m);
}

csg::NodePtr m_multmatrix(ModuleCall& c) {
  auto a = c.bind({"m"});
  mat4 m(1.0);
  if (a[0].is_vector()) {
    const auto& rows = a[0].as_vector();
    for (std::size_t i = 0; i < rows.size() && i < 4; ++i) {
      if (!rows[i].is_vector()) continue;
      const auto& row = rows[i].as_vector();
      for (std::size_t j = 0; j < row.size() && j < 4; ++j)
        if (row[j].is_number()) m[j][i] = row[j].as_number();  // glm is column-major
    }
    const double w = m[3][3];
    if (w != 1.0) m = m / w;
  } else if (!a[0].is_undef()) {
    c.warn("Unable to convert multmatrix(" + a[0].to_echo() + ") parameter to a 4x4 matrix");
  }
  return transform_children(c, m);
}

// Bounds of a subtree in its parent's frame: from the leaves when no boolean cuts them,
// otherwise from the exactly evaluated result.
bool only_unions(const csg::Node& n) {
  if (n.op == csg::Op::difference || n.op == csg::Op::intersection) return false;
  for (const auto& ch : n.children)
    if (ch && !only_unions(*ch)) return false;
  return true;
}

void leaf_bounds(const csg::Node& n, const mat4& parent, Bounds& b) {
  const mat4 m = parent * n.transform;
  if (n.op == csg::Op::leaf && n.mesh) {
    for (const auto& p : n.mesh->positions) b.add(vec3(m * vec4(p, 1.0)));
  }
  for (const auto& ch : n.children)
    if (ch) leaf_bounds(*ch, m, b);
}

csg::NodePtr m_resize(ModuleCall& c) {
  auto a = c.bind({"newsize", "auto", "convexity"});
  double newsize[3] = {0, 0, 0};
  bool autosize[3] = {false, false, false};
  if (a[0].is_vector()) {
    const auto& v = a[0].as_vector();
    for (std::size_t i = 0; i < v.size() && i < 3; ++i) newsize[i] = v[i].is_number() ? v[i].as_number() : 0;
  } else if (a[0].is_number()) {
    newsize[0] = newsize[1] = newsize[2] = a[0].as_number();
  }
  if (a[1].is_vector()) {
    const auto& v = a[1].as_vector();
    for (std::size_t i = 0; i < v.size() && i < 3; ++i) autosize[i] = v[i].truthy();
  } else if (a[1].is_bool()) {
    autosize[0] = autosize[1] = autosize[2] = a[1].as_bool();
  }
  auto g = group_of(c.children(), c.loc(), "resize");
  if (!g) return nullptr;
  Bounds b;
  if (only_unions(*g)) {
    leaf_bounds(*g, mat4(1.0), b);
  } else {
    c.ev.step_exact_csg(*g, c.loc());
    for (const auto& part : csg::evaluate(g, c.ev.diagnostics())) b.add(part.mesh.bounds());
  }
  if (b.empty()) return g;
  const vec3 size = b.size();
  double scale[3] = {1, 1, 1};
  int maxi = 0;
  for (int i = 0; i < 3; ++i) {
    if (newsize[i] != 0) {
      if (size[i] == 0) {
        c.warn("Resize in direction normal to flat object is not implemented");
        return g;
      }
      scale[i] = newsize[i] / size[i];
    }
    if (newsize[i] > newsize[maxi]) maxi = i;
  }
  const double autoscale = newsize[maxi] != 0 ? newsize[maxi] / size[maxi] : 1.0;
  for (int i = 0; i < 3; ++i)
    if (newsize[i] == 0 && autosize[i]) scale[i] = autoscale;
  return csg::transformed(g, glm::scale(mat4(1.0), vec3(scale[0], scale[1], scale[2])));
}

// ---- booleans ----

csg::NodePtr boolean_op(ModuleCall& c, csg::Op op) {
  auto kids = c.children();
  if (kids.empty()) return nullptr;
  // One child is itself, except an assembly (a molecule) that union() is asked to merge.
  if (kids.size() == 1 && !(op == csg::Op::union_op && kids.front() && kids.front()->assembly)) return kids.front();
  return csg::make(op, std::move(kids), c.loc(), c.name());
}

csg::NodePtr m_union(ModuleCall& c) { return boolean_op(c, csg::Op::union_op); }
csg::NodePtr m_difference(ModuleCall& c) { return boolean_op(c, csg::Op::difference); }
csg::NodePtr m_intersection(ModuleCall& c) { return boolean_op(c, csg::Op::intersection); }
csg::NodePtr m_render(ModuleCall& c) {
  c.bind({"convexity"});
  return boolean_op(c, csg::Op::union_op);
}
csg::NodePtr m_group(ModuleCall& c) { return group_of(c.children(), c.loc(), "group"); }

}  // namespace

void add_geometry_modules(Builtins& b) {
  auto& m = b.modules;
  m["cube"] = m_cube;
  m["sphere"] = m_sphere;
  m["cylinder"] = m_cylinder;
  m["polyhedron"] = m_polyhedron;
  m["translate"] = m_translate;
  m["rotate"] = m_rotate;
  m["scale"] = m_scale;
  m["mirror"] = m_mirror;
  m["multmatrix"] = m_multmatrix;
  m["resize"] = m_resize;
  m["union"] = m_union;
  m["difference"] = m_difference;
  m["intersection"] = m_intersection;
  m["render"] = m_render;
  m["group"] = m_group;
}

}  // namespace r3d::lang
