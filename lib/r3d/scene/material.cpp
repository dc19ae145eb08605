#include "r3d/scene/material.h"

namespace r3d {

std::optional<Shading> parse_shading(const std::string& name) {
  if (name == "flat") return Shading::flat;
  if (name == "gouraud") return Shading::gouraud;
  if (name == "phong") return Shading::phong;
  if (name == "wireframe") return Shading::wireframe;
  if (name == "hidden-line" || name == "hidden_line") return Shading::hidden_line;
  return std::nullopt;
}

const char* shading_name(Shading s) {
  switch (s) {
    case Shading::flat: return "flat";
    case Shading::gouraud: return "gouraud";
    case Shading::phong: return "phong";
    case Shading::wireframe: return "wireframe";
    case Shading::hidden_line: return "hidden-line";
  }
  return "?";
}

}  // namespace r3d
