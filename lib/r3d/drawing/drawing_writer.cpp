#include "r3d/drawing/drawing_writer.h"

#include "r3d/core/diagnostics.h"
#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"
#include "r3d/io/image_io.h"
#include "r3d/raster/lines.h"
#include "r3d/text/text_shape.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace r3d {
namespace {

// Sheet millimetres to 0.1 micrometre, trailing zeros dropped: short, exact enough, stable.
std::string num(double v) {
  std::string s = fmt::format("{:.4f}", v);
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s == "-0" ? "0" : s;
}

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// On and off lengths (mm) of a kind's dash pattern; empty for a solid line.
std::vector<double> dash_pattern(LineKind k) {
  if (k == LineKind::hidden) return {kHiddenDash, kHiddenGap};
  if (k == LineKind::center) return {kCenterPattern[0], kCenterPattern[1], kCenterPattern[2], kCenterPattern[3]};
  return {};
}

// The SVG font size (em) for a text of SheetText::size, as text() sizes it and the PNG fills
// it: OpenSCAD's em is size / 0.72 (measured: "H" at size 10 is 9.55 high, Liberation Sans
// capitals being 1409/2048 em).
constexpr double kEmPerCapHeight = 1 / 0.72;

// Even-odd fill of closed outlines in sample coordinates: sets mask samples whose centres
// are inside.
void fill_outlines(const std::vector<std::vector<vec2>>& outlines, std::uint16_t* mask, int width, int height) {
  double ylo = INFINITY, yhi = -INFINITY;
  for (const auto& o : outlines)
    for (const vec2& p : o) { ylo = std::min(ylo, p.y); yhi = std::max(yhi, p.y); }
  if (!(ylo <= yhi)) return;
  const int r0 = std::max(0, int(std::ceil(ylo - 0.5))), r1 = std::min(height - 1, int(std::floor(yhi - 0.5)));
  std::vector<double> xs;
  for (int r = r0; r <= r1; ++r) {
    const double y = r + 0.5;
    xs.clear();
    for (const auto& o : outlines)
      for (std::size_t i = 0, n = o.size(); i < n; ++i) {
        const vec2 &p = o[i], &q = o[(i + 1) % n];
        if ((p.y <= y) != (q.y <= y)) xs.push_back(p.x + (y - p.y) / (q.y - p.y) * (q.x - p.x));
      }
    std::sort(xs.begin(), xs.end());
    for (std::size_t i = 0; i + 1 < xs.size(); i += 2) {
      const int c0 = std::max(0, int(std::ceil(xs[i] - 0.5)));
      const int c1 = std::min(width - 1, int(std::floor(xs[i + 1] - 0.5)));
      for (int c = c0; c <= c1; ++c) mask[std::size_t(r) * width + c] = 1;
    }
  }
}

}  // namespace

double line_weight(LineKind kind) {
  return kind == LineKind::visible ? 0.5 : kind == LineKind::hidden ? 0.25 : 0.13;  // thin and centre 0.13
}

std::string svg_drawing(const Drawing& d) {
  std::string s = fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}mm\" height=\"{1}mm\" viewBox=\"0 0 {0} {1}\">\n"
      "<title>render3d views: {2} angle projection, scale {3}</title>\n"
      "<rect width=\"{0}\" height=\"{1}\" fill=\"white\"/>\n",
      num(d.width), num(d.height), d.angle == ProjectionAngle::third ? "third" : "first", scale_label(d.scale));
  auto group = [&](LineKind kind, std::size_t first, std::size_t count) {
    std::string body;
    for (std::size_t i = first; i < first + count; ++i) {
      const SheetLine& l = d.lines[i];
      if (l.kind != kind) continue;
      body += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"{}/>\n", num(l.a.x), num(l.a.y), num(l.b.x), num(l.b.y),
                          l.dash_phase > 0 ? fmt::format(" stroke-dashoffset=\"{}\"", num(l.dash_phase)) : "");
    }
    if (body.empty()) return;
    s += fmt::format("<g class=\"{}\" fill=\"none\" stroke=\"black\" stroke-width=\"{}\" stroke-linecap=\"round\"{}>\n",
                     line_kind_name(kind), num(line_weight(kind)),
                     [&] {
                       std::string a;
                       for (double v : dash_pattern(kind)) a += (a.empty() ? "" : " ") + num(v);
                       return a.empty() ? a : " stroke-dasharray=\"" + a + "\"";
                     }());
    s += body + "</g>\n";
  };
  std::size_t in_views = 0;
  for (const SheetView& v : d.views) {
    s += fmt::format("<g id=\"{}\">\n", sheet_view_name(v.kind));
    group(LineKind::visible, v.first_line, v.line_count);
    group(LineKind::hidden, v.first_line, v.line_count);
    group(LineKind::center, v.first_line, v.line_count);
    s += "</g>\n";
    in_views = std::max(in_views, v.first_line + v.line_count);
  }
  // Dimension lines and arrowheads.
  if (in_views < d.lines.size() || !d.fills.empty()) {
    s += "<g id=\"dimensions\">\n";
    group(LineKind::thin, in_views, d.lines.size() - in_views);
    for (const auto& f : d.fills) {
      std::string path;
      for (std::size_t i = 0; i < f.size(); ++i) path += fmt::format("{}{} {} ", i ? "L" : "M", num(f[i].x), num(f[i].y));
      s += "<path d=\"" + path + "Z\" fill=\"black\"/>\n";
    }
    s += "</g>\n";
  }
  if (!d.symbol_lines.empty() || !d.symbol_circles.empty()) {
    s += "<g id=\"projection-symbol\" fill=\"none\" stroke=\"black\">\n";
    for (const SheetLine& l : d.symbol_lines)
      s += fmt::format("<line x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke-width=\"{}\"/>\n", num(l.a.x), num(l.a.y),
                       num(l.b.x), num(l.b.y), num(line_weight(l.kind)));
    for (const auto& c : d.symbol_circles)
      s += fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"{}\" stroke-width=\"{}\"/>\n", num(c.center.x), num(c.center.y),
                       num(c.radius), num(line_weight(LineKind::visible)));
    s += "</g>\n";
  }
  // Spaces kept as written (the title line spaces its parts with several).
  s += "<g font-family=\"Liberation Sans, Arial, Helvetica, sans-serif\" fill=\"black\" xml:space=\"preserve\" "
       "style=\"white-space:pre\">\n";
  for (const SheetText& t : d.texts) {
    s += fmt::format("<text x=\"{}\" y=\"{}\" font-size=\"{}\"{}{}>{}</text>\n", num(t.at.x), num(t.at.y),
                     num(t.size * kEmPerCapHeight), t.centred ? " text-anchor=\"middle\"" : "",
                     t.angle != 0 ? fmt::format(" transform=\"rotate({} {} {})\"", num(-t.angle), num(t.at.x), num(t.at.y)) : "",
                     xml_escape(t.text));
  }
  s += "</g>\n</svg>\n";
  return s;
}

Image raster_drawing(const Drawing& d, double dpi) {
  if (!(dpi >= 10 && dpi <= 2400)) throw UsageError("views: dpi must be 10..2400, got " + fmt::format("{}", dpi));
  const double px_per_mm = dpi / 25.4;
  const int width = std::max(1, int(std::ceil(d.width * px_per_mm))), height = std::max(1, int(std::ceil(d.height * px_per_mm)));
  if (double(width) * height > 1e8) throw UsageError("views: the image would have more than 1e8 pixels; lower the dpi");
  constexpr int kSub = 3;  // samples per pixel along each axis
  const int sw = width * kSub, sh = height * kSub;
  const double k = px_per_mm * kSub;  // samples per mm
  std::vector<std::uint16_t> mask(std::size_t(sw) * sh, 0);
  auto stroke = [&](vec2 a, vec2 b, double weight) {
    ScreenSegment seg{float(a.x * k), float(a.y * k), float(b.x * k), float(b.y * k), 1};
    // At least a pixel wide, so thin lines stay continuous at low dpi.
    rasterize_segment(seg, float(std::max(weight * k, double(kSub)) / 2), mask.data(), sw, 0, sh);
  };
  for (const SheetLine& l : d.lines) {
    const double w = line_weight(l.kind);
    const std::vector<double> pattern = dash_pattern(l.kind);
    if (pattern.empty()) {
      stroke(l.a, l.b, w);
      continue;
    }
    // Dashes as SVG's stroke-dasharray with stroke-dashoffset lays them out: the pattern
    // starts dash_phase into its period at the line's start.
    const double len = glm::length(l.b - l.a);
    const vec2 dir = len > 0 ? (l.b - l.a) / len : vec2(0);
    double t = -l.dash_phase;
    for (std::size_t k = 0; t < len; t += pattern[k], k = (k + 1) % pattern.size()) {
      if (k % 2) continue;  // a gap
      const double t0 = std::max(t, 0.0), t1 = std::min(t + pattern[k], len);
      if (t1 > t0) stroke(l.a + t0 * dir, l.a + t1 * dir, w);
    }
  }
  for (const SheetLine& l : d.symbol_lines) stroke(l.a, l.b, line_weight(l.kind));
  for (const auto& c : d.symbol_circles) {
    constexpr int kPieces = 96;
    for (int i = 0; i < kPieces; ++i) {
      const double a0 = 2 * kPi * i / kPieces, a1 = 2 * kPi * (i + 1) / kPieces;
      stroke(c.center + c.radius * vec2(std::cos(a0), std::sin(a0)), c.center + c.radius * vec2(std::cos(a1), std::sin(a1)),
             line_weight(LineKind::visible));
    }
  }
  for (const auto& f : d.fills) {
    std::vector<vec2> o;
    for (const vec2& p : f) o.push_back(p * k);
    fill_outlines({o}, mask.data(), sw, sh);
  }
  for (const SheetText& t : d.texts) {
    text::TextOptions to;
    to.text = t.text;
    to.size = t.size;
    to.halign = t.centred ? "center" : "left";
    to.curve_segments = 4;
    Diagnostics ignored;  // the default font and alignments
    const text::TextShape shape = text::make_text(to, ignored);
    const double a = radians(t.angle);
    // Glyph x along the reading direction, glyph y up: on the sheet (y down) rotated by angle.
    const vec2 xdir(std::cos(a), -std::sin(a)), ydir(-std::sin(a), -std::cos(a));
    for (const Polygon2d& g : shape.glyphs) {
      std::vector<std::vector<vec2>> outlines;
      for (const Outline2d& o : g.outlines) {
        outlines.emplace_back();
        for (const vec2& p : o) outlines.back().push_back((t.at + p.x * xdir + p.y * ydir) * k);
      }
      fill_outlines(outlines, mask.data(), sw, sh);
    }
  }
  // Box filter to pixels: black ink on white, opaque.
  Image image(width, height, 4, 1.0f);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      int ink = 0;
      for (int sy = 0; sy < kSub; ++sy)
        for (int sx = 0; sx < kSub; ++sx) ink += mask[std::size_t(y * kSub + sy) * sw + x * kSub + sx] != 0;
      const float v = 1.0f - float(ink) / float(kSub * kSub);
      float* p = image.pixel(x, y);
      p[0] = p[1] = p[2] = v;
      p[3] = 1.0f;
    }
  return image;
}

bool is_drawing_path(const std::string& path) {
  return lower_extension(path) == ".svg" || is_writable_image_path(path);
}

void write_drawing(const Drawing& d, const std::string& path, double dpi) {
  if (lower_extension(path) == ".svg") {
    write_text_atomically(path, svg_drawing(d));
    return;
  }
  if (!is_writable_image_path(path))
    throw UsageError("cannot write a drawing to '" + path + "': use .svg or an image (.png .jpg .tif)");
  write_image(raster_drawing(d, dpi), path);
}

}  // namespace r3d
