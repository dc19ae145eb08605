#include "views_options.h"

#include <CLI/CLI.hpp>

namespace cli {

void add_views_options(CLI::App& cmd, ViewsArgs& a) {
  add_scene_options(cmd, a.common, "output drawing (.svg, or .png .jpg .tif rasterized)");
  cmd.add_option("--angle", a.angle, "third (ANSI, default) or first (ISO method E) angle projection")
      ->check(CLI::IsMember({"third", "first"}));
  cmd.add_flag("--iso", a.iso, "add an isometric view");
  cmd.add_flag("--dimensions", a.dimensions, "dimension the overall width, depth and height");
  cmd.add_flag("--no-hidden", a.no_hidden, "leave out hidden (dashed) lines");
  cmd.add_flag("--no-center-lines", a.no_center_lines, "leave out the centre lines of circles");
  cmd.add_flag("--no-merge", a.no_merge, "draw each object on its own instead of the union of the scene's solids");
  cmd.add_option("--scale", a.scale, "sheet scale: 1:2, 2:1 or a factor (default: the largest standard scale fitting A4)");
  cmd.add_option("--dpi", a.dpi, "pixels per inch of sheet for raster output (default 150)");
  cmd.add_option("--crease-angle", a.crease_angle, "degrees: edges between faces meeting at more are drawn (default 40)");
}

r3d::DrawingOptions drawing_options(const ViewsArgs& a) {
  r3d::DrawingOptions o;
  o.angle = a.angle == "first" ? r3d::ProjectionAngle::first : r3d::ProjectionAngle::third;
  o.iso = a.iso;
  o.dimensions = a.dimensions;
  o.hidden = !a.no_hidden;
  o.merge = !a.no_merge;
  o.center_lines = !a.no_center_lines;
  o.threads = a.common.threads;
  if (!a.scale.empty()) {
    try {
      o.scale = r3d::parse_scale(a.scale);
    } catch (const r3d::UsageError& e) {
      throw r3d::UsageError("--" + e.message());
    }
  }
  if (!(a.dpi >= 10 && a.dpi <= 2400)) throw r3d::UsageError("--dpi: expected 10..2400");
  if (!(a.crease_angle >= 0 && a.crease_angle <= 180)) throw r3d::UsageError("--crease-angle: expected 0..180 degrees");
  o.crease_degrees = a.crease_angle;
  return o;
}

}  // namespace cli
