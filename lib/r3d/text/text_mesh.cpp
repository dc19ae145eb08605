#include "r3d/text/text_mesh.h"

#include "r3d/core/diagnostics.h"
#include "r3d/csg/clipper_paths.h"
#include "r3d/csg/triangulate_2d.h"
#include "r3d/text/text_shape.h"

namespace r3d::text {

Mesh label_mesh(const std::string& text) {
  TextOptions o;
  o.text = text;
  o.size = 1;
  o.halign = "center";
  o.valign = "center";
  Diagnostics ignored;  // the default font, valid alignments: nothing to hear about
  Polygon2d shape;
  for (const Polygon2d& g : make_text(o, ignored).glyphs)
    shape.outlines.insert(shape.outlines.end(), g.outlines.begin(), g.outlines.end());
  const csg::Triangulation2d t = csg::triangulate(csg::sanitize(shape, {}));
  Mesh mesh;
  for (const vec2& p : t.points) mesh.positions.emplace_back(p, 0.0);
  for (const auto& tri : t.triangles) mesh.triangles.emplace_back(tri[0], tri[1], tri[2]);
  return mesh;
}

}  // namespace r3d::text
