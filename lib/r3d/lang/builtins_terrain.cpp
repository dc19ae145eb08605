// terrain(file, size, base, closed, center, step): an elevation grid (ESRI .asc, .csv, PNG heightmap)
// as a solid of a predictable size; heightfield(f, x, y, steps, closed, bottom): the surface
// z = f(x, y) of a function literal over a rectangle.
#include "r3d/core/cancel.h"
#include "r3d/io/dem_io.h"
#include "r3d/lang/solid_modules.h"
#include "r3d/modeling/height_solid.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace r3d::lang {
namespace {

// The points a terrain keeps at most (2048 x 2048: about 2 GB on the way to an image).
constexpr double kMaxTerrainPoints = 2048.0 * 2048.0;

bool pair_arg(const Value& v, double& a, double& b) {
  if (!v.is_vector() || v.as_vector().size() != 2) return false;
  const auto& e = v.as_vector();
  if (!e[0].is_number() || !e[1].is_number()) return false;
  a = e[0].as_number();
  b = e[1].as_number();
  return std::isfinite(a) && std::isfinite(b);
}

bool bool_arg(ModuleCall& c, const Value& v, const char* name, bool def) {
  if (v.is_undef()) return def;
  if (!v.is_bool()) c.fail(c.name() + "(): " + name + " must be true or false, not " + v.to_echo());
  return v.as_bool();
}

// size = [x, y, z]: the solid's extent. Without it: the grid's own (cellsize apart, heights as
// written, so 1:1 vertically).
csg::NodePtr m_terrain(ModuleCall& c) {
  auto a = c.bind({"file", "size"}, {"base", "closed", "center", "step"});
  c.warn_if_children();
  if (!a[0].is_string()) c.fail("terrain() needs file = \"name.asc\" (or .csv, .png)");
  const bool closed = bool_arg(c, a[3], "closed", true);
  const bool center = bool_arg(c, a[4], "center", false);
  const std::string path = c.ev.data_file(a[0].as_string(), c.loc());
  int step = 1;
  if (!a[5].is_undef()) {
    if (!a[5].is_number() || !(a[5].as_number() >= 1) || a[5].as_number() != std::floor(a[5].as_number()))
      c.fail("terrain(): step must be a whole number >= 1, not " + a[5].to_echo());
    step = int(std::min(a[5].as_number(), 1e6));
  }
  // Every kept point makes two triangles of the solid, and each takes a few hundred bytes on
  // the way to the image: a grid is refused before it is built (before it is decoded, for an
  // image: a few kilobytes of PNG can hold 4000 x 4000 pixels).
  auto refuse_if_too_large = [&](int rows, int columns) {
    const double kept_rows = std::ceil(double(rows) / step), kept_columns = std::ceil(double(columns) / step);
    if (kept_rows * kept_columns > kMaxTerrainPoints)
      c.fail("terrain(): the grid has " + std::to_string(rows) + " x " + std::to_string(columns) + " points" +
             (step > 1 ? ", " + fmt::format("{} x {}", kept_rows, kept_columns) + " with step = " + std::to_string(step)
                       : std::string()) +
             " (over 2048 x 2048); use step = n to keep every n-th row and column");
  };
  // The reader's errors point into the file, with a note at the call.
  auto reading = [&](auto&& read) {
    try {
      return read();
    } catch (const Error& e) {
      rethrow_if_cancelled();  // a deadline is not the file's error
      if (e.loc().line == 0) c.fail(e.message());
      c.ev.fail(e.message(), e.loc(), {Note("read by terrain()", c.loc())});
    }
  };
  if (const auto size = reading([&] { return height_image_size(path); })) refuse_if_too_large(size->first, size->second);
  HeightGrid g = reading([&] { return read_height_grid(path); });
  c.ev.step(c.loc(), g.z.size());
  refuse_if_too_large(g.rows, g.columns);
  // step = n: every n-th row and column from the first (a coarser model of a big DEM).
  if (step > 1) {
    const int n = step;
    HeightGrid coarse;
    coarse.columns = (g.columns - 1) / n + 1;
    coarse.rows = (g.rows - 1) / n + 1;
    coarse.cellsize = g.cellsize * n;
    for (int i = 0; i < coarse.rows; ++i)
      for (int j = 0; j < coarse.columns; ++j) coarse.z.push_back(g.at(i * n, j * n));
    if (coarse.rows < 2 || coarse.columns < 2)
      c.fail("terrain(): step = " + std::to_string(n) + " leaves fewer than 2 rows or columns of the " +
             std::to_string(g.rows) + " x " + std::to_string(g.columns) + " grid");
    g = std::move(coarse);
  }
  double lo = INFINITY, hi = -INFINITY;
  std::size_t missing = 0;
  for (double z : g.z) {
    if (!std::isfinite(z)) {
      ++missing;
      continue;
    }
    lo = std::min(lo, z);
    hi = std::max(hi, z);
  }
  if (missing == g.z.size()) c.fail("terrain(): '" + path + "' has no cell with data");
  const double relief = hi - lo;
  double sx = (g.columns - 1) * g.cellsize, sy = (g.rows - 1) * g.cellsize;
  // Below the lowest point a solid keeps a tenth of the relief (1 when flat) unless base= says.
  double base = closed ? (relief > 0 ? relief / 10 : 1) : 0, sz = 0;
  bool sized = false;
  if (!a[1].is_undef()) {
    double x, y, z;
    if (!a[1].get_vec3(x, y, z, NAN) || !a[1].is_vector() || a[1].as_vector().size() != 3 || !(x > 0 && y > 0 && z > 0))
      c.fail("terrain(): size must be [x, y, z] with every one positive, not " + a[1].to_echo());
    sx = x, sy = y, sz = z;
    sized = true;
    base = closed ? z / 10 : 0;
  }
  if (!a[2].is_undef()) {
    if (!a[2].is_number() || !(a[2].as_number() >= 0)) c.fail("terrain(): base must be a number >= 0, not " + a[2].to_echo());
    base = a[2].as_number();
  }
  if (closed && !(base > 0)) c.fail("terrain(): a closed terrain needs base > 0 (use closed=false for a surface on its own)");
  if (sized && base >= sz) c.fail("terrain(): base must be less than the height size[2]");
  // Heights: the lowest at base, the highest at size[2] (or base + relief unsized).
  const double scale = sized ? (relief > 0 ? (sz - base) / relief : 0) : 1;
  const double flat_top = sized ? sz : base;
  if (closed && missing) {
    c.warn("terrain(): " + std::to_string(missing) + " cell" + (missing == 1 ? "" : "s") +
           " without data set to the lowest elevation (closed=false leaves them out)");
  }
  for (double& z : g.z) {
    if (!std::isfinite(z)) {
      if (closed) z = base;
      continue;
    }
    z = relief > 0 ? base + (z - lo) * scale : flat_top;
  }
  HeightSolidOptions o;
  o.x0 = center ? -sx / 2 : 0;
  o.x1 = o.x0 + sx;
  o.y0 = center ? -sy / 2 : 0;
  o.y1 = o.y0 + sy;
  o.closed = closed;
  o.bottom = 0;
  Mesh m = height_solid(g, o);
  if (m.triangles.empty()) return nullptr;
  return csg::leaf(std::move(m), c.loc(), "terrain");
}

csg::NodePtr m_heightfield(ModuleCall& c) {
  auto a = c.bind({"f", "x", "y", "steps"}, {"closed", "bottom"});
  c.warn_if_children();
  if (!a[0].is_function())
    c.fail("heightfield() needs a function literal first, e.g. heightfield(function(x, y) x * y, ...), not " +
           std::string(a[0].type_name()));
  double x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  if (!a[1].is_undef() && (!pair_arg(a[1], x0, x1) || !(x1 > x0)))
    c.fail("heightfield(): x must be [a, b] with a < b, not " + a[1].to_echo());
  if (!a[2].is_undef() && (!pair_arg(a[2], y0, y1) || !(y1 > y0)))
    c.fail("heightfield(): y must be [c, d] with c < d, not " + a[2].to_echo());
  double nx = 32, ny = 32;
  if (a[3].is_number()) {
    nx = ny = a[3].as_number();
  } else if (!a[3].is_undef() && !pair_arg(a[3], nx, ny)) {
    c.fail("heightfield(): steps must be a number or [nx, ny], not " + a[3].to_echo());
  }
  if (!(nx >= 1 && ny >= 1 && nx == std::floor(nx) && ny == std::floor(ny) && nx * ny <= 4e6))
    c.fail("heightfield(): steps must be whole numbers >= 1 with at most 4 million cells, not " + a[3].to_echo());
  const bool closed = bool_arg(c, a[4], "closed", true);
  HeightGrid g;
  g.columns = int(nx) + 1;
  g.rows = int(ny) + 1;
  g.z.resize(std::size_t(g.columns) * g.rows);
  CallArgs args;
  args.loc = c.loc();
  args.name = "heightfield";
  args.list.resize(2);
  for (auto& arg : args.list) arg.loc = c.loc();
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.columns; ++j) {
      // Row 0 is the north edge (y = d), as in every height grid.
      const double x = j == g.columns - 1 ? x1 : x0 + (x1 - x0) * j / nx;
      const double y = i == g.rows - 1 ? y0 : y1 - (y1 - y0) * i / ny;
      args.list[0].value = Value::number(x);
      args.list[1].value = Value::number(y);
      c.ev.step(c.loc());
      const Value z = c.ev.call_function_value(a[0], args, c.caller);
      if (!z.is_number() || !std::isfinite(z.as_number()))
        c.fail("heightfield(): f(" + Value::number(x).to_echo() + ", " + Value::number(y).to_echo() + ") is " +
               z.to_echo() + ", not a finite number");
      g.z[std::size_t(i) * g.columns + j] = z.as_number();
      lo = std::min(lo, z.as_number());
      hi = std::max(hi, z.as_number());
    }
  HeightSolidOptions o;
  o.x0 = x0, o.x1 = x1, o.y0 = y0, o.y1 = y1;
  o.closed = closed;
  // The bottom: at z = 0 below a surface that stays above it, else a tenth of the relief (1 when
  // flat) under the lowest point.
  o.bottom = std::min(0.0, lo - (hi > lo ? (hi - lo) / 10 : 1));
  if (!a[5].is_undef()) {
    if (!a[5].is_number() || !std::isfinite(a[5].as_number())) c.fail("heightfield(): bottom must be a number, not " + a[5].to_echo());
    o.bottom = a[5].as_number();
    if (closed && !(o.bottom < lo))
      c.fail("heightfield(): bottom must be below the lowest value of f (" + Value::number(lo).to_echo() + ")");
  }
  Mesh m = height_solid(g, o);
  return csg::leaf(std::move(m), c.loc(), "heightfield");
}

}  // namespace

void add_terrain_modules(Builtins& b) {
  b.modules["terrain"] = m_terrain;
  b.modules["heightfield"] = m_heightfield;
}

}  // namespace r3d::lang
