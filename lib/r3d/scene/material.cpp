#include "r3d/scene/material.h"

#include "r3d/core/error.h"
#include "r3d/core/names.h"

#include <string>

namespace r3d {
namespace {

constexpr std::array<Named<ShadingChoice>, 6> kShadings{{
    {"flat", {Lighting::flat, DrawMode::surface}},
    {"gouraud", {Lighting::gouraud, DrawMode::surface}},
    {"phong", {Lighting::phong, DrawMode::surface}},
    {"wireframe", {std::nullopt, DrawMode::wireframe}},
    {"hidden-line", {std::nullopt, DrawMode::hidden_line}},
    {"hidden_line", {std::nullopt, DrawMode::hidden_line}, true}}};

}  // namespace

ShadingChoice parse_shading(std::string_view name, std::string_view what) {
  if (const auto s = find_named(kShadings, name)) return *s;
  throw UsageError(std::string(what) + ": expected " + named_list(kShadings) + ", got '" + std::string(name) + "'");
}

void set_shading(Material& m, const ShadingChoice& shading) {
  if (shading.lighting) m.lighting = *shading.lighting;
  m.draw = shading.draw;
}

const char* shading_name(const Material& m) {
  if (m.draw == DrawMode::surface) return lighting_name(m.lighting);
  return name_of(kShadings, ShadingChoice{std::nullopt, m.draw});
}

std::optional<Lighting> parse_lighting(std::string_view name) {
  const auto s = find_named(kShadings, name);
  return s && s->draw == DrawMode::surface ? s->lighting : std::nullopt;
}

const char* lighting_name(Lighting lighting) { return name_of(kShadings, ShadingChoice{lighting, DrawMode::surface}); }

}  // namespace r3d
