#include "r3d/text/text_shape.h"

#include "r3d/core/error.h"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H
#include <hb-ft.h>
#include <hb.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

namespace r3d::text {
namespace {

// OpenSCAD loads every glyph at this one character size (26.6 points at 100 dpi: about
// 2170 pixels per em) and scales the hinted outline by size / kCharSize afterwards. Using the
// same size and load flags gives the same integer outlines from the same FreeType.
constexpr FT_F26Dot6 kCharSize = 100000;
constexpr FT_UInt kDpi = 100;

// FreeType objects are shared by the whole process and used under one lock.
std::mutex ft_mutex;

FT_Library library() {
  static FT_Library lib = [] {
    FT_Library l = nullptr;
    if (FT_Init_FreeType(&l)) throw Error("FreeType could not be initialised");
    return l;
  }();
  return lib;
}

// Faces stay open for the process (a handful of fonts at most), sized once.
FT_Face open_face(const FontMatch& font) {
  static std::map<std::pair<std::string, int>, FT_Face> faces;
  auto& face = faces[{font.file, font.index}];
  if (!face) {
    FT_Face f = nullptr;
    if (FT_New_Face(library(), font.file.c_str(), font.index, &f))
      throw Error("FreeType could not open the font file " + font.file);
    if (!FT_IS_SCALABLE(f) || FT_Set_Char_Size(f, 0, kCharSize, kDpi, kDpi)) {
      FT_Done_Face(f);
      throw Error("the font " + font.describe() + " has no scalable outlines");
    }
    face = f;
  }
  return face;
}

// Collects one glyph's contours, flattening each Bezier segment into `segments` chords at
// equal parameter steps (OpenSCAD's way), in world units.
struct OutlineSink {
  Polygon2d shape;
  vec2 origin;
  double scale;
  int segments;
  vec2 last{0.0};

  vec2 to_world(const FT_Vector* v) const { return origin + vec2(double(v->x), double(v->y)) * scale; }
  void add(const vec2& p) {
    shape.outlines.back().push_back(p);
    last = p;
  }

  static int move_to(const FT_Vector* to, void* user) {
    auto& s = *static_cast<OutlineSink*>(user);
    s.shape.outlines.emplace_back();
    s.add(s.to_world(to));
    return 0;
  }
  static int line_to(const FT_Vector* to, void* user) {
    auto& s = *static_cast<OutlineSink*>(user);
    s.add(s.to_world(to));
    return 0;
  }
  static int conic_to(const FT_Vector* control, const FT_Vector* to, void* user) {
    auto& s = *static_cast<OutlineSink*>(user);
    const vec2 p0 = s.last, c = s.to_world(control), p1 = s.to_world(to);
    for (int i = 1; i <= s.segments; ++i) {
      const double t = double(i) / s.segments, u = 1 - t;
      s.add(u * u * p0 + 2 * u * t * c + t * t * p1);
    }
    return 0;
  }
  static int cubic_to(const FT_Vector* c1, const FT_Vector* c2, const FT_Vector* to, void* user) {
    auto& s = *static_cast<OutlineSink*>(user);
    const vec2 p0 = s.last, a = s.to_world(c1), b = s.to_world(c2), p1 = s.to_world(to);
    for (int i = 1; i <= s.segments; ++i) {
      const double t = double(i) / s.segments, u = 1 - t;
      s.add(u * u * u * p0 + 3 * u * u * t * a + 3 * u * t * t * b + t * t * t * p1);
    }
    return 0;
  }
};

// A glyph's contours; FreeType closes each contour by returning to its start, which the
// closed outline does not repeat.
Polygon2d glyph_outlines(FT_Outline& outline, const vec2& origin, double scale, int segments) {
  OutlineSink sink{{}, origin, scale, segments};
  FT_Outline_Funcs funcs{};
  funcs.move_to = &OutlineSink::move_to;
  funcs.line_to = &OutlineSink::line_to;
  funcs.conic_to = &OutlineSink::conic_to;
  funcs.cubic_to = &OutlineSink::cubic_to;
  if (FT_Outline_Decompose(&outline, &funcs, &sink)) return {};
  auto& outlines = sink.shape.outlines;
  for (auto& o : outlines)
    if (o.size() > 1 && o.front() == o.back()) o.pop_back();
  outlines.erase(std::remove_if(outlines.begin(), outlines.end(), [](const Outline2d& o) { return o.size() < 3; }),
                 outlines.end());
  return std::move(sink.shape);
}

struct BufferDeleter {
  void operator()(hb_buffer_t* b) const { hb_buffer_destroy(b); }
};
struct FontDeleter {
  void operator()(hb_font_t* f) const { hb_font_destroy(f); }
};

}  // namespace

int curve_segments_from_fragments(int fragments) { return std::max(fragments / 8 + 1, 2); }

TextShape make_text(const TextOptions& o, Diagnostics& diagnostics) {
  TextShape out;
  out.font = find_font(o.font);
  const std::string asked = o.font.empty() ? kDefaultFont : o.font;
  if (!out.font.family_matched || !out.font.style_matched)
    diagnostics.warn("font \"" + asked + "\" is not installed; using " + out.font.describe());
  if (o.text.empty()) return out;

  std::lock_guard lock(ft_mutex);
  FT_Face face = open_face(out.font);

  std::unique_ptr<hb_buffer_t, BufferDeleter> buf(hb_buffer_create());
  hb_buffer_add_utf8(buf.get(), o.text.data(), int(o.text.size()), 0, int(o.text.size()));
  if (!o.direction.empty()) {
    const hb_direction_t d = hb_direction_from_string(o.direction.data(), int(o.direction.size()));
    if (d == HB_DIRECTION_INVALID) diagnostics.warn("unknown text direction \"" + o.direction + "\"; using the script's");
    else hb_buffer_set_direction(buf.get(), d);
  }
  if (!o.script.empty()) hb_buffer_set_script(buf.get(), hb_script_from_string(o.script.data(), int(o.script.size())));
  if (!o.language.empty())
    hb_buffer_set_language(buf.get(), hb_language_from_string(o.language.data(), int(o.language.size())));
  hb_buffer_guess_segment_properties(buf.get());  // whatever was not given, from the text
  std::unique_ptr<hb_font_t, FontDeleter> font(hb_ft_font_create_referenced(face));
  hb_shape(font.get(), buf.get(), nullptr, 0);

  unsigned n = 0;
  const hb_glyph_info_t* info = hb_buffer_get_glyph_infos(buf.get(), &n);
  const hb_glyph_position_t* pos = hb_buffer_get_glyph_positions(buf.get(), &n);
  // Outlines scale by size / kCharSize; OpenSCAD scales HarfBuzz positions and the alignment
  // metrics by 1.024 less (measured: advances are exactly 1/1.024 of the outline scale).
  const double scale = o.size / double(kCharSize);
  const double layout_scale = scale / 1.024;
  const int segments = std::max(o.curve_segments, 1);
    vec2 pen(0.0);
  // The extent above and below the baseline for valign: grid-fitted glyph boxes (26.6 units
  // rounded out to whole pixels), with the baseline always inside.
  double ascent = 0, descent = 0;
  // Vertical text aligns horizontally by the widest grid-fitted glyph box (measured).
  double widest = 0;
  for (unsigned i = 0; i < n; ++i) {
    const vec2 offset = pen + vec2(pos[i].x_offset, pos[i].y_offset);
    pen += vec2(pos[i].x_advance, pos[i].y_advance) * o.spacing;
    if (FT_Load_Glyph(face, info[i].codepoint, FT_LOAD_DEFAULT) || face->glyph->format != FT_GLYPH_FORMAT_OUTLINE)
      continue;
    FT_BBox box;
    FT_Outline_Get_CBox(&face->glyph->outline, &box);
    ascent = std::max(ascent, double((box.yMax + 63) & -64));
    descent = std::min(descent, double(box.yMin & -64));
    widest = std::max(widest, double(((box.xMax + 63) & -64) - (box.xMin & -64)));
    Polygon2d g = glyph_outlines(face->glyph->outline, offset * layout_scale, scale, segments);
    if (!g.empty()) out.glyphs.push_back(std::move(g));
  }
  // Horizontal text aligns by the advance and the glyph boxes; vertical text (whose advance
  // runs downwards) by the widest box and the advance.
  const bool vertical = HB_DIRECTION_IS_VERTICAL(hb_buffer_get_direction(buf.get()));
  const double width = vertical ? widest : pen.x;
  vec2 shift(0.0);
  if (o.halign == "right") shift.x = -width;
  else if (o.halign == "center") shift.x = -width / 2;
  else if (o.halign != "left") diagnostics.warn("unknown halign \"" + o.halign + "\"; using \"left\"");
  if (o.valign == "top") shift.y = vertical ? -pen.y : -ascent;
  else if (o.valign == "center") shift.y = vertical ? -pen.y / 2 : -(ascent + descent) / 2;
  else if (o.valign == "bottom") shift.y = vertical ? 0 : -descent;
  else if (o.valign != "baseline") diagnostics.warn("unknown valign \"" + o.valign + "\"; using \"baseline\"");
  shift *= layout_scale;
  if (shift != vec2(0.0))
    for (auto& g : out.glyphs)
      for (auto& outline : g.outlines)
        for (auto& p : outline) p += shift;
  return out;
}

}  // namespace r3d::text
