// The render3d command-line tool: a thin layer over the library (SPEC §3).
#include "cli_options.h"
#include "stop_watcher.h"
#include "views_options.h"
#include "batch/batch_command.h"
#include "editor/editor_command.h"

#include "r3d/core/cancel.h"
#include "r3d/core/error.h"
#include "r3d/drawing/drawing_writer.h"
#include "r3d/export/pov_writer.h"
#include "r3d/export/shape_writer.h"
#include "r3d/image/compare.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/image_io.h"
#include "r3d/io/mesh_io.h"
#include "r3d/load/scene_file.h"
#include "r3d/render/renderer.h"
#include "r3d/render/stereo.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace r3d;

// Removes what this run wrote when a later step fails, so no partial result is left behind
// (nor when a signal or --timeout stops the run: the stop watcher removes them).
struct OutputGuard {
  std::vector<std::string> written;
  bool committed = false;
  void add(const std::string& path) {
    r3d::remove_if_abandoned(path);
    written.push_back(path);
  }
  ~OutputGuard() {
    if (committed) return;
    std::error_code ec;
    for (const auto& p : written) std::filesystem::remove(p, ec);
  }
};

// geometry false: the language only, with the echo lines kept for the caller (`-o x.echo`).
LoadResult load(const std::string& path, const cli::RenderArgs& args, bool geometry = true) {
  LoadOptions options;
  options.eval.defines = args.defines;
  options.eval.time = args.time;
  options.geometry = geometry;
  // Echo lines as they come, as OpenSCAD prints them (on stderr).
  if (geometry) options.eval.on_echo = [](const std::string& line) { std::cerr << line << "\n"; };
  options.csg.progress = !args.quiet;
  options.csg.threads = args.threads;
  Diagnostics diagnostics;
  LoadResult r;
  try {
    r = load_scene_file(path, options, diagnostics);
  } catch (...) {
    cli::print_diagnostics(diagnostics, args);
    throw;
  }
  // Nothing is written yet, so a failure here leaves no output behind.
  if (const std::size_t n = cli::print_diagnostics(diagnostics, args))
    throw Error(std::to_string(n) + (n == 1 ? " warning treated as an error" : " warnings treated as errors") + " (--werror)");
  cli::apply_scene_overrides(args, r.scene);
  return r;
}

int run_render(const cli::RenderArgs& args) {
  RenderOptions opt = cli::render_options(args);
  const cli::AovPaths aovs = cli::parse_aov(args.aov_spec);
  opt.want_depth = !aovs.depth.empty();
  opt.want_id = !aovs.id.empty();
  opt.want_normal = !aovs.normal.empty();
  if (!is_writable_image_path(args.output))
    throw UsageError("cannot write '" + args.output + "': unsupported image format (use .png .jpg .tif .exr)");
  const std::optional<StereoOptions> stereo = cli::stereo_options(args);
  const LoadResult loaded = load(args.scene, args);
  const cli::AovPaths aov = cli::parse_aov(args.aov_spec);
  OutputGuard guard;
  if (stereo) {
    write_image(render_stereo(loaded.scene, opt, *stereo).color, args.output, opt.threads);
    cli::write_deps_file(args, loaded.files);
    guard.committed = true;
    return 0;
  }
  if (args.scanline) {
    // Scan-line mode: rows go to the files as they are made; no whole image is ever held.
    std::vector<std::pair<std::unique_ptr<ImageRowWriter>, Image RenderResult::*>> writers;
    auto open = [&](const std::string& path, int channels, bool data, Image RenderResult::*member) {
      if (!path.empty())
        writers.emplace_back(std::make_unique<ImageRowWriter>(path, opt.width, opt.height, channels, data, opt.threads),
                             member);
    };
    open(aov.depth, 1, true, &RenderResult::depth);
    open(aov.id, 1, true, &RenderResult::id);
    open(aov.normal, 3, true, &RenderResult::normal);
    open(args.output, 4, false, &RenderResult::color);
    render_rows(loaded.scene, opt, [&](int, int rows, const RenderResult& block) {
      for (auto& [writer, member] : writers) writer->write_rows(block.*member, rows);
    });
    std::vector<std::string> paths{aov.depth, aov.id, aov.normal, args.output};
    for (auto& [writer, member] : writers) writer->finish();
    for (const auto& p : paths)
      if (!p.empty()) guard.add(p);
    cli::write_deps_file(args, loaded.files);
    guard.committed = true;
    return 0;
  }
  // An 8-bit colour file gets its bytes from the render itself (the same bytes write_image
  // would encode), without a float frame in between.
  opt.srgb8 = stores_srgb8_rgba(args.output);
  const RenderResult result = render(loaded.scene, opt);
  auto write_aov = [&](const std::string& path, const Image& im, bool data) {
    if (path.empty()) return;
    data ? write_data_image(im, path) : write_image(im, path, opt.threads);
    guard.add(path);
  };
  write_aov(aov.depth, result.depth, true);
  write_aov(aov.id, result.id, true);
  write_aov(aov.normal, result.normal, true);
  if (opt.srgb8) write_srgb8_image(result.srgb8.data(), opt.width, opt.height, args.output, opt.threads);
  else write_image(result.color, args.output, opt.threads);
  guard.add(args.output);
  cli::write_deps_file(args, loaded.files);
  guard.committed = true;
  return 0;
}

int run_export(const cli::RenderArgs& args) {
  const RenderOptions opt = cli::render_options(args);
  const std::string ext = lower_extension(args.output);
  if (ext != ".pov" && ext != ".echo" && !is_mesh_path(args.output) && !is_shape_path(args.output))
    throw UsageError("cannot export to '" + args.output + "': use .pov .stl .off .obj .ply .dxf .svg .echo");
  if (ext == ".echo") {
    // As OpenSCAD's echo export: the ECHO lines, one a line; no geometry is made.
    const LoadResult loaded = load(args.scene, args, false);
    std::string text;
    for (const std::string& line : loaded.echo) text += line + "\n";
    write_text_atomically(args.output, text);
    cli::write_deps_file(args, loaded.files);
    return 0;
  }
  const LoadResult loaded = load(args.scene, args);
  // As OpenSCAD: nothing to export is a failure, and no file is written.
  if (loaded.empty())
    throw GeometryError("nothing to export to '" + args.output + "': the top level object is empty",
                        SourceLoc{args.scene, 0, 0});
  if (ext == ".pov") {
    write_pov(loaded.scene, opt, args.output);
  } else if (is_shape_path(args.output)) {
    // As OpenSCAD: DXF and SVG hold a 2D top level.
    if (!loaded.two_dimensional)
      throw GeometryError("the top level object is not 2D: it cannot be exported to '" + args.output +
                              "' (use projection() for a 2D view of a solid)",
                          SourceLoc{args.scene, 0, 0});
    write_shape(loaded.shape, args.output);
  } else {
    // As OpenSCAD: a flat shape is no solid, and mesh formats hold solids here.
    if (loaded.two_dimensional)
      throw GeometryError("the top level object is 2D, not a 3D object: it cannot be exported to '" + args.output +
                              "' (extrude it, e.g. with linear_extrude, or export .dxf/.svg)",
                          SourceLoc{args.scene, 0, 0});
    Mesh all;
    for (const auto& o : loaded.scene.objects) all.append(*o.mesh);
    write_mesh(all, args.output);
  }
  cli::write_deps_file(args, loaded.files);
  return 0;
}

int run_views(const cli::ViewsArgs& args) {
  const DrawingOptions options = cli::drawing_options(args);
  if (!is_drawing_path(args.common.output))
    throw UsageError("cannot write a drawing to '" + args.common.output + "': use .svg or .png (.jpg .tif)");
  const LoadResult loaded = load(args.common.scene, args.common);
  Diagnostics warnings;
  const Drawing drawing = draw_views(loaded.scene, options, warnings);
  // The drawing's warnings are about the whole scene: told at its file.
  Diagnostics at_scene;
  for (Diagnostic d : warnings.all()) {
    d.loc = SourceLoc{args.common.scene, 0, 0};
    at_scene.add(std::move(d));
  }
  if (const std::size_t n = cli::print_diagnostics(at_scene, args.common))
    throw Error(std::to_string(n) + (n == 1 ? " warning treated as an error" : " warnings treated as errors") + " (--werror)");
  write_drawing(drawing, args.common.output, args.dpi);
  cli::write_deps_file(args.common, loaded.files);
  return 0;
}

int run_diff(const cli::DiffArgs& args) {
  const Image a = read_image(args.a), b = read_image(args.b);
  CompareOptions opt;
  opt.threshold = float(args.threshold / 255.0);
  opt.allowed_fraction = args.allowed_fraction;
  opt.allowed_coverage = args.allowed_coverage;
  opt.edge_band = args.edge_band;
  Image ids;
  if (!args.mask_edges.empty()) {
    ids = read_data_image(args.mask_edges);
    opt.ids = &ids;
    if (args.edge_band == 0) opt.edge_band = 2;
  }
  const CompareResult r = compare_images(a, b, opt);
  std::cout << (args.json ? r.json() : r.summary()) << "\n";
  if (!args.diff_output.empty()) write_image(r.diff, args.diff_output);
  return r.pass ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  cli::block_stop_signals();  // before any thread starts, so that every thread inherits it
  // `render` may be omitted: `render3d model.stl -o out.png`.
  std::vector<std::string> words(argv + 1, argv + argc);
  const std::vector<std::string> commands{"render", "export", "diff", "views", "batch", "edit"};
  if (!words.empty() && words[0][0] != '-' &&
      std::find(commands.begin(), commands.end(), words[0]) == commands.end())
    words.insert(words.begin(), "render");

  CLI::App app{"render3d: CPU 3D rendering of meshes and scenes", "render3d"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "render3d 0.1.0");
  cli::RenderArgs render_args, export_args;
  cli::DiffArgs diff_args;
  auto* render_cmd = app.add_subcommand("render", "render a scene or mesh file to an image");
  cli::add_render_options(*render_cmd, render_args, true);
  auto* export_cmd = app.add_subcommand("export", "write a mesh or the equivalent POV-Ray scene");
  cli::add_render_options(*export_cmd, export_args, false);
  auto* diff_cmd = app.add_subcommand("diff", "compare two images; exit 1 when over tolerance");
  cli::add_diff_options(*diff_cmd, diff_args);
  cli::ViewsArgs views_args;
  auto* views_cmd = app.add_subcommand("views", "three-view drawing (front, top, right; optional isometric) as SVG or PNG");
  cli::add_views_options(*views_cmd, views_args);
  cli::batch::BatchArgs batch_args;
  auto* batch_cmd = app.add_subcommand("batch", "many renders from a job list (JSON lines) or an animation's frames, on a pool of processes");
  cli::batch::add_batch_options(*batch_cmd, batch_args);
  editor::EditArgs edit_args;
  auto* edit_cmd = app.add_subcommand("edit", "the interactive editor: a web page on 127.0.0.1");
  editor::add_edit_options(*edit_cmd, edit_args);

  try {
    std::reverse(words.begin(), words.end());
    app.parse(words);
  } catch (const CLI::CallForHelp&) {
    std::cout << (app.get_subcommands().empty() ? app.help() : app.get_subcommands()[0]->help());
    return 0;
  } catch (const CLI::CallForVersion&) {
    std::cout << "render3d 0.1.0\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    std::cerr << "render3d: error: " << e.what() << "\n";
    std::cerr << "run 'render3d --help' for usage\n";
    return 2;
  }

  // --diagnostics json: errors too are JSON lines.
  const bool json = (render_cmd->parsed() && render_args.diagnostics == "json") ||
                    (export_cmd->parsed() && export_args.diagnostics == "json") ||
                    (views_cmd->parsed() && views_args.common.diagnostics == "json");
  // Whatever ends the run, a late signal or timeout then removes none of its outputs.
  struct KeepOutputs {
    ~KeepOutputs() { r3d::keep_output_files(); }
  } keep_outputs;
  std::unique_ptr<CancelToken> deadline;
  std::optional<CancelScope> in_time;
  try {
    if (!edit_cmd->parsed()) {  // the editor takes the signals itself
      const std::optional<double> timeout = cli::timeout_seconds(render_cmd->parsed()   ? render_args
                                                                 : export_cmd->parsed() ? export_args
                                                                                        : views_args.common);
      // --timeout: the work stops at its next cancellation point with the error, and what it
      // wrote is removed (OutputGuard, the temporaries); the watcher ends the process a second
      // later should the work be where there is none.
      if (timeout) {
        deadline = std::make_unique<CancelToken>(*timeout, fmt::format("timed out after {} s", *timeout));
        in_time.emplace(deadline.get());
      }
      cli::start_stop_watcher(timeout, json, 1.0);
    }
    if (render_cmd->parsed()) return run_render(render_args);
    if (export_cmd->parsed()) return run_export(export_args);
    if (diff_cmd->parsed()) return run_diff(diff_args);
    if (views_cmd->parsed()) return run_views(views_args);
    if (edit_cmd->parsed()) return editor::run_edit(edit_args);
    if (batch_cmd->parsed()) {
      batch_args.render_options = batch_cmd->remaining();
      return cli::batch::run_batch(batch_args);
    }
    std::cerr << "render3d: error: this command is not available yet\n";
    return 2;
  } catch (const Error& e) {
    cli::print_error(e, json);
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    cli::print_error(Error("out of memory"), json);
    return 1;
  } catch (const std::exception& e) {
    cli::print_error(Error(std::string("internal error: ") + e.what()), json);
    return 1;
  }
}
