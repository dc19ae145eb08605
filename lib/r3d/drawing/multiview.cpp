#include "r3d/drawing/multiview.h"

#include "r3d/core/diagnostics.h"
#include "r3d/core/error.h"
#include "r3d/core/names.h"
#include "r3d/core/thread_pool.h"
#include "r3d/csg/evaluate.h"
#include "r3d/text/text_shape.h"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <cctype>
#include <cmath>
#include <cstdlib>

namespace r3d {
namespace {

constexpr std::array<Named<SheetViewKind>, 4> kSheetViews{{{"front", SheetViewKind::front},
                                                          {"top", SheetViewKind::top},
                                                          {"right", SheetViewKind::right},
                                                          {"iso", SheetViewKind::iso}}};
constexpr std::array<Named<LineKind>, 4> kLineKinds{{{"visible", LineKind::visible},
                                                     {"hidden", LineKind::hidden},
                                                     {"thin", LineKind::thin},
                                                     {"center", LineKind::center}}};

// Sheet spacing, mm.
constexpr double kMargin = 12;
constexpr double kLabelSize = 3.5;
constexpr double kDimOffset = 8;     // dimension line from the view's edge
constexpr double kExtensionGap = 1.5;
constexpr double kArrow = 3, kArrowHalfWidth = 0.5;
// Limits of the union a drawing makes of overlapping objects.
constexpr std::size_t kMaxUnited = 128, kMaxUnitedTriangles = 200000;

// A view before placement: its frame and its extent in view-plane coordinates (world units).
struct PlannedView {
  SheetViewKind kind;
  std::string label;
  ViewFrame frame;
  vec2 lo, hi;
  bool hidden;
  vec2 size() const { return hi - lo; }
};

// Largest standard scale (1, 2 or 5 times a power of ten) not above limit.
double standard_scale(double limit) {
  double best = 1e-9;
  for (int e = -9; e <= 9; ++e)
    for (double m : {1.0, 2.0, 5.0}) {
      const double s = m * std::pow(10.0, e);
      if (s <= limit * (1 + 1e-12)) best = std::max(best, s);
    }
  return best;
}

// A length as drawings print it: up to three decimals, no trailing zeros.
std::string length_text(double v) {
  std::string s = fmt::format("{:.3f}", v);
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

// Width of a text on the sheet, from its glyph outlines (the font the PNG writer fills).
double text_width(const SheetText& t) {
  text::TextOptions o;
  o.text = t.text;
  o.size = t.size;
  double lo = INFINITY, hi = -INFINITY;
  Diagnostics ignored;  // the default font, as the PNG writer fills it
  try {
    for (const Polygon2d& g : text::make_text(o, ignored).glyphs)
      for (const Outline2d& outline : g.outlines)
        for (const vec2& p : outline) { lo = std::min(lo, p.x); hi = std::max(hi, p.x); }
  } catch (const Error&) {
    return 0.9 * t.size * double(t.text.size());  // no font at all: a generous guess
  }
  return hi >= lo ? hi : 0.0;
}

void add_arrow(Drawing& d, vec2 tip, vec2 dir) {
  const vec2 n(-dir.y, dir.x);
  d.fills.push_back({tip, tip - kArrow * dir + kArrowHalfWidth * n, tip - kArrow * dir - kArrowHalfWidth * n});
}

// A dimension between sheet points p and q (the object's extremes), drawn offset along
// `out` (a unit vector away from the view), with the world length as text.
void add_dimension(Drawing& d, vec2 p, vec2 q, vec2 out, double length) {
  const vec2 pd = p + kDimOffset * out, qd = q + kDimOffset * out;
  d.lines.push_back({p + kExtensionGap * out, pd + 2.0 * out, LineKind::thin});
  d.lines.push_back({q + kExtensionGap * out, qd + 2.0 * out, LineKind::thin});
  d.lines.push_back({pd, qd, LineKind::thin});
  const vec2 dir = glm::normalize(qd - pd);
  add_arrow(d, pd, -dir);
  add_arrow(d, qd, dir);
  SheetText t;
  t.text = length_text(length);
  t.size = kLabelSize;
  // ISO 129's aligned text: along the line, read from below or from the right, standing on
  // the line's upper (or left) side (y is down on the sheet).
  t.angle = std::abs(dir.x) >= std::abs(dir.y) ? 0.0 : 90.0;
  t.at = 0.5 * (pd + qd) + (t.angle == 0 ? vec2(0, -1) : vec2(-1, 0));
  d.texts.push_back(t);
}

// ISO 5456-2's symbol with its top-left corner at `at`: the front view of a truncated cone
// (narrow end on the left) and its end view seen from the left, two concentric circles,
// placed on the left of it in third angle and on the right in first angle.
void add_projection_symbol(Drawing& d, vec2 at, bool third) {
  const double big = 4, small = 2, length = 9, gap = 4;  // radii and lengths, mm
  const double cone_x = third ? at.x + 2 * big + gap : at.x, circles_x = third ? at.x + big : at.x + length + gap + big;
  const double cy = at.y + big;
  d.symbol_lines.push_back({{cone_x, cy - small}, {cone_x + length, cy - big}, LineKind::visible});
  d.symbol_lines.push_back({{cone_x + length, cy - big}, {cone_x + length, cy + big}, LineKind::visible});
  d.symbol_lines.push_back({{cone_x + length, cy + big}, {cone_x, cy + small}, LineKind::visible});
  d.symbol_lines.push_back({{cone_x, cy + small}, {cone_x, cy - small}, LineKind::visible});
  d.symbol_circles.push_back({{circles_x, cy}, big});
  d.symbol_circles.push_back({{circles_x, cy}, small});
  // The common axis, thin, through both views.
  d.symbol_lines.push_back({{std::min(cone_x, circles_x - big) - 1.5, cy}, {std::max(cone_x + length, circles_x + big) + 1.5, cy}, LineKind::thin});
  d.symbol_lines.push_back({{circles_x, cy - big - 1.5}, {circles_x, cy + big + 1.5}, LineKind::thin});
}

// Joins hidden lines that meet end to end into chains (reorienting them to run along the
// chain) and gives each the distance along its chain where it starts, modulo the pattern.
void chain_dashes(std::vector<SheetLine>& lines, std::size_t first, std::size_t count) {
  constexpr double kJoin = 1e-6;  // mm: endpoints this close are one joint
  auto key = [](const vec2& p) { return std::pair<long long, long long>(std::llround(p.x / kJoin), std::llround(p.y / kJoin)); };
  std::map<std::pair<long long, long long>, std::vector<std::size_t>> at;
  std::vector<std::size_t> hidden;
  for (std::size_t i = first; i < first + count; ++i)
    if (lines[i].kind == LineKind::hidden) {
      hidden.push_back(i);
      at[key(lines[i].a)].push_back(i);
      at[key(lines[i].b)].push_back(i);
    }
  std::vector<char> used(lines.size(), 0);
  const double period = kHiddenDash + kHiddenGap;
  auto walk = [&](std::size_t start, vec2 from) {
    double phase = 0;
    std::size_t i = start;
    while (true) {
      used[i] = 1;
      SheetLine& l = lines[i];
      if (key(l.a) != key(from)) std::swap(l.a, l.b);
      l.dash_phase = std::fmod(phase, period);
      phase += glm::length(l.b - l.a);
      // Continue only through a joint of exactly two lines (a branch ends the chain).
      const auto& next = at[key(l.b)];
      if (next.size() != 2) return;
      const std::size_t j = next[0] == i ? next[1] : next[0];
      if (used[j]) return;
      from = l.b;
      i = j;
    }
  };
  // Chains from their free ends first, then closed loops.
  for (std::size_t i : hidden)
    for (const vec2& end : {lines[i].a, lines[i].b})
      if (!used[i] && at[key(end)].size() != 2) walk(i, end);
  for (std::size_t i : hidden)
    if (!used[i]) walk(i, lines[i].a);
}

// Centre lines for the circles among lines[first, first + count): closed chains of 8 or more
// pieces whose corners are all one distance from their centroid (a tessellated circle seen
// end on). Concentric circles share one pair of lines, reaching 3 mm past the largest.
void add_center_lines(std::vector<SheetLine>& lines, std::size_t first, std::size_t count) {
  constexpr double kJoin = 1e-6;
  auto key = [](const vec2& p) { return std::pair<long long, long long>(std::llround(p.x / kJoin), std::llround(p.y / kJoin)); };
  std::map<std::pair<long long, long long>, std::vector<std::size_t>> at;
  for (std::size_t i = first; i < first + count; ++i) {
    at[key(lines[i].a)].push_back(i);
    at[key(lines[i].b)].push_back(i);
  }
  std::vector<char> used(lines.size(), 0);
  struct Circle { vec2 c; double r; };
  std::vector<Circle> circles;
  for (std::size_t start = first; start < first + count; ++start) {
    if (used[start]) continue;
    // Walk from start's b end through joints of exactly two lines; a circle comes back to a.
    std::vector<vec2> corners{lines[start].a};
    std::size_t i = start;
    vec2 end = lines[start].b;
    used[i] = 1;
    bool closed = false;
    while (true) {
      const auto& next = at[key(end)];
      if (next.size() != 2) break;
      if (key(end) == key(lines[start].a)) { closed = true; break; }
      corners.push_back(end);
      const std::size_t j = next[0] == i ? next[1] : next[0];
      if (used[j]) break;
      used[j] = 1;
      end = key(lines[j].a) == key(end) ? lines[j].b : lines[j].a;
      i = j;
    }
    if (!closed || corners.size() < 8) continue;
    vec2 c(0);
    for (const vec2& p : corners) c += p;
    c /= double(corners.size());
    double rmin = INFINITY, rmax = 0;
    for (const vec2& p : corners) { rmin = std::min(rmin, glm::length(p - c)); rmax = std::max(rmax, glm::length(p - c)); }
    if (rmax < 0.5 || rmax - rmin > 1e-6 * rmax) continue;  // too small to mark, or no circle
    bool merged = false;
    for (Circle& o : circles)
      if (glm::length(o.c - c) < 1e-6) { o.r = std::max(o.r, rmax); merged = true; }
    if (!merged) circles.push_back({c, rmax});
  }
  const double period = kCenterPattern[0] + kCenterPattern[1] + kCenterPattern[2] + kCenterPattern[3];
  for (const Circle& o : circles) {
    const double half = o.r + 3;
    // The short dash's middle on the centre: the pattern is 10 mm in there.
    const double phase = std::fmod(std::fmod(10 - half, period) + period, period);
    lines.push_back({o.c - vec2(half, 0), o.c + vec2(half, 0), LineKind::center, phase});
    lines.push_back({o.c - vec2(0, half), o.c + vec2(0, half), LineKind::center, phase});
  }
}

// The solids of a closed object: its pieces by index when it is closed by index, as each
// piece then is (balls and sticks that touch stay apart: two half-bonds share their end
// disc's positions), else by position (a mesh whose vertices were split for hard-edged normals).
std::vector<Mesh> solid_pieces(const Mesh& mesh) {
  if (closed_surface(mesh)) return connected_pieces(mesh, {});
  return connected_pieces(mesh, welded_ids(mesh));
}

// The scene a drawing shows: with merge, the pieces of its closed objects that meet another
// are united exactly into one solid (open surfaces stay apart: they bound no volume to unite).
Scene drawn_scene(const Scene& scene, bool merge, Diagnostics& diagnostics) {
  if (!merge) return scene;
  auto closed = [](const Object& o) { return !o.two_sided && !o.mesh->triangles.empty(); };
  auto touches = [](const Bounds& a, const Bounds& b) {
    return a.min.x <= b.max.x && b.min.x <= a.max.x && a.min.y <= b.max.y && b.min.y <= a.max.y &&
           a.min.z <= b.max.z && b.min.z <= a.max.z;
  };
  struct Piece {
    std::size_t object;
    Mesh mesh;
    Bounds box;
  };
  std::vector<Piece> pieces;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (closed(scene.objects[i]))
      for (Mesh& m : solid_pieces(*scene.objects[i].mesh)) {
        const Bounds box = m.bounds();
        pieces.push_back({i, std::move(m), box});
      }
  // Only pieces whose boxes meet another piece's need uniting. The boxes are swept along the
  // scene's longest axis (a model of thousands of separate parts is no n^2 affair), and the
  // sweep stops once there are more than a drawing will unite.
  Bounds all;
  for (const Piece& p : pieces) all.add(p.box);
  const vec3 size = all.empty() ? vec3(0) : all.size();
  const int axis = size.x >= size.y && size.x >= size.z ? 0 : size.y >= size.z ? 1 : 2;
  std::vector<std::size_t> order(pieces.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return pieces[a].box.min[axis] < pieces[b].box.min[axis] || (pieces[a].box.min[axis] == pieces[b].box.min[axis] && a < b);
  });
  std::vector<bool> meets(pieces.size(), false);
  std::size_t count = 0, triangles = 0;
  auto mark = [&](std::size_t i) {
    if (meets[i]) return;
    meets[i] = true;
    ++count;
    triangles += pieces[i].mesh.triangles.size();
  };
  for (std::size_t a = 0; a < order.size() && count <= kMaxUnited; ++a)
    for (std::size_t b = a + 1; b < order.size() && pieces[order[b]].box.min[axis] <= pieces[order[a]].box.max[axis]; ++b)
      if (touches(pieces[order[a]].box, pieces[order[b]].box)) mark(order[a]), mark(order[b]);
  if (count < 2) return scene;
  // Exact unions of many solids take long (CGAL); a drawing should not.
  if (count > kMaxUnited || triangles > kMaxUnitedTriangles) {
    diagnostics.warn(count > kMaxUnited ? "more than " + std::to_string(kMaxUnited) +
                                                " overlapping solids are too many to unite for a drawing; each is drawn on its own"
                                          : std::to_string(count) + " overlapping solids (" + std::to_string(triangles) +
                                                " triangles) are too many to unite for a drawing; each is drawn on its own");
    return scene;
  }
  std::vector<csg::NodePtr> solids;
  Scene out;
  std::vector<bool> taken(scene.objects.size(), false);  // some piece of it goes into the union
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (meets[i]) {
      const Object& o = scene.objects[pieces[i].object];
      solids.push_back(csg::leaf(std::move(pieces[i].mesh), o.loc, o.name));
      taken[pieces[i].object] = true;
    }
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (!taken[i]) out.objects.push_back(scene.objects[i]);
  for (std::size_t i = 0; i < pieces.size(); ++i)
    if (!meets[i] && taken[pieces[i].object]) out.add(std::move(pieces[i].mesh), scene.objects[pieces[i].object].material,
                                                      scene.objects[pieces[i].object].name);
  Diagnostics found;
  Mesh united;
  try {
    for (csg::Part& p : csg::evaluate(csg::make(csg::Op::union_op, solids), found)) united.append(p.mesh);
  } catch (const GeometryError& e) {
    diagnostics.warn("the objects could not be united (" + e.message() + "); each is drawn on its own");
    return scene;
  }
  // The union's own warnings are about the drawing as a whole, as the ones above.
  for (const Diagnostic& d : found.all()) diagnostics.warn(d.message);
  out.add(std::move(united), {}, "union");
  return out;
}

}  // namespace

std::size_t Drawing::count(LineKind kind) const {
  return std::size_t(std::count_if(lines.begin(), lines.end(), [&](const SheetLine& l) { return l.kind == kind; }));
}

const SheetView* Drawing::view(SheetViewKind kind) const {
  for (const auto& v : views)
    if (v.kind == kind) return &v;
  return nullptr;
}

const char* line_kind_name(LineKind kind) { return name_of(kLineKinds, kind); }
LineKind parse_line_kind(std::string_view name, std::string_view what) {
  if (const auto k = find_named(kLineKinds, name)) return *k;
  throw UsageError(std::string(what) + ": expected " + named_list(kLineKinds) + ", got '" + std::string(name) + "'");
}
const char* sheet_view_name(SheetViewKind kind) { return name_of(kSheetViews, kind); }
std::optional<SheetViewKind> parse_sheet_view(std::string_view name) { return find_named(kSheetViews, name); }

std::string scale_label(double scale) {
  if (scale >= 1) return length_text(scale) + ":1";
  return "1:" + length_text(1 / scale);
}

double parse_scale(const std::string& text) {
  auto positive = [](const std::string& t, double& out) {
    if (t.empty() || std::isspace(static_cast<unsigned char>(t[0]))) return false;
    char* end = nullptr;
    out = std::strtod(t.c_str(), &end);
    return end == t.c_str() + t.size() && std::isfinite(out) && out > 0;
  };
  const auto colon = text.find(':');
  double p = 0, q = 1;
  const bool ok = colon == std::string::npos ? positive(text, p)
                                             : positive(text.substr(0, colon), p) && positive(text.substr(colon + 1), q);
  if (!ok) throw UsageError("scale: expected a ratio like 1:2 or 2:1, or a positive factor, got '" + text + "'");
  return p / q;
}

Drawing draw_views(const Scene& input, const DrawingOptions& options, Diagnostics& diagnostics) {
  if (!(options.scale >= 0) || !std::isfinite(options.scale))
    throw UsageError("views: the scale must be a positive number, got " + fmt::format("{}", options.scale));
  if (!(options.crease_degrees >= 0 && options.crease_degrees <= 180))
    throw UsageError("views: the crease angle must be 0..180 degrees");
  const Bounds b = input.bounds();
  if (b.empty() || !std::isfinite(b.min.x + b.min.y + b.min.z + b.max.x + b.max.y + b.max.z))
    throw GeometryError("views: the scene has no geometry to draw");
  Drawing d;
  const Scene scene = drawn_scene(input, options.merge, diagnostics);

  // The principal views share the scene's box, so their extents line up exactly.
  std::vector<PlannedView> plan;
  const ViewFrame front = ViewFrame::looking_from({0, -1, 0}, {0, 0, 1});
  const ViewFrame top = ViewFrame::looking_from({0, 0, 1}, {0, 1, 0});
  const ViewFrame right = ViewFrame::looking_from({1, 0, 0}, {0, 0, 1});
  plan.push_back({SheetViewKind::front, "FRONT", front, {b.min.x, b.min.z}, {b.max.x, b.max.z}, options.hidden});
  plan.push_back({SheetViewKind::top, "TOP", top, {b.min.x, b.min.y}, {b.max.x, b.max.y}, options.hidden});
  plan.push_back({SheetViewKind::right, "RIGHT", right, {b.min.y, b.min.z}, {b.max.y, b.max.z}, options.hidden});
  if (options.iso) {
    const ViewFrame iso = ViewFrame::looking_from({1, -1, 1}, {0, 0, 1});
    vec2 lo(INFINITY), hi(-INFINITY);
    for (const Object& o : scene.objects)
      for (const vec3& p : o.mesh->positions) {
        lo = glm::min(lo, iso.project(p));
        hi = glm::max(hi, iso.project(p));
      }
    plan.push_back({SheetViewKind::iso, "ISOMETRIC", iso, lo, hi, false});
  }
  const PlannedView &pf = plan[0], &pt = plan[1], &pr = plan[2];
  const vec2 iso_size = options.iso ? plan[3].size() : vec2(0);

  // Grid of two columns and two rows (world units): third angle [top iso / front right],
  // first angle [right front / iso top].
  const bool third = options.angle == ProjectionAngle::third;
  const double gap = options.dimensions ? 30 : 20;
  // Label baselines below a view: further under the views dimensioned below (front, right).
  auto label_drop = [&](SheetViewKind kind) {
    return options.dimensions && (kind == SheetViewKind::front || kind == SheetViewKind::right) ? 20.0 : 8.0;
  };
  const double col_x = pf.size().x, col_side = std::max(pr.size().x, iso_size.x);
  const double row_z = pf.size().y, row_top = std::max(pt.size().y, iso_size.y);
  const double world_w = col_x + col_side, world_h = row_z + row_top;
  double s = options.scale;
  if (s == 0) {
    const double room_w = options.max_width - gap - (options.dimensions ? 20 : 0);
    const double room_h = options.max_height - gap - label_drop(SheetViewKind::front) - 10;
    double limit = INFINITY;
    if (world_w > 0) limit = std::min(limit, room_w / world_w);
    if (world_h > 0) limit = std::min(limit, room_h / world_h);
    if (!std::isfinite(limit) || limit <= 0) limit = 1;
    s = standard_scale(limit);
  }

  // Column and row origins on a provisional sheet (y down); shifted into the margin at the end.
  const double c0w = (third ? col_x : col_side) * s, r0h = (third ? row_top : row_z) * s;
  const double x_col0 = 0, x_col1 = c0w + gap, y_row0 = 0, y_row1 = r0h + gap;
  d.scale = s;
  d.angle = options.angle;
  // The views' lines, one view per thread (each view is computed alone, so the same result).
  std::vector<std::vector<ViewLine>> view_lines(plan.size());
  parallel_for(plan.size(), options.threads, [&](std::size_t i) {
    HiddenLineOptions hl;
    hl.crease_degrees = options.crease_degrees;
    hl.hidden = plan[i].hidden;
    view_lines[i] = hidden_lines(scene, plan[i].frame, hl);
  });
  for (std::size_t vi = 0; vi < plan.size(); ++vi) {
    const PlannedView& v = plan[vi];
    const vec2 size = v.size() * s;
    // Place each view's box: aligned to the neighbour it shares an axis with.
    double x, y;  // the box's top-left corner
    if (v.kind == SheetViewKind::front) {
      x = third ? x_col0 : x_col1;
      y = third ? y_row1 : y_row0 + r0h - size.y;
    } else if (v.kind == SheetViewKind::top) {
      x = third ? x_col0 : x_col1;
      y = third ? y_row0 + r0h - size.y : y_row1;
    } else if (v.kind == SheetViewKind::right) {
      x = third ? x_col1 : x_col0 + c0w - size.x;
      y = third ? y_row1 : y_row0 + r0h - size.y;
    } else {  // iso: the free corner
      x = third ? x_col1 : x_col0 + c0w - size.x;
      y = third ? y_row0 + r0h - size.y : y_row1;
    }
    SheetView sv;
    sv.kind = v.kind;
    sv.frame = v.frame;
    sv.lo = {x, y};
    sv.hi = {x + size.x, y + size.y};
    // View-plane (u, v) -> sheet (x + (u - lo.u) s, y + (hi.v - v) s).
    sv.origin = {x - v.lo.x * s, y + v.hi.y * s};
    sv.first_line = d.lines.size();
    for (const ViewLine& l : view_lines[vi]) {
      auto to_sheet = [&](const vec2& p) { return vec2(sv.origin.x + p.x * s, sv.origin.y - p.y * s); };
      d.lines.push_back({to_sheet(l.a), to_sheet(l.b), l.hidden ? LineKind::hidden : LineKind::visible});
    }
    if (options.center_lines && v.kind != SheetViewKind::iso) add_center_lines(d.lines, sv.first_line, d.lines.size() - sv.first_line);
    sv.line_count = d.lines.size() - sv.first_line;
    chain_dashes(d.lines, sv.first_line, sv.line_count);
    d.views.push_back(sv);
    d.texts.push_back({{0.5 * (sv.lo.x + sv.hi.x), sv.hi.y + label_drop(v.kind)}, v.label, kLabelSize, 0, true});
  }
  if (options.dimensions) {
    const SheetView &f = *d.view(SheetViewKind::front), &r = *d.view(SheetViewKind::right);
    const vec3 size = b.size();
    add_dimension(d, {f.lo.x, f.hi.y}, {f.hi.x, f.hi.y}, {0, 1}, size.x);   // width under the front view
    add_dimension(d, {f.lo.x, f.hi.y}, {f.lo.x, f.lo.y}, {-1, 0}, size.z);  // height left of it
    add_dimension(d, {r.lo.x, r.hi.y}, {r.hi.x, r.hi.y}, {0, 1}, size.y);   // depth under the right view
  }

  // The sheet: everything's extent plus a margin, with a title line at the bottom.
  vec2 lo(INFINITY), hi(-INFINITY);
  auto add = [&](const vec2& p) { lo = glm::min(lo, p); hi = glm::max(hi, p); };
  for (const auto& v : d.views) { add(v.lo); add(v.hi); }
  for (const auto& l : d.lines) { add(l.a); add(l.b); }
  for (const auto& t : d.texts) {
    const double w = text_width(t), h = t.size;
    if (t.angle == 0) {
      add(t.at + vec2(t.centred ? -w / 2 : 0, -h));
      add(t.at + vec2(t.centred ? w / 2 : w, 0.3 * h));
    } else {
      add(t.at + vec2(-h, t.centred ? w / 2 : 0));
      add(t.at + vec2(0.3 * h, t.centred ? -w / 2 : -w));
    }
  }
  const std::string title = std::string(third ? "THIRD" : "FIRST") + " ANGLE PROJECTION   SCALE " + scale_label(s);
  const SheetText title_text{{0, 0}, title, kLabelSize, 0, false};
  hi.x = std::max(hi.x, lo.x + text_width(title_text));
  const vec2 shift = vec2(kMargin) - lo;
  for (auto& v : d.views) { v.lo += shift; v.hi += shift; v.origin += shift; }
  for (auto& l : d.lines) { l.a += shift; l.b += shift; }
  for (auto& f : d.fills)
    for (auto& p : f) p += shift;
  for (auto& t : d.texts) t.at += shift;
  d.width = hi.x - lo.x + 2 * kMargin;
  const double title_y = hi.y - lo.y + kMargin + 8 + kLabelSize;
  d.height = title_y + kMargin;
  d.texts.push_back({{kMargin, title_y}, title, kLabelSize, 0, false});
  // The symbol after the title, its centre line on the capitals' middle.
  const double symbol_x = kMargin + text_width(title_text) + 10;  // room for wider SVG fonts
  add_projection_symbol(d, {symbol_x, title_y - kLabelSize / 2 - 4}, third);
  d.width = std::max(d.width, symbol_x + 8 + 4 + 9 + 1.5 + kMargin);
  return d;
}

}  // namespace r3d
