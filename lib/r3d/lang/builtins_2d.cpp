// OpenSCAD 2021.01's 2D primitives and the modules that make or take 2D shapes. Argument
// handling follows OpenSCAD (primitives.cc, offset.cc, linearextrude.cc, rotateextrude.cc,
// projection.cc); the geometry is in csg/ (evaluate_2d, extrude, offset, projection).
#include "r3d/csg/evaluate_2d.h"
#include "r3d/csg/evaluate.h"
#include "r3d/csg/extrude.h"
#include "r3d/csg/offset_2d.h"
#include "r3d/csg/projection.h"
#include "r3d/lang/evaluator.h"
#include "r3d/lang/solid_modules.h"

#include <cmath>
#include <cstdio>

namespace r3d::lang {
namespace {

// A vector of exactly two finite numbers.
bool get_vec2(const Value& v, double& x, double& y) {
  if (!v.is_vector() || v.as_vector().size() != 2) return false;
  const auto& e = v.as_vector();
  return e[0].get_number(x) && e[1].get_number(y) && std::isfinite(x) && std::isfinite(y);
}

csg::NodePtr shape_leaf(ModuleCall& c, Polygon2d shape) {
  return csg::leaf2d(std::move(shape), c.loc(), c.name());
}

csg::NodePtr m_square(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"size", "center"});
  double x = 1, y = 1;
  if (a[0].is_number()) {
    x = y = a[0].as_number();
  } else if (!a[0].is_undef() && !get_vec2(a[0], x, y)) {
    x = y = 1;
    c.warn("Unable to convert square(size=" + a[0].to_echo() + ", ...) parameter to a number or a vec2 of numbers");
  }
  const bool center = a[1].is_bool() && a[1].as_bool();
  Polygon2d p;
  p.sanitized = true;
  if (x > 0 && y > 0 && std::isfinite(x) && std::isfinite(y)) {
    const double x0 = center ? -x / 2 : 0, y0 = center ? -y / 2 : 0;
    const double x1 = center ? x / 2 : x, y1 = center ? y / 2 : y;
    p.outlines.push_back({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
  }
  return shape_leaf(c, std::move(p));
}

csg::NodePtr m_circle(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"r"}, {"d"});
  double r = 1;
  if (a[1].is_number()) {
    if (a[0].is_number()) c.warn("Ignoring radius variable 'r' as diameter 'd' is defined too.");
    r = a[1].as_number() / 2;
  } else if (a[0].is_number()) {
    r = a[0].as_number();
  }
  Polygon2d p;
  p.sanitized = true;
  if (r > 0 && std::isfinite(r)) {
    const int n = circle_fragments(r, c.resolution());
    c.ev.step(c.loc(), std::uint64_t(n));  // its points, before they are made
    p.outlines.push_back(circle_outline(r, n));
  }
  return shape_leaf(c, std::move(p));
}

csg::NodePtr m_polygon(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"points", "paths", "convexity"});
  Polygon2d p;  // filled by the even-odd rule until evaluate_2d cleans it
  if (!a[0].is_vector()) {
    if (!a[0].is_undef()) c.warn("Unable to convert points = " + a[0].to_echo() + " to a vector of coordinates");
    return shape_leaf(c, std::move(p));
  }
  std::vector<vec2> points;
  const auto& pv = a[0].as_vector();
  for (std::size_t i = 0; i < pv.size(); ++i) {
    double x, y;
    if (!get_vec2(pv[i], x, y))
      c.fail("Unable to convert points[" + std::to_string(i) + "] = " + pv[i].to_echo() + " to a vec2 of numbers");
    points.emplace_back(x, y);
  }
  if (a[1].is_undef()) {
    if (points.size() >= 3) p.outlines.push_back(points);
  } else if (!a[1].is_vector()) {
    c.warn("Unable to convert paths = " + a[1].to_echo() + " to a vector of vectors of point indices");
  } else {
    const auto& paths = a[1].as_vector();
    for (std::size_t i = 0; i < paths.size(); ++i) {
      if (!paths[i].is_vector()) {
        c.warn("Unable to convert paths[" + std::to_string(i) + "] = " + paths[i].to_echo() +
               " to a vector of point indices");
        continue;
      }
      Outline2d o;
      bool ok = true;
      const auto& idx = paths[i].as_vector();
      for (std::size_t j = 0; j < idx.size() && ok; ++j) {
        const double k = idx[j].is_number() ? idx[j].as_number() : -1;
        if (!(k >= 0 && k < double(points.size()))) {
          c.warn("Point index " + idx[j].to_echo() + " is out of bounds (from paths[" + std::to_string(i) + "][" +
                 std::to_string(j) + "])");
          ok = false;
        } else {
          o.push_back(points[std::size_t(k)]);
        }
      }
      if (ok && o.size() >= 3) p.outlines.push_back(std::move(o));
    }
  }
  return shape_leaf(c, std::move(p));
}

// ---- modules taking 2D children ----

// The children's 2D shape (3D children are ignored with OpenSCAD's warning).
Polygon2d children_shape(ModuleCall& c) {
  auto kids = c.children();
  if (kids.empty()) return Polygon2d{{}, true};
  return csg::evaluate_2d(csg::make(csg::Op::group, std::move(kids), c.loc(), c.name()), c.ev.diagnostics());
}

csg::NodePtr m_linear_extrude(ModuleCall& c) {
  auto a = c.bind({"file", "layer", "height", "origin", "scale", "center", "twist", "slices"}, {"convexity"});
  // OpenSCAD: a number as the first positional argument is the height.
  const Value* height = &a[2];
  const bool first_is_height =
      height->is_undef() && !c.args.list.empty() && c.args.list[0].name.empty() && c.args.list[0].value.is_number();
  if (first_is_height) height = &c.args.list[0].value;
  csg::LinearExtrude p;
  if (height->is_number() && std::isfinite(height->as_number())) p.height = height->as_number();
  p.center = a[5].is_bool() && a[5].as_bool();
  if (a[6].is_number() && std::isfinite(a[6].as_number())) p.twist = a[6].as_number();
  if (a[7].is_number() && std::isfinite(a[7].as_number()) && a[7].as_number() >= 1)
    p.slices = int(std::fmin(a[7].as_number(), 1e6));
  double sx = 1, sy = 1;
  if (a[4].is_number()) sx = sy = a[4].as_number();
  else if (!a[4].is_undef() && !get_vec2(a[4], sx, sy)) sx = sy = 1;
  p.scale_x = std::isfinite(sx) && sx > 0 ? sx : 0;
  p.scale_y = std::isfinite(sy) && sy > 0 ? sy : 0;
  p.resolution = c.resolution();
  const Polygon2d shape = !first_is_height && !a[0].is_undef() ? extrude_file_shape(c, a[0], a[1], a[3], a[4])
                                                                : children_shape(c);
  // EvalOptions::max_steps: the extrusion makes about a shape's worth of points per slice.
  c.ev.step(c.loc(), shape.point_count() * (std::uint64_t(csg::linear_extrude_slices(shape, p)) + 1));
  // Planar walls between a clean outline and its scaled copy cannot cross; twisted or
  // unevenly scaled ones are split into triangles that might.
  Mesh solid = csg::linear_extrude(shape, p);
  return p.twist == 0 && p.scale_x == p.scale_y ? csg::valid_leaf(std::move(solid), c.loc(), c.name()) : csg::leaf(std::move(solid), c.loc(), c.name());
}

csg::NodePtr m_rotate_extrude(ModuleCall& c) {
  auto a = c.bind({"file", "layer", "origin", "scale"}, {"convexity", "angle"});
  double angle = 360;
  if (a[5].is_number() && std::isfinite(a[5].as_number())) angle = a[5].as_number();
  if (angle <= -360 || angle > 360) angle = 360;
  const Resolution res = c.resolution();
  const Polygon2d shape = a[0].is_undef() ? children_shape(c) : extrude_file_shape(c, a[0], a[1], a[2], a[3]);
  double min_x, max_x;
  if (csg::crosses_axis(shape, min_x, max_x)) {
    char range[96];
    std::snprintf(range, sizeof range, "(range is %.2f -> %.2f)", min_x, max_x);
    c.ev.diagnostics().add({Diagnostic::Severity::error,
                            "all points for rotate_extrude() must have the same X coordinate sign " +
                                std::string(range) + "; nothing is made",
                            c.loc(), {}});
    return csg::leaf(Mesh{}, c.loc(), c.name());
  }
  c.ev.step(c.loc(), shape.point_count() * (std::uint64_t(csg::rotate_extrude_fragments(shape, angle, res)) + 1));
  return csg::valid_leaf(csg::rotate_extrude(shape, angle, res), c.loc(), c.name());
}

csg::NodePtr m_offset(ModuleCall& c) {
  auto a = c.bind({"r"}, {"delta", "chamfer"});
  // No argument at all is offset(r = 1); r wins over delta.
  double delta = 1;
  csg::OffsetJoin join = csg::OffsetJoin::round;
  if (a[0].is_number()) {
    delta = a[0].as_number();
  } else if (a[1].is_number()) {
    delta = a[1].as_number();
    join = a[2].is_bool() && a[2].as_bool() ? csg::OffsetJoin::square : csg::OffsetJoin::miter;
  }
  const Resolution res = c.resolution();
  const Polygon2d shape = children_shape(c);
  if (!std::isfinite(delta)) return shape_leaf(c, Polygon2d{{}, true});
  Polygon2d out = csg::offset_2d(shape, delta, join, res, c.loc());
  // EvalOptions::max_steps: the points it makes. A round offset adds at least one at every
  // corner, so nested offsets double the points at each level (found by review).
  c.ev.step(c.loc(), out.point_count());
  return shape_leaf(c, std::move(out));
}

csg::NodePtr m_projection(ModuleCall& c) {
  auto a = c.bind({"cut"}, {"convexity"});
  const bool cut = a[0].is_bool() && a[0].as_bool();
  auto kids = c.children();
  if (kids.empty()) return nullptr;
  auto group = csg::make(csg::Op::group, std::move(kids), c.loc(), c.name());
  if (csg::operating_dimension(*group) == 2) {
    c.warn("Ignoring 2D child object for 3D operation");
    return shape_leaf(c, Polygon2d{{}, true});
  }
  c.ev.step_exact_csg(*group, c.loc());  // the cut evaluates its child exactly too
  if (cut) return shape_leaf(c, csg::evaluate_cut(group, c.ev.diagnostics(), c.loc()));
  Mesh solid;
  for (const auto& part : csg::evaluate(group, c.ev.diagnostics())) solid.append(part.mesh);
  return shape_leaf(c, csg::project_shadow(solid, c.loc()));
}

}  // namespace

void add_2d_modules(Builtins& b) {
  auto& m = b.modules;
  m["square"] = m_square;
  m["circle"] = m_circle;
  m["polygon"] = m_polygon;
  m["linear_extrude"] = m_linear_extrude;
  m["rotate_extrude"] = m_rotate_extrude;
  m["offset"] = m_offset;
  m["projection"] = m_projection;
}

}  // namespace r3d::lang
