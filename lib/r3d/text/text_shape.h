// Text to 2D outlines as OpenSCAD 2021.01's text(): the font's glyph outlines, shaped by
// HarfBuzz, with Bezier curves flattened into `curve_segments` straight pieces each.
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/geometry/polygon2d.h"
#include "r3d/text/font_lookup.h"

#include <string>
#include <vector>

namespace r3d::text {

struct TextOptions {
  std::string text;           // UTF-8
  double size = 10;           // about the ascent of capitals, in world units
  std::string font;           // fontconfig pattern; empty: kDefaultFont
  std::string halign = "left";      // left, center, right
  std::string valign = "baseline";  // baseline, top, center, bottom
  double spacing = 1;         // factor on the advance between glyphs
  std::string direction;      // ltr, rtl, ttb, btt; empty: from the script
  std::string language = "en";
  std::string script;         // ISO 15924 ("latn", "arab"); empty: from the text
  int curve_segments = 2;     // pieces per quadratic or cubic Bezier segment (at least 1)
};

struct TextShape {
  // One shape per visible glyph (even-odd filled, as loaded); glyphs may overlap each other,
  // so the text is their union.
  std::vector<Polygon2d> glyphs;
  FontMatch font;
};

// Things a user should hear about (a fallback font, an unknown alignment) go to diagnostics,
// without a place (the caller knows it). Throws r3d::Error when no font can be loaded at all.
TextShape make_text(const TextOptions& options, Diagnostics& diagnostics);

// Bezier pieces per curve segment from the circle fragment count OpenSCAD computes for
// r = size ($fn/$fa/$fs): fragments / 8 + 1, at least 2.
int curve_segments_from_fragments(int fragments);

}  // namespace r3d::text
