// Surface appearance: the seed's lighting model, which is POV-Ray's finish
// I = Ka*C + sum over lights Ip*(Kd*C*(N.L) + Ks*(N.H)^shininess), specular untinted.
#pragma once

#include <glm/glm.hpp>

#include <optional>
#include <string_view>

namespace r3d {

// How a surface is lit: one normal per face, lit vertices interpolated, or normals
// interpolated and lit per sample.
enum class Lighting { flat, gouraud, phong };
// What is drawn of an object: its lit surfaces, its feature edges alone, or its visible
// feature edges over surfaces filled with the background (lighting is unused for lines).
enum class DrawMode { surface, wireframe, hidden_line };

struct Material {
  glm::vec4 color{0.947f, 0.680f, 0.0252f, 1.0f};  // linear RGB + alpha (OpenSCAD's #f9d72c)
  float ambient = 0.1f;
  float diffuse = 0.7f;
  float specular = 0.3f;
  float shininess = 32.0f;
  // Ray tracing only (the rasterizer draws the material as if both were unset): the fraction
  // of the mirrored ray's colour added (POV-Ray's `reflection`), and the index of refraction of
  // a see-through material (alpha < 1), which then refracts and reflects by Fresnel's law.
  float reflect = 0.0f;
  float ior = 1.0f;
  Lighting lighting = Lighting::phong;
  DrawMode draw = DrawMode::surface;
};

// Whether an object of this material is drawn with interpolated vertex normals.
inline bool smooth_shaded(const Material& m) { return m.draw == DrawMode::surface && m.lighting != Lighting::flat; }

// A shading as the edges name it (the CLI's --shading, Python's shading=, the editor):
// flat | gouraud | phong, surfaces lit so; wireframe | hidden-line, lines, lighting untouched.
struct ShadingChoice {
  std::optional<Lighting> lighting;
  DrawMode draw = DrawMode::surface;
  bool operator==(const ShadingChoice&) const = default;
};
// Throws UsageError "what: expected 'flat', ... or 'hidden-line', got 'name'" for another name.
ShadingChoice parse_shading(std::string_view name, std::string_view what);
// Gives the material the shading: its lighting model and draw mode, or just its draw mode.
void set_shading(Material& m, const ShadingChoice& shading);
// The shading name of a material: its draw mode's for lines, else its lighting model's.
const char* shading_name(const Material& m);
// The lighting models alone ("flat", "gouraud", "phong"), as the language's material() takes them.
std::optional<Lighting> parse_lighting(std::string_view name);
const char* lighting_name(Lighting lighting);

}  // namespace r3d
