// text(): OpenSCAD 2021.01's text module, a 2D shape per glyph (their union is the text).
// Only text, size and font are positional, as in OpenSCAD.
#include "r3d/core/cancel.h"
#include "r3d/lang/evaluator.h"
#include "r3d/text/text_shape.h"

#include <cmath>

namespace r3d::lang {
namespace {

// Pieces per Bezier segment beyond which text would only get slower ($fn of about 8000).
constexpr int kMaxCurveSegments = 1000;

// A string argument, or `fallback` (with a warning when something else was given).
std::string string_arg(ModuleCall& c, const Value& v, const char* name, const std::string& fallback) {
  if (v.is_string()) return v.as_string();
  if (!v.is_undef()) c.warn(std::string("text(") + name + "=" + v.to_echo() + ") is not a string; using \"" + fallback + "\"");
  return fallback;
}

double number_arg(ModuleCall& c, const Value& v, const char* name, double fallback) {
  if (v.is_number() && std::isfinite(v.as_number())) return v.as_number();
  if (!v.is_undef()) c.warn(std::string("text(") + name + "=" + v.to_echo() + ") is not a number; using " + Value::number(fallback).to_echo());
  return fallback;
}

csg::NodePtr m_text(ModuleCall& c) {
  c.warn_if_children();
  auto a = c.bind({"text", "size", "font"}, {"halign", "valign", "spacing", "direction", "language", "script"});
  if (!a[0].is_string()) {
    if (!a[0].is_undef()) c.warn("text(" + a[0].to_echo() + "): the text is not a string; nothing is made");
    return nullptr;
  }
  text::TextOptions o;
  o.text = a[0].as_string();
  o.size = number_arg(c, a[1], "size", 10);
  o.font = string_arg(c, a[2], "font", text::kDefaultFont);
  o.halign = string_arg(c, a[3], "halign", "left");
  o.valign = string_arg(c, a[4], "valign", "baseline");
  o.spacing = number_arg(c, a[5], "spacing", 1);
  o.direction = string_arg(c, a[6], "direction", "");
  o.language = string_arg(c, a[7], "language", "en");
  o.script = string_arg(c, a[8], "script", "");
  // OpenSCAD flattens each curve by the fragment count of a circle of radius `size`.
  Resolution res = c.resolution();
  if (res.fn > 8.0 * kMaxCurveSegments) res.fn = 8.0 * kMaxCurveSegments;
  o.curve_segments = text::curve_segments_from_fragments(circle_fragments(std::fabs(o.size), res));
  if (o.text.empty() || o.size == 0) return nullptr;

  text::TextShape shape;
  Diagnostics found;
  try {
    shape = text::make_text(o, found);
  } catch (const Error& e) {
    rethrow_if_cancelled();  // a deadline is not the file's error
    c.fail("text(): " + e.message());
  }
  for (const Diagnostic& w : found.all()) c.warn("text(): " + w.message);
  // EvalOptions::max_steps: each outline point is work for the union of the glyphs after.
  for (const auto& g : shape.glyphs) c.ev.step(c.loc(), g.point_count());
  std::vector<csg::NodePtr> glyphs;
  for (auto& g : shape.glyphs) glyphs.push_back(csg::leaf2d(std::move(g), c.loc(), "text"));
  if (glyphs.size() <= 1) return glyphs.empty() ? nullptr : glyphs.front();
  return csg::make(csg::Op::union_op, std::move(glyphs), c.loc(), "text");
}

}  // namespace

void add_text_modules(Builtins& b) { b.modules["text"] = m_text; }

}  // namespace r3d::lang
