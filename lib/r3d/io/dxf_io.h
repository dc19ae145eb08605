// 2D drawings from DXF files (through dxflib), read as OpenSCAD 2021.01 reads them: LINE,
// LWPOLYLINE (straight segments; bulges are ignored as OpenSCAD ignores them), CIRCLE, ARC
// and ELLIPSE (split into segments by the caller's fragment rule applied to the scaled
// radius), INSERT of blocks (scaled, rotated, moved), DIMENSION (for dxf_dim). POLYLINE,
// SPLINE and other entities are reported as unsupported, as OpenSCAD reports them. Points are put on OpenSCAD's grid of 1/1024 unit (neighbouring
// cells join); the segments are then chained into paths, which are the drawing's outlines
// (open ones closed from their last point to their first, as OpenSCAD closes them).
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/geometry/polygon2d.h"

#include <functional>
#include <string>
#include <vector>

namespace r3d {

struct DxfReadOptions {
  std::string layer;      // only entities on this layer (empty: all)
  vec2 origin{0.0, 0.0};  // subtracted from every point, before scaling
  double scale = 1.0;
  // Segments for a full circle of radius r (OpenSCAD's get_fragments_from_r).
  std::function<int(double r)> fragments;
};

struct DxfPath {
  std::vector<vec2> points;  // a closed path does not repeat its first point
  bool closed = false;
};

struct DxfDimension {
  std::string layer;
  std::string name;  // the dimension's text (group 1)
  int type = 0;      // group 70, flags included
  vec2 point[7];     // groups 10..16 (definition, text, -, 13, 14, 15, 16)
  double angle = 0;  // group 50 (degrees)
};

struct DxfDrawing {
  std::vector<DxfPath> paths;
  std::vector<DxfDimension> dimensions;
};

// Unsupported entities and undefined blocks are warned about in diagnostics (without a place:
// the caller knows where the file was asked for). Throws IoError when the file cannot be opened.
DxfDrawing read_dxf(const std::string& path, const DxfReadOptions& options, Diagnostics& diagnostics);

// The paths as a shape, open ones closed (not sanitized: filled by the even-odd rule).
Polygon2d dxf_shape(const DxfDrawing& drawing);

}  // namespace r3d
