// Three-view (orthographic multiview) drawings: front, top and right side views of a scene in
// parallel projection at one shared scale, laid out in first- or third-angle projection, with
// an optional isometric view, labels and overall dimensions. Vector lines on a sheet; the
// writers in drawing/drawing_writer.h turn a Drawing into SVG or PNG.
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/drawing/hidden_lines.h"
#include "r3d/scene/scene.h"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace r3d {

// ISO 5456-2: first angle (ISO method E: top view below the front view, right view on its
// left) or third angle (ANSI, ISO method A: top view above, right view on the right).
enum class ProjectionAngle { first, third };

struct DrawingOptions {
  ProjectionAngle angle = ProjectionAngle::third;
  bool iso = false;         // add an isometric view (visible lines only, as drawings show it)
  bool hidden = true;       // hidden edges as dashed lines in the three views
  bool dimensions = false;  // overall width, depth and height, dimensioned
  // Sheet millimetres per world unit; 0 picks the largest standard scale (ISO 5455: 1, 2, 5
  // times a power of ten) at which the views fit max_width x max_height.
  double scale = 0;
  double max_width = 277, max_height = 190;  // A4 landscape inside a 10 mm border
  double crease_degrees = 40;                // see HiddenLineOptions
  // Draw the union of the scene's closed objects, as OpenSCAD unions the top level: lines
  // where parts meet, none inside another part. Off: each object drawn as it is.
  bool merge = true;
  // Centre lines across every circle a view shows (a regular polygon of 8 or more sides).
  bool center_lines = true;
  unsigned threads = 0;  // views computed in parallel (0 = all hardware threads); same result
};

// Line types of ISO 128 with kernelCAD's weights (mm): visible outlines 0.5, hidden 0.25
// dashed, thin 0.13 (dimension and extension lines), centre 0.13 long-dash-dotted (the axes
// of a round hole or boss seen end on).
enum class LineKind { visible, hidden, thin, center };
// "visible", "hidden", "thin", "center": the SVG's class names and Python's kind names.
const char* line_kind_name(LineKind kind);
// Throws UsageError "what: expected 'visible', ... or 'center', got 'name'" for another name.
LineKind parse_line_kind(std::string_view name, std::string_view what);

// Sheet coordinates: millimetres, origin at the sheet's top-left corner, x right, y down.
struct SheetLine {
  vec2 a, b;
  LineKind kind;
  // Hidden lines: how far along its chain of joined dashed lines this one starts (mm), so the
  // dash pattern runs on across the joints of a curve's short pieces instead of restarting.
  double dash_phase = 0;
};

// The repeat of the hidden-line dash pattern (a 3 mm dash and a 1.5 mm gap), mm.
inline constexpr double kHiddenDash = 3.0, kHiddenGap = 1.5;
// The centre line's pattern: an 8 mm dash, 1.5 gap, 1 mm dash, 1.5 gap (12 mm period).
inline constexpr double kCenterPattern[4] = {8.0, 1.5, 1.0, 1.5};
struct SheetText {
  vec2 at;              // the baseline's anchor point
  std::string text;
  double size = 3.5;    // capital height, mm
  double angle = 0;     // degrees, counter-clockwise on the paper
  bool centred = true;  // anchor at the middle of the baseline, else at its start
};
// The views of a sheet: the three principal views and the optional isometric one.
enum class SheetViewKind { front, top, right, iso };
// "front", "top", "right", "iso": the SVG's group ids and Python's view names.
const char* sheet_view_name(SheetViewKind kind);
std::optional<SheetViewKind> parse_sheet_view(std::string_view name);

struct SheetView {
  SheetViewKind kind;
  ViewFrame frame;
  vec2 origin;               // sheet position of the view plane's origin
  vec2 lo, hi;               // the view's box on the sheet
  std::size_t first_line = 0, line_count = 0;  // its lines in Drawing::lines
};

struct Drawing {
  double width = 0, height = 0;  // sheet size, mm
  double scale = 1;              // sheet mm per world unit
  ProjectionAngle angle = ProjectionAngle::third;
  std::vector<SheetView> views;
  std::vector<SheetLine> lines;
  std::vector<std::vector<vec2>> fills;  // filled polygons (arrowheads)
  std::vector<SheetText> texts;
  // The projection method's symbol (ISO 5456-2: a truncated cone's front view and end view)
  // beside the title, drawn with visible-weight lines and circles.
  struct Circle { vec2 center; double radius; };
  std::vector<SheetLine> symbol_lines;
  std::vector<Circle> symbol_circles;

  std::size_t count(LineKind kind) const;
  const SheetView* view(SheetViewKind kind) const;  // nullptr when not drawn
};

// Warns in diagnostics (without a place: the whole scene) when objects that meet are drawn
// apart (too many to unite, or the union failed). Throws GeometryError for an empty scene,
// UsageError for a bad option.
Drawing draw_views(const Scene& scene, const DrawingOptions& options, Diagnostics& diagnostics);

// "1:1", "2:1", "1:50"; other ratios as "1:2.5".
std::string scale_label(double scale);
// A scale as written on drawings, "1:2" or "2:1", or a plain factor "0.5": sheet mm per world
// unit. Throws UsageError for anything else (zero, negative, not a number).
double parse_scale(const std::string& text);

}  // namespace r3d
