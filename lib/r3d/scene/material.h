// Surface appearance: the seed's lighting model, which is POV-Ray's finish
// I = Ka*C + sum over lights Ip*(Kd*C*(N.L) + Ks*(N.H)^shininess), specular untinted.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace r3d {

enum class Shading { flat, gouraud, phong, wireframe, hidden_line };

// Parses "flat" | "gouraud" | "phong" | "wireframe" | "hidden-line".
std::optional<Shading> parse_shading(const std::string& name);
const char* shading_name(Shading s);

struct Material {
  glm::vec4 color{0.947f, 0.680f, 0.0252f, 1.0f};  // linear RGB + alpha (OpenSCAD's #f9d72c)
  float ambient = 0.1f;
  float diffuse = 0.7f;
  float specular = 0.3f;
  float shininess = 32.0f;
  Shading shading = Shading::phong;
};

}  // namespace r3d
