// The `render3d views` subcommand's options (SPEC §3: three-view drawings).
#pragma once

#include "cli_options.h"

#include "r3d/drawing/multiview.h"

#include <string>

// CLI11's App, declared only: the header is slow to compile, so only the files that register
// options include it.
namespace CLI {
class App;
}

namespace cli {

struct ViewsArgs {
  RenderArgs common;  // add_scene_options': scene, output, -D, --threads, --quiet, ...
  std::string angle = "third";
  std::string scale;  // "1:2", "2:1" or a factor; empty: the largest standard scale that fits A4
  bool iso = false, dimensions = false, no_hidden = false, no_merge = false, no_center_lines = false;
  double dpi = 150;
  double crease_angle = 40;
};

void add_views_options(CLI::App& cmd, ViewsArgs& args);

// Throws r3d::UsageError (exit 2) for malformed values.
r3d::DrawingOptions drawing_options(const ViewsArgs& args);

}  // namespace cli
