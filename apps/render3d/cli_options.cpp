#include "cli_options.h"

#include "r3d/image/color.h"
#include "r3d/io/atomic_file.h"
#include "r3d/text/text_mesh.h"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <tuple>

namespace cli {
namespace {

using r3d::UsageError;

std::vector<double> numbers(const std::string& text, const std::string& option) {
  std::vector<double> out;
  const char* p = text.c_str();
  while (*p) {
    char* end = nullptr;
    const double v = std::strtod(p, &end);
    if (end == p || !std::isfinite(v)) throw UsageError(option + ": '" + text + "' is not a list of numbers");
    out.push_back(v);
    p = end;
    if (*p == ',') {
      ++p;
      if (!*p) throw UsageError(option + ": '" + text + "' ends with a comma");
    } else if (*p) {
      throw UsageError(option + ": '" + text + "' is not a list of numbers");
    }
  }
  return out;
}

}  // namespace

void add_scene_options(CLI::App& cmd, RenderArgs& a, const std::string& output_help) {
  cmd.add_option("scene", a.scene, "scene (.scad .r3d) or mesh file (.stl .obj .off .ply)")->required();
  cmd.add_option("-D", a.defines, "name=value: set a variable of the scene, as OpenSCAD's -D")->allow_extra_args(false);
  cmd.add_option("-o,--output", a.output, output_help)->required();
  // (-D '$t=...' comes after the scene's own assignments, too late for them: OpenSCAD's too.)
  cmd.add_option("--t", a.time, "T: $t, the animation time (frames of N: T = i/N)");
  cmd.add_option("--threads", a.threads, "worker threads (0 = all); the output is the same");
  cmd.add_flag("-q,--quiet", a.quiet, "print no warnings");
  cmd.add_option("--diagnostics", a.diagnostics,
                 "text|json: errors and warnings as compiler messages (default) or one JSON object per line")
      ->check(CLI::IsMember({"text", "json"}));
  cmd.add_flag("--werror", a.werror, "treat warnings as errors: exit 1 and write nothing");
  cmd.add_option("--timeout", a.timeout, "S: stop after S seconds (exit 1, nothing written)");
  cmd.add_option("-d,--deps", a.deps_file, "F: write the files the scene read as a make rule (as OpenSCAD's -d)");
}

namespace {

// A file name in a make rule: spaces and '#' escaped, '$' doubled.
std::string make_word(const std::string& path) {
  std::string out;
  for (const char c : path) {
    if (c == ' ' || c == '#' || c == '\\') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

void write_deps_file(const RenderArgs& args, const std::vector<std::string>& files) {
  if (args.deps_file.empty()) return;
  std::string text = make_word(args.output) + ":";
  for (const auto& f : files) text += " \\\n  " + make_word(f);
  r3d::write_text_atomically(args.deps_file, text + "\n");
}

void add_render_options(CLI::App& cmd, RenderArgs& a, bool image_output) {
  add_scene_options(cmd, a, image_output ? "output image (.png .jpg .tif .exr)" : "output (.pov .stl .off .obj .ply)");
  cmd.add_option("--imgsize", a.imgsize, "W,H in pixels (default 800,600)");
  cmd.add_option("--camera", a.camera, "ex,ey,ez,cx,cy,cz[,ux,uy,uz] or OpenSCAD's tx,ty,tz,rx,ry,rz,dist");
  cmd.add_option("--view", a.view, "iso|front|back|left|right|top|bottom");
  cmd.add_flag("--viewall", a.viewall, "fit the view to the scene");
  cmd.add_flag("--autocenter", a.autocenter, "look at the centre of the scene");
  cmd.add_option("--projection", a.projection, "perspective|parallel (or p|o)");
  cmd.add_option("--fov", a.fov, "vertical field of view, degrees");
  cmd.add_option("--shading", a.shading, "flat|gouraud|phong|wireframe|hidden-line");
  cmd.add_option("--aa", a.aa, "N: N x N supersampling");
  cmd.add_option("--background", a.background, "colour (#rrggbb, name, r,g,b linear) or transparent");
  cmd.add_option("--color", a.color, "R,G,B linear 0..1: the object colour");
  cmd.add_option("--light", a.light, "DX,DY,DZ: direction towards a white directional light");
  cmd.add_flag("--shadows", a.shadows, "shadows from every light (a shadow map per light)");
  cmd.add_flag("--no-shadows", a.no_shadows, "no shadows, whatever the scene's lights say");
  cmd.add_flag("--axes", a.axes, "draw the coordinate axes (red x, green y, blue z), fitted to the scene");
  cmd.add_flag("--scanline", a.scanline, "scan-line mode: rows are written as they are made, so memory stays bounded whatever the image size (same pixels)");
  cmd.add_option("--max-depth", a.max_depth, "N: reflected, refracted and see-through rays per path (ray tracing; 0..64, default 16)");
  // (export takes them too, so that one command line serves both: the POV-Ray scene is ray traced.)
  cmd.add_option("--renderer", a.renderer, "raster|raytrace: the scanline rasterizer (default) or the Embree ray tracer (exact shadows, reflect, ior, area lights)");
  cmd.add_option("--ao", a.ao, "N: ambient occlusion with N rays per hit (ray tracing; 0 = off)");
  cmd.add_option("--ao-distance", a.ao_distance, "D: occluders count within D world units (default: a fifth of the scene's radius)");
  if (image_output) {
    cmd.add_option("--aov", a.aov_spec, "depth=F.exr,id=F.png,normal=F.exr");
    cmd.add_option("--stereo", a.stereo, "anaglyph|side-by-side: a stereo pair (parallel eyes, off-axis frustums)");
    cmd.add_option("--eye-separation", a.eye_separation, "D: distance between the eyes, world units (default: the camera's distance / 30)");
  }
}

std::optional<double> timeout_seconds(const RenderArgs& a) {
  if (a.timeout && !(*a.timeout > 0 && *a.timeout <= 1e6))
    throw UsageError("--timeout: expected a positive number of seconds (at most 1e6), got " + fmt::format("{}", *a.timeout));
  return a.timeout;
}

void add_diff_options(CLI::App& cmd, DiffArgs& a) {
  cmd.add_option("a", a.a, "first image")->required();
  cmd.add_option("b", a.b, "second image")->required();
  cmd.add_option("--mask-edges", a.mask_edges, "id image: pixels near id changes are not compared");
  cmd.add_option("--edge-band", a.edge_band, "width in pixels of the excluded band (default 2 with --mask-edges)");
  cmd.add_option("--threshold", a.threshold, "per-channel tolerance in 1/255 (default 2)");
  cmd.add_option("--allowed", a.allowed_fraction, "fraction of compared pixels that may fail (default 0)");
  cmd.add_option("--allowed-coverage", a.allowed_coverage, "fraction of pixels whose coverage may differ");
  cmd.add_option("--diff-image", a.diff_output, "write a difference image");
  cmd.add_flag("--json", a.json, "print the metrics as JSON");
}

std::pair<int, int> parse_imgsize(const std::string& text, const std::string& what) {
  const auto size = numbers(text, what);
  if (size.size() != 2 || size[0] < 1 || size[1] < 1 || size[0] != std::floor(size[0]) ||
      size[1] != std::floor(size[1]) || size[0] > 65536 || size[1] > 65536)
    throw UsageError(what + ": expected W,H as two positive integers, got '" + text + "'");
  return {int(size[0]), int(size[1])};
}

r3d::Camera parse_camera(const std::string& text, const std::string& what) {
  const auto camera = r3d::camera_from_values(numbers(text, what));
  if (!camera)
    throw UsageError(what + ": expected ex,ey,ez,cx,cy,cz[,ux,uy,uz] or tx,ty,tz,rx,ry,rz,dist, got '" + text + "'");
  return *camera;
}

int checked_aa(int aa, const std::string& what) {
  if (aa < 1 || aa > 16) throw UsageError(what + ": expected 1..16, got " + std::to_string(aa));
  return aa;
}

r3d::RenderOptions render_options(const RenderArgs& a) {
  r3d::RenderOptions o;
  std::tie(o.width, o.height) = parse_imgsize(a.imgsize, "--imgsize");
  o.aa = checked_aa(a.aa, "--aa");
  o.threads = a.threads;
  o.renderer = r3d::parse_renderer(a.renderer, "--renderer");
  if (a.max_depth < 0 || a.max_depth > 64) throw UsageError("--max-depth: expected 0..64, got " + std::to_string(a.max_depth));
  o.max_depth = a.max_depth;
  if (a.ao < 0 || a.ao > 1024) throw UsageError("--ao: expected 0..1024 rays, got " + std::to_string(a.ao));
  o.ao_samples = a.ao;
  if (!(a.ao_distance >= 0) || !std::isfinite(a.ao_distance)) throw UsageError("--ao-distance: expected a distance >= 0");
  o.ao_distance = a.ao_distance;
  if (a.shadows && a.no_shadows) throw UsageError("--shadows and --no-shadows contradict each other");
  if (a.shadows) o.shadows = true;
  if (a.no_shadows) o.shadows = false;
  o.axes = a.axes;
  o.axis_label = r3d::text::label_mesh;
  o.progress = !a.quiet;
  if (!a.camera.empty()) o.view.camera = parse_camera(a.camera, "--camera");
  if (!a.view.empty()) o.view.named_view = r3d::parse_named_view(a.view, "--view");
  o.view.viewall = a.viewall;
  o.view.autocenter = a.autocenter;
  if (!a.projection.empty()) o.view.projection = r3d::parse_projection(a.projection, "--projection");
  if (a.fov) {
    if (!(*a.fov > 0 && *a.fov < 180)) throw UsageError("--fov: expected degrees in (0, 180)");
    o.view.fov = *a.fov;
  }
  if (!a.shading.empty()) r3d::set_shading(o, r3d::parse_shading(a.shading, "--shading"));
  if (!a.background.empty()) {
    if (a.background == "transparent") {
      o.transparent = true;
    } else {
      auto c = r3d::parse_color(a.background);
      if (!c) throw UsageError("--background: cannot read colour '" + a.background + "'");
      o.background = *c;
    }
  }
  return o;
}

std::optional<r3d::StereoOptions> stereo_options(const RenderArgs& a) {
  if (a.stereo.empty()) {
    if (a.eye_separation) throw UsageError("--eye-separation needs --stereo");
    return std::nullopt;
  }
  r3d::StereoOptions s;
  const auto mode = r3d::parse_stereo_mode(a.stereo);
  if (!mode) throw UsageError("--stereo: expected anaglyph or side-by-side, got '" + a.stereo + "'");
  s.mode = *mode;
  if (a.eye_separation) {
    if (!(*a.eye_separation > 0) || !std::isfinite(*a.eye_separation))
      throw UsageError("--eye-separation: expected a positive distance");
    s.eye_separation = *a.eye_separation;
  }
  if (!a.aov_spec.empty()) throw UsageError("--aov cannot be combined with --stereo");
  return s;
}

AovPaths parse_aov(const std::string& spec) {
  AovPaths out;
  std::size_t start = 0;
  while (start < spec.size()) {
    std::size_t end = spec.find(',', start);
    if (end == std::string::npos) end = spec.size();
    const std::string item = spec.substr(start, end - start);
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq), path = eq == std::string::npos ? "" : item.substr(eq + 1);
    if (path.empty()) throw UsageError("--aov: expected name=file, got '" + item + "'");
    if (name == "depth") out.depth = path;
    else if (name == "id") out.id = path;
    else if (name == "normal") out.normal = path;
    else throw UsageError("--aov: unknown output '" + name + "' (depth, id, normal)");
    start = end + 1;
  }
  return out;
}

std::size_t print_diagnostics(const r3d::Diagnostics& diagnostics, const RenderArgs& args) {
  const bool json = args.diagnostics == "json";
  std::size_t failed = 0;
  for (r3d::Diagnostic d : diagnostics.all()) {
    if (args.werror && d.severity == r3d::Diagnostic::Severity::warning) {
      d.severity = r3d::Diagnostic::Severity::error;
      d.message += " [--werror]";
      ++failed;
    } else if (args.quiet) {
      continue;
    }
    std::cerr << (json ? d.json() : d.formatted()) << "\n";
  }
  return failed;
}

void print_error(const r3d::Error& e, bool json) {
  if (json) std::cerr << r3d::Diagnostic::from(e).json() << "\n";
  else std::cerr << (e.loc().known() ? "" : "render3d: ") << e.formatted() << "\n";
}

void apply_scene_overrides(const RenderArgs& a, r3d::Scene& scene) {
  if (!a.color.empty()) {
    const auto c = numbers(a.color, "--color");
    if (c.size() != 3 || *std::min_element(c.begin(), c.end()) < 0 || *std::max_element(c.begin(), c.end()) > 1)
      throw UsageError("--color: expected R,G,B in 0..1, got '" + a.color + "'");
    for (auto& o : scene.objects) o.material.color = glm::vec4(float(c[0]), float(c[1]), float(c[2]), 1.0f);
  }
  if (!a.light.empty()) {
    const auto d = numbers(a.light, "--light");
    if (d.size() != 3 || (d[0] == 0 && d[1] == 0 && d[2] == 0))
      throw UsageError("--light: expected a non-zero direction DX,DY,DZ, got '" + a.light + "'");
    r3d::Light l;
    l.direction = {d[0], d[1], d[2]};
    l.shadows = false;  // it stands in for the default light; --shadows switches them on
    scene.lights = {l};
  }
}

}  // namespace cli
