// Writes a three-view Drawing (drawing/multiview.h) as SVG (vector, millimetre units) or as a
// raster image made from the same lines (the project's capsule rasterizer, 3 x 3 samples per
// pixel, glyph outlines of Liberation Sans filled for the text).
#pragma once

#include "r3d/image/image.h"
#include "r3d/drawing/multiview.h"

#include <string>

namespace r3d {

// Stroke widths (mm). The hidden-line dash pattern is kHiddenDash/kHiddenGap (multiview.h;
// ISO 128: dashes of 12 d, gaps of 3 d for a line of width d = 0.25, made 3 and 1.5 mm).
double line_weight(LineKind kind);

// The SVG document: one <line> per Drawing line, grouped per view and line kind
// (<g class="visible|hidden|thin">), arrowheads as <path>, texts as <text>. Deterministic.
std::string svg_drawing(const Drawing& drawing);

// The drawing as a white image with black lines, dpi pixels per inch of sheet (linear RGBA).
Image raster_drawing(const Drawing& drawing, double dpi = 150);

// .svg gives svg_drawing; an image extension (.png ...) gives raster_drawing at dpi. The file
// appears only when complete. Throws UsageError for another extension, IoError on failure.
void write_drawing(const Drawing& drawing, const std::string& path, double dpi = 150);

// Whether write_drawing can write this path (.svg or a writable image format).
bool is_drawing_path(const std::string& path);

}  // namespace r3d
