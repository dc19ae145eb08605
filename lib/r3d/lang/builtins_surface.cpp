// surface(file, center, invert, convexity): a height map from a .dat text file or an image,
// built as OpenSCAD 2021.01 builds it (measured on its exported STL): grid point (column j,
// row i) at x = j, y = i; each cell is four triangles around its centre, which sits at the
// mean of the cell's corners; walls go down to a flat base at min(0, lowest value - 1).
// Image rows run top to bottom, so the image's top row is the largest y; a pixel's height is
// its luminance (0.2126 R + 0.7152 G + 0.0722 B on 0..255) scaled to 0..100, and invert uses
// 1 - luminance (on 0..255) instead.
#include "r3d/csg/triangulate_2d.h"
#include "r3d/io/image_io.h"
#include "r3d/io/quote_word.h"
#include "r3d/lang/solid_modules.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace r3d::lang {
namespace {

struct Grid {
  int rows = 0, columns = 0;
  std::vector<double> z;  // rows * columns, missing values 0
  double at(int i, int j) const { return z[std::size_t(i) * columns + j]; }
};

Grid read_dat(ModuleCall& c, const std::string& path) {
  std::ifstream in(path);
  if (!in) c.fail("cannot open the surface file '" + path + "'");
  std::vector<std::vector<double>> lines;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    std::istringstream words(line);
    std::string w;
    std::vector<double> row;
    while (words >> w) {
      if (row.empty() && w[0] == '#') break;  // a comment line
      char* end = nullptr;
      const double v = std::strtod(w.c_str(), &end);
      if (end == w.c_str() || *end != '\0' || !std::isfinite(v))
        c.fail(path + ":" + std::to_string(number) + ": " + quote_word(w) + " is not a number");
      row.push_back(v);
    }
    if (!row.empty()) lines.push_back(std::move(row));
  }
  Grid g;
  g.rows = int(lines.size());
  for (const auto& r : lines) g.columns = std::max(g.columns, int(r.size()));
  g.z.assign(std::size_t(g.rows) * g.columns, 0.0);
  for (int i = 0; i < g.rows; ++i)
    for (std::size_t j = 0; j < lines[i].size(); ++j) g.z[std::size_t(i) * g.columns + j] = lines[i][j];
  return g;
}

// As terrain(): a few kilobytes of PNG can announce 4000 x 4000 pixels (a gigabyte of mesh),
// so the size is checked on the header, before decoding.
constexpr double kMaxSurfacePixels = 2048.0 * 2048.0;

Grid read_picture(ModuleCall& c, const std::string& path, bool invert) {
  ImageSize size;
  try {
    size = read_image_size(path);
  } catch (const Error& e) {
    c.fail("cannot read the surface image '" + path + "': " + e.what());
  }
  if (double(size.width) * size.height > kMaxSurfacePixels)
    c.fail("surface(): the image '" + path + "' is " + std::to_string(size.width) + " x " +
           std::to_string(size.height) + " pixels, over the 2048 x 2048 a surface may have (scale it down)");
  Image img;
  try {
    img = read_data_image(path);  // 8-bit codes 0..255, no colour decoding
  } catch (const Error& e) {
    c.fail("cannot read the surface image '" + path + "': " + e.what());
  }
  Grid g;
  g.rows = img.height();
  g.columns = img.width();
  g.z.resize(std::size_t(g.rows) * g.columns);
  const int nc = img.channels();
  // 16-bit files: OpenSCAD's PNG decoder keeps the high byte.
  const float top = *std::max_element(img.data(), img.data() + std::size_t(g.rows) * g.columns * nc);
  const double shift = top > 255 ? 256.0 : 1.0;
  for (int y = 0; y < g.rows; ++y)
    for (int x = 0; x < g.columns; ++x) {
      const float* p = img.pixel(x, y);
      auto code = [&](int ch) { return std::floor(p[ch] / shift); };
      const double r = code(0), gr = code(nc >= 3 ? 1 : 0), b = code(nc >= 3 ? 2 : 0);
      double lum = 0.2126 * r + 0.7152 * gr + 0.0722 * b;
      if (invert) lum = 1 - lum;
      g.z[std::size_t(g.rows - 1 - y) * g.columns + x] = lum / 255.0 * 100.0;
    }
  return g;
}

Mesh surface_mesh(const Grid& g, bool center) {
  Mesh m;
  if (g.rows < 2 || g.columns < 2) return m;
  double base = 0;
  for (double v : g.z) base = std::min(base, v - 1);
  const double ox = center ? -(g.columns - 1) / 2.0 : 0, oy = center ? -(g.rows - 1) / 2.0 : 0;
  auto vertex = [&](double x, double y, double z) {
    m.positions.emplace_back(ox + x, oy + y, z);
    return std::uint32_t(m.positions.size() - 1);
  };
  // The top: grid points, then one centre per cell.
  std::vector<std::uint32_t> top(g.z.size());
  for (int i = 0; i < g.rows; ++i)
    for (int j = 0; j < g.columns; ++j) top[std::size_t(i) * g.columns + j] = vertex(j, i, g.at(i, j));
  auto t = [&](int i, int j) { return top[std::size_t(i) * g.columns + j]; };
  for (int i = 1; i < g.rows; ++i)
    for (int j = 1; j < g.columns; ++j) {
      const double mid = (g.at(i - 1, j - 1) + g.at(i - 1, j) + g.at(i, j - 1) + g.at(i, j)) / 4;
      const std::uint32_t c = vertex(j - 0.5, i - 0.5, mid);
      const std::uint32_t a = t(i - 1, j - 1), b = t(i - 1, j), d = t(i, j), e = t(i, j - 1);
      m.triangles.push_back({a, b, c});
      m.triangles.push_back({b, d, c});
      m.triangles.push_back({d, e, c});
      m.triangles.push_back({e, a, c});
    }
  // The walls and the base are flat polygons whose only vertices below the top are the four
  // base corners, as OpenSCAD's polygons (a base of many triangles, e.g. a fan, makes exact
  // booleans between coplanar bases crawl: example010 took 100 s, not 0.5 s). Each wall is
  // triangulated as the polygon it is: base corners, then its top points back.
  const int R = g.rows - 1, C = g.columns - 1;
  const std::array<std::pair<int, int>, 4> corner{{{0, 0}, {0, C}, {R, C}, {R, 0}}};  // ccw from above
  std::array<std::uint32_t, 4> low;
  for (int k = 0; k < 4; ++k) low[k] = vertex(corner[k].second, corner[k].first, base);
  for (int k = 0; k < 4; ++k) {
    const auto [i0, j0] = corner[k];
    const auto [i1, j1] = corner[(k + 1) % 4];
    const int steps = std::max(std::abs(i1 - i0), std::abs(j1 - j0));
    const int di = (i1 > i0) - (i1 < i0), dj = (j1 > j0) - (j1 < j0);
    std::vector<std::uint32_t> wall{low[k], low[(k + 1) % 4]};
    for (int s = steps; s >= 0; --s) wall.push_back(t(i0 + s * di, j0 + s * dj));
    // In the wall's plane: u along the side, v up; the outline made counter-clockwise there.
    Outline2d outline;
    for (std::uint32_t v : wall) {
      const vec3& p = m.positions[v];
      outline.emplace_back(dj != 0 ? p.x * dj : p.y * di, p.z);
    }
    if (signed_area(outline) < 0) {
      std::reverse(outline.begin(), outline.end());
      std::reverse(wall.begin(), wall.end());
    }
    const csg::Triangulation2d tri = csg::triangulate(Polygon2d{{outline}, true});
    if (tri.points.size() != wall.size()) throw Error("surface(): a wall did not triangulate");
    // Outward is to the right of the walk along the side (the ring runs counter-clockwise).
    const vec3 outward(dj == 0 ? di : 0, dj != 0 ? -dj : 0, 0);
    for (const auto& f : tri.triangles) {
      glm::uvec3 face(wall[f[0]], wall[f[1]], wall[f[2]]);
      const vec3 n = glm::cross(m.positions[face[1]] - m.positions[face[0]], m.positions[face[2]] - m.positions[face[0]]);
      if (glm::dot(n, outward) < 0) std::swap(face[1], face[2]);
      m.triangles.push_back(face);
    }
  }
  // The base faces down: clockwise from above.
  m.triangles.push_back({low[0], low[2], low[1]});
  m.triangles.push_back({low[0], low[3], low[2]});
  return m;
}

}  // namespace

std::string data_file_path(const std::string& name, const SourceLoc& from) {
  namespace fs = std::filesystem;
  const fs::path p(name);
  if (p.is_absolute() || from.file.empty()) return p.lexically_normal().string();
  return (fs::path(from.file).parent_path() / p).lexically_normal().string();
}

csg::NodePtr m_surface(ModuleCall& c) {
  auto a = c.bind({"file", "center", "invert", "convexity"});
  c.warn_if_children();
  if (!a[0].is_string()) c.fail("surface() needs file = \"name.dat\" or an image file");
  const std::string path = c.ev.data_file(a[0].as_string(), c.loc());
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) c.fail("cannot open the surface file '" + path + "'");
  const bool center = a[1].is_bool() && a[1].as_bool();
  const bool invert = a[2].is_bool() && a[2].as_bool();
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  const Grid g = ext == ".png" ? read_picture(c, path, invert) : read_dat(c, path);
  if (g.rows < 2 || g.columns < 2) {
    c.warn("surface(): '" + path + "' has fewer than two rows or columns; nothing to build");
    return nullptr;
  }
  return csg::leaf(surface_mesh(g, center), c.loc(), "surface");
}

}  // namespace r3d::lang
