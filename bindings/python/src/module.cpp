// The render3d Python module (SPEC §4). Every function is one library call; this file only
// wires the per-class declarations together.
#include "common.h"

PYBIND11_MODULE(_render3d, m) {
  using namespace r3d::py_bind;
  m.doc() =
      "render3d: CPU 3D rendering of meshes and scenes.\n\n"
      "World space is right-handed and Z-up; lengths are world units; colours are linear floats\n"
      "(8-bit files are sRGB encoded). See docs/python.md.";
  m.attr("__version__") = R3D_VERSION;
  declare_errors(m);
  declare_image(m);
  declare_compare(m);
  declare_mesh(m);
  declare_texture(m);
  declare_scene(m);
  declare_solid(m);
  declare_render(m);
  declare_views(m);
}
