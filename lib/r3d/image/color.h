// Colour encoding: linear floats inside, sRGB for 8-bit files.
#pragma once

#include <glm/glm.hpp>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

namespace r3d {

float srgb_to_linear(float v);
float linear_to_srgb(float v);
// Linear [0,1] to an 8-bit sRGB code, rounded to nearest.
std::uint8_t linear_to_srgb8(float v);
// `pixels` linear premultiplied RGBA pixels to 8-bit sRGB with straight alpha, as write_image
// stores them in a PNG: each colour divided by alpha where alpha > 0, then linear_to_srgb8;
// alpha clamped to 0..1 and rounded to 255ths.
void premultiplied_to_srgb8(const float* rgba, std::size_t pixels, std::uint8_t* out);

// Parses "#rrggbb", "#rrggbbaa", "r,g,b" or "r,g,b,a" (linear 0..1) or a CSS/SVG colour name
// (sRGB, as OpenSCAD's color() takes them). Returns linear RGBA, or nothing when malformed.
std::optional<glm::vec4> parse_color(const std::string& text);

}  // namespace r3d
