// The command line's options and their translation into library options.
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/render/renderer.h"
#include "r3d/render/stereo.h"

#include <optional>
#include <string>
#include <utility>
#include <vector>

// CLI11's App, declared only: the header is slow to compile, so only the files that register
// options include it.
namespace CLI {
class App;
}

namespace cli {

struct AovPaths { std::string depth, id, normal; };

struct RenderArgs {
  std::string scene, output;
  std::string imgsize = "800,600";
  std::string camera, view, projection, shading, background, aov_spec, color, light;
  bool viewall = false, autocenter = false, quiet = false, scanline = false;
  bool shadows = false, no_shadows = false;  // --shadows / --no-shadows
  bool axes = false;                         // --axes
  std::string stereo;                        // --stereo anaglyph|side-by-side
  std::optional<double> eye_separation;      // --eye-separation D
  std::string diagnostics = "text";  // --diagnostics text|json
  bool werror = false;               // --werror: a warning fails the run (exit 1)
  std::optional<double> timeout;     // --timeout S
  std::optional<double> fov;
  int aa = 1;
  unsigned threads = 0;
  std::string renderer = "raster";   // --renderer raster|raytrace
  int max_depth = 16;                // --max-depth N (ray tracing; export: POV-Ray's max_trace_level - 1)
  int ao = 0;                        // --ao N: ambient occlusion rays per hit (ray tracing)
  double ao_distance = 0;            // --ao-distance D
  std::vector<std::string> defines;  // -D name=value
  double time = 0;                   // --t T: $t
  std::string deps_file;             // -d F: the files the scene read, as a make rule
};

struct DiffArgs {
  std::string a, b, mask_edges, diff_output;
  double threshold = 2.0;  // in 1/255 units
  double allowed_fraction = 0.0, allowed_coverage = 0.0;
  int edge_band = 0;
  bool json = false;
};

// The options every subcommand that loads a scene has (render, export, views): the scene, -D,
// -o (described by output_help), --threads, --quiet, --diagnostics, --werror, --timeout.
void add_scene_options(CLI::App& cmd, RenderArgs& args, const std::string& output_help);
// add_scene_options and the render options (the image options too when image_output).
void add_render_options(CLI::App& cmd, RenderArgs& args, bool image_output);
void add_diff_options(CLI::App& cmd, DiffArgs& args);

// Throws r3d::UsageError (exit 2) for malformed values.
r3d::RenderOptions render_options(const RenderArgs& args);
// The values of --imgsize "W,H", --camera "ex,ey,ez,..." , --projection and --aa, as the
// editor's JSON carries them too; UsageError naming `what` when malformed.
std::pair<int, int> parse_imgsize(const std::string& text, const std::string& what);
r3d::Camera parse_camera(const std::string& text, const std::string& what);
int checked_aa(int aa, const std::string& what);
// --timeout S: a positive number of seconds (at most 1e6), or nothing.
std::optional<double> timeout_seconds(const RenderArgs& args);
// --stereo and --eye-separation; nothing when --stereo is not given.
std::optional<r3d::StereoOptions> stereo_options(const RenderArgs& args);
// --aov depth=F.exr,id=F.png,normal=F.exr
AovPaths parse_aov(const std::string& spec);
// -d F (as OpenSCAD's): "OUTPUT: FILE ..." for make, FILE each file the scene read
// (written atomically, after the output).
void write_deps_file(const RenderArgs& args, const std::vector<std::string>& files);
// --color and --light.
void apply_scene_overrides(const RenderArgs& args, r3d::Scene& scene);
// Warnings and notes on stderr in the --diagnostics form (none with --quiet). With --werror
// warnings are printed as errors (even with --quiet); returns how many.
std::size_t print_diagnostics(const r3d::Diagnostics& diagnostics, const RenderArgs& args);
// An error on stderr: "file:line:col: error: ..." and notes, or one line of JSON.
void print_error(const r3d::Error& e, bool json);

}  // namespace cli
