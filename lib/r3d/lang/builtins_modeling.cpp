// render3d's modeling extensions (SPEC §2): torus(), bezier_curve(), bezier_spline(),
// bezier_patch(), teapot()/teacup()/teaspoon(), sweep(), and the deformations twist(), taper()
// and bend(). The geometry is in modeling/; this file checks arguments and makes leaves.
#include "r3d/csg/solids.h"
#include "r3d/lang/evaluator.h"
#include "r3d/modeling/bezier.h"
#include "r3d/modeling/deform.h"
#include "r3d/modeling/sweep.h"
#include "r3d/modeling/tea_set.h"
#include "r3d/modeling/torus.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace r3d::lang {
namespace {

constexpr double kMaxSteps = 10000;  // per curve segment or patch side

// A list of 2D or 3D points (2D ones get z = 0); dim is 3 when any point is 3D. `fail` reports.
template <class Fail>
std::vector<vec3> points_of(const Value& v, const std::string& what, int& dim, Fail&& fail) {
  if (!v.is_vector()) fail(what + " must be a list of [x, y] or [x, y, z] points, not " + v.to_echo());
  std::vector<vec3> out;
  dim = 2;
  const auto& list = v.as_vector();
  for (std::size_t i = 0; i < list.size(); ++i) {
    const Value& p = list[i];
    const bool ok = p.is_vector() && (p.as_vector().size() == 2 || p.as_vector().size() == 3);
    double x = 0, y = 0, z = 0;
    if (!ok || !p.get_vec3(x, y, z, 0.0) || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
      fail(what + "[" + std::to_string(i) + "] = " + p.to_echo() + " is not an [x, y] or [x, y, z] point");
    if (p.as_vector().size() == 3) dim = 3;
    out.emplace_back(x, y, z);
  }
  return out;
}

Value point_list(const std::vector<vec3>& pts, int dim) {
  ValueList out;
  for (const vec3& p : pts) {
    ValueList q{Value::number(p.x), Value::number(p.y)};
    if (dim == 3) q.push_back(Value::number(p.z));
    out.push_back(Value::vector(std::move(q)));
  }
  return Value::vector(std::move(out));
}

// A whole number in [lo, hi], or `def` when undef.
template <class Fail>
int count_of(const Value& v, const std::string& what, int def, double lo, double hi, Fail&& fail) {
  if (v.is_undef()) return def;
  if (!v.is_number() || !(v.as_number() >= lo && v.as_number() <= hi) || v.as_number() != std::floor(v.as_number()))
    fail(what + " must be a whole number from " + Value::number(lo).to_echo() + " to " + Value::number(hi).to_echo() +
         ", not " + v.to_echo());
  return int(v.as_number());
}

// ---- functions ----

Value f_bezier_curve(FunctionCall& c) {
  auto a = bind_args(c.ev, c.args, {"points", "steps"});
  auto fail = [&](const std::string& m) { c.ev.fail("bezier_curve(): " + m, c.args.loc); };
  int dim = 2;
  const std::vector<vec3> pts = points_of(a[0], "points", dim, fail);
  if (pts.size() < 2) fail("needs at least two control points");
  const int steps = count_of(a[1], "steps", 16, 1, kMaxSteps, fail);
  // de Casteljau costs n^2 per point.
  c.ev.step(c.args.loc, std::uint64_t(steps + 1) * pts.size() * pts.size());
  return point_list(bezier_curve(pts, steps), dim);
}

Value f_bezier_spline(FunctionCall& c) {
  auto a = bind_args(c.ev, c.args, {"points", "steps", "continuity", "degree"});
  auto fail = [&](const std::string& m) { c.ev.fail("bezier_spline(): " + m, c.args.loc); };
  int dim = 2;
  const std::vector<vec3> pts = points_of(a[0], "points", dim, fail);
  const int steps = count_of(a[1], "steps", 16, 1, kMaxSteps, fail);
  const int continuity = count_of(a[2], "continuity", 0, 0, 2, fail);
  const int degree = count_of(a[3], "degree", 3, 1, 64, fail);
  c.ev.step(c.args.loc, std::uint64_t(steps + 1) * pts.size() * std::uint64_t(degree + 1));
  try {
    return point_list(bezier_spline(pts, degree, continuity, steps), dim);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  return {};
}

// ---- solids ----

csg::NodePtr leaf_of(ModuleCall& c, std::shared_ptr<const Mesh> mesh) {
  if (!mesh || mesh->triangles.empty()) return nullptr;
  auto n = std::make_shared<csg::Node>();
  n->op = csg::Op::leaf;
  n->mesh = std::move(mesh);
  n->loc = c.loc();
  n->name = c.name();
  return n;
}

double number_arg(ModuleCall& c, const Value& v, const char* name, double def) {
  if (v.is_undef()) return def;
  if (!v.is_number() || !std::isfinite(v.as_number()))
    c.fail(c.name() + "(): " + name + " must be a number, not " + v.to_echo());
  return v.as_number();
}

csg::NodePtr m_torus(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"r1", "r2"});
  const double r1 = number_arg(c, a[0], "r1", 2), r2 = number_arg(c, a[1], "r2", 1);
  if (!(r2 > 0) || !(r1 > r2))
    c.fail("torus(): needs 0 < r2 < r1 (ring radius r1 = " + Value::number(r1).to_echo() + ", tube radius r2 = " +
           Value::number(r2).to_echo() + "); a thicker tube would pass through itself");
  const Resolution res = c.resolution();
  return leaf_of(c, c.ev.shared_mesh("torus", {r1, r2, res.fn, res.fa, res.fs},
                                     [&] { return make_torus(r1, r2, res); }));
}

csg::NodePtr m_bezier_patch(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"points", "steps"});
  auto fail = [&](const std::string& m) { c.fail("bezier_patch(): " + m); };
  if (!a[0].is_vector() || a[0].as_vector().size() < 2)
    fail("points must be a grid (a list of at least two rows of control points), not " + a[0].to_echo());
  BezierPatch patch;
  const auto& rows = a[0].as_vector();
  for (std::size_t i = 0; i < rows.size(); ++i) {
    int dim = 3;
    patch.grid.push_back(points_of(rows[i], "points[" + std::to_string(i) + "]", dim, fail));
    if (patch.grid.back().size() < 2 || patch.grid.back().size() != patch.grid[0].size())
      fail("every row needs the same number (2 or more) of control points; row " + std::to_string(i) + " has " +
           std::to_string(patch.grid.back().size()));
  }
  int su = 16, sv = 16;
  if (a[1].is_vector() && a[1].as_vector().size() == 2) {
    su = count_of(a[1].as_vector()[0], "steps[0]", 16, 1, kMaxSteps, fail);
    sv = count_of(a[1].as_vector()[1], "steps[1]", 16, 1, kMaxSteps, fail);
  } else {
    su = sv = count_of(a[1], "steps", 16, 1, kMaxSteps, fail);
  }
  // Each of the (su+1)(sv+1) points and normals evaluates the whole grid a few times.
  const std::uint64_t m = patch.grid.size(), n = patch.grid[0].size();
  c.ev.step(c.loc(), std::uint64_t(su + 1) * (sv + 1) * m * n * (m + n));
  return leaf_of(c, std::make_shared<const Mesh>(tessellate_patch(patch, su, sv)));
}

csg::NodePtr tea_piece(ModuleCall& c, TeaSet which) {
  c.warn_if_children();
  auto a = c.bind({"size", "steps"});
  auto fail = [&](const std::string& m) { c.fail(c.name() + "(): " + m); };
  const double size = number_arg(c, a[0], "size", 1);
  if (!(size > 0)) fail("size must be positive, not " + a[0].to_echo());
  const int steps = count_of(a[1], "steps", 8, 1, 256, fail);
  c.ev.step(c.loc(), std::uint64_t(steps) * steps * 32);
  return leaf_of(c, c.ev.shared_mesh(c.name(), {size, double(steps)},
                                     [&] { return make_tea_set(which, size, steps); }));
}

csg::NodePtr m_teapot(ModuleCall& c) { return tea_piece(c, TeaSet::teapot); }
csg::NodePtr m_teacup(ModuleCall& c) { return tea_piece(c, TeaSet::teacup); }
csg::NodePtr m_teaspoon(ModuleCall& c) { return tea_piece(c, TeaSet::teaspoon); }

csg::NodePtr m_sweep(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"profile", "path"});
  auto fail = [&](const std::string& m) { c.fail("sweep(): " + m); };
  int dim = 2;
  const std::vector<vec3> prof = points_of(a[0], "profile", dim, fail);
  if (dim != 2) fail("profile must be 2D points [x, y]");
  if (prof.size() < 3) fail("profile needs at least three points");
  const std::vector<vec3> path = points_of(a[1], "path", dim, fail);
  std::vector<vec2> profile;
  for (const vec3& p : prof) profile.emplace_back(p.x, p.y);
  c.ev.step(c.loc(), std::uint64_t(prof.size()) * path.size());
  Mesh m = sweep(profile, path);
  if (m.triangles.empty()) fail("path needs at least two distinct points");
  return leaf_of(c, std::make_shared<const Mesh>(std::move(m)));
}

// ---- deformations ----

int axis_arg(ModuleCall& c, const Value& v) {
  if (v.is_undef()) return 2;
  if (v.is_string() && v.as_string().size() == 1 && v.as_string()[0] >= 'x' && v.as_string()[0] <= 'z')
    return v.as_string()[0] - 'x';
  c.fail(c.name() + "(): axis must be \"x\", \"y\" or \"z\", not " + v.to_echo());
}

// The children evaluated (booleans done) to one closed mesh, deformed into one leaf. A leaf has
// one material, so colours inside are dropped (an outer color() applies); splitting by colour
// would make leaves that are not solids (a coloured cavity alone is inside out).
csg::NodePtr deformed_children(ModuleCall& c, const Deformation& d) {
  auto g = group_of(c.children(), c.loc(), c.name());
  if (!g) return nullptr;
  if (csg::operating_dimension(*g) != 3) c.fail(c.name() + "() deforms 3D children only");
  c.ev.step_exact_csg(*g, c.loc());
  Mesh m = csg::solid_mesh(g, c.ev.diagnostics());
  c.ev.step(c.loc(), m.triangle_count());
  if (d.kind == Deformation::Kind::bend && d.angle != 0 && !m.positions.empty()) {
    // Points at or beyond the bend's centre line (distance extent/angle from the axis, on the
    // side it bends to) would fold the solid through itself.
    const Bounds b = m.bounds();
    const int a = d.axis, toward = (d.axis + 1) % 3;
    const double r = (b.max[a] - b.min[a]) / radians(d.angle);
    if ((r > 0 && b.max[toward] >= r) || (r < 0 && b.min[toward] <= r))
      c.warn("bend(): the children reach the bend's centre line (" + std::string(1, char('x' + toward)) + " = " +
             Value::number(r).to_echo() + "); the result folds through itself");
  }
  // The refinement's size shows only as it is done: each triangle it makes is a step, and the
  // steps left cap it.
  const std::uint64_t budget = c.ev.steps_left();
  const std::size_t max_triangles = std::size_t(std::min<std::uint64_t>(budget, 4'000'000));
  try {
    auto out = std::make_shared<const Mesh>(deform(m, d, max_triangles));
    c.ev.step(c.loc(), out->triangle_count());
    return leaf_of(c, std::move(out));
  } catch (const std::length_error& e) {
    if (max_triangles < 4'000'000) c.ev.step(c.loc(), budget + 1);  // over max_steps
    c.fail(c.name() + "(): " + e.what() + "; ask for fewer slices");
  }
}

int slices_arg(ModuleCall& c, const Value& v) {
  return count_of(v, "slices", 0, 0, 10000, [&](const std::string& m) { c.fail(c.name() + "(): " + m); });
}

csg::NodePtr m_twist(ModuleCall& c) {
  auto a = c.bind({"angle", "axis"}, {"slices"});
  Deformation d;
  d.kind = Deformation::Kind::twist;
  d.angle = number_arg(c, a[0], "angle", 0);
  d.axis = axis_arg(c, a[1]);
  d.slices = slices_arg(c, a[2]);
  return deformed_children(c, d);
}

csg::NodePtr m_bend(ModuleCall& c) {
  auto a = c.bind({"angle", "axis"}, {"slices"});
  Deformation d;
  d.kind = Deformation::Kind::bend;
  d.angle = number_arg(c, a[0], "angle", 0);
  if (std::fabs(d.angle) > 360) c.fail("bend(): angle must be within -360..360 degrees, not " + a[0].to_echo());
  d.axis = axis_arg(c, a[1]);
  d.slices = slices_arg(c, a[2]);
  return deformed_children(c, d);
}

csg::NodePtr m_taper(ModuleCall& c) {
  auto a = c.bind({"scale", "axis"}, {"slices"});
  Deformation d;
  d.kind = Deformation::Kind::taper;
  double x = 1, y = 1, z;
  if (a[0].is_number()) x = y = a[0].as_number();
  else if (!a[0].is_undef() && !(a[0].is_vector() && a[0].as_vector().size() == 2 && a[0].get_vec3(x, y, z, 0)))
    c.fail("taper(): scale must be a number or [sx, sy], not " + a[0].to_echo());
  if (!(x > 0) || !(y > 0) || !std::isfinite(x) || !std::isfinite(y))
    c.fail("taper(): scale must be positive, not " + a[0].to_echo());
  d.scale = vec2(x, y);
  d.axis = axis_arg(c, a[1]);
  d.slices = slices_arg(c, a[2]);
  return deformed_children(c, d);
}

}  // namespace

void add_modeling_modules(Builtins& b) {
  b.functions["bezier_curve"] = f_bezier_curve;
  b.functions["bezier_spline"] = f_bezier_spline;
  b.modules["torus"] = m_torus;
  b.modules["bezier_patch"] = m_bezier_patch;
  b.modules["teapot"] = m_teapot;
  b.modules["teacup"] = m_teacup;
  b.modules["teaspoon"] = m_teaspoon;
  b.modules["sweep"] = m_sweep;
  b.modules["twist"] = m_twist;
  b.modules["taper"] = m_taper;
  b.modules["bend"] = m_bend;
}

}  // namespace r3d::lang
