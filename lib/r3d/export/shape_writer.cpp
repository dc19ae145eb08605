#include "r3d/export/shape_writer.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"

#include <fmt/format.h>


namespace r3d {

std::string dxf_text(const Polygon2d& shape) {
  std::string s = "  0\nSECTION\n  2\nHEADER\n  0\nENDSEC\n  0\nSECTION\n  2\nENTITIES\n";
  for (const Outline2d& o : shape.outlines)
    for (std::size_t i = 0, n = o.size(); i < n; ++i) {
      const vec2 &p = o[i], &q = o[(i + 1) % n];
      // %.17g: the file must give back exactly the coordinates we computed.
      s += fmt::format("  0\nLINE\n  8\n0\n 10\n{:.17g}\n 20\n{:.17g}\n 11\n{:.17g}\n 21\n{:.17g}\n", p.x, p.y, q.x, q.y);
    }
  return s + "  0\nENDSEC\n  0\nEOF\n";
}

std::string svg_text(const Polygon2d& shape) {
  Bounds b;
  for (const Outline2d& o : shape.outlines)
    for (const vec2& p : o) b.add(vec3(p, 0.0));
  if (b.empty()) b.add(vec3(0.0));
  std::string d;
  for (const Outline2d& o : shape.outlines) {
    for (std::size_t i = 0; i < o.size(); ++i) d += fmt::format("{}{:.17g},{:.17g} ", i ? "L" : "M", o[i].x, -o[i].y);
    d += "z ";
  }
  const vec3 size = b.size();
  return fmt::format(
      "<?xml version=\"1.0\" standalone=\"no\"?>\n"
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0:.17g}mm\" height=\"{1:.17g}mm\" "
      "viewBox=\"{2:.17g} {3:.17g} {0:.17g} {1:.17g}\">\n"
      "<path d=\"{4}\" fill=\"lightgray\" fill-rule=\"nonzero\" stroke=\"black\" stroke-width=\"0.2\"/>\n</svg>\n",
      size.x, size.y, b.min.x, -b.max.y, d);
}

bool is_shape_path(const std::string& path) {
  const std::string ext = lower_extension(path);
  return ext == ".dxf" || ext == ".svg";
}

void write_shape(const Polygon2d& shape, const std::string& path) {
  write_text_atomically(path, lower_extension(path) == ".svg" ? svg_text(shape) : dxf_text(shape));
}

}  // namespace r3d
