// Appearance and rendering statements: OpenSCAD's color(), render3d's material(), camera(),
// light(). Colour arguments are OpenSCAD colours everywhere: [r, g, b(, a)] in 0..1 as
// displayed (sRGB), "name" (CSS/SVG) or "#rgb", "#rgba", "#rrggbb", "#rrggbbaa"; they are
// converted to the linear colours Material and Light hold.
#include "r3d/core/error.h"
#include "r3d/image/color.h"
#include "r3d/lang/evaluator.h"

#include <cctype>
#include <cmath>

namespace r3d::lang {
namespace {

// The ray tracer's bound (raytrace/ray_tracer.h kMaxAreaSamples; lang does not include it).
constexpr int kMaxLightSamples = 64;

// Parses an OpenSCAD colour value into linear RGBA; false when it is not one.
bool parse_color_value(const Value& v, glm::vec4& out) {
  if (v.is_vector()) {
    const auto& e = v.as_vector();
    if (e.size() < 3 || e.size() > 4) return false;
    float c[4] = {0, 0, 0, 1};
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (!e[i].is_number()) return false;
      c[i] = float(e[i].as_number());
    }
    out = glm::vec4(srgb_to_linear(c[0]), srgb_to_linear(c[1]), srgb_to_linear(c[2]), c[3]);
    return true;
  }
  if (!v.is_string()) return false;
  std::string s = v.as_string();
  if (s.empty()) return false;
  if (s[0] == '#') {
    // OpenSCAD's short forms: #rgb and #rgba.
    if (s.size() == 4 || s.size() == 5) {
      std::string longer = "#";
      for (std::size_t i = 1; i < s.size(); ++i) longer += std::string(2, s[i]);
      s = longer;
    }
  } else if (!std::isalpha(static_cast<unsigned char>(s[0]))) {
    return false;
  }
  auto c = parse_color(s);
  if (!c) return false;
  out = *c;
  return true;
}

csg::NodePtr with_appearance(ModuleCall& c, const Material& m) {
  c.ev.push_material(m);
  std::vector<csg::NodePtr> kids;
  try {
    kids = c.children();
  } catch (...) {
    c.ev.pop_material();
    throw;
  }
  c.ev.pop_material();
  auto g = group_of(std::move(kids), c.loc(), c.name());
  return g ? csg::with_material(g, m) : nullptr;
}

csg::NodePtr m_color(ModuleCall& c) {
  auto a = c.bind({"c", "alpha"});
  Material m = c.ev.material();
  glm::vec4 col;
  if (parse_color_value(a[0], col)) {
    m.color = col;
  } else if (!a[0].is_undef()) {
    c.warn("Unable to parse color \"" + a[0].to_str() + "\"");
  }
  if (a[1].is_number()) m.color.a = float(a[1].as_number());
  return with_appearance(c, m);
}

float number_arg(ModuleCall& c, const Value& v, const char* name, float def) {
  if (v.is_undef()) return def;
  if (!v.is_number()) c.fail(c.name() + "(): '" + name + "' must be a number, not " + v.to_echo());
  return float(v.as_number());
}

vec3 vec3_arg(ModuleCall& c, const Value& v, const char* name, const vec3& def) {
  if (v.is_undef()) return def;
  double x, y, z;
  if (!v.get_vec3(x, y, z, 0.0)) c.fail(c.name() + "(): '" + name + "' must be [x, y, z], not " + v.to_echo());
  return vec3(x, y, z);
}

csg::NodePtr m_material(ModuleCall& c) {
  auto a = c.bind({"color", "ambient", "diffuse", "specular", "shininess", "alpha", "shading"}, {"reflect", "ior"});
  Material m = c.ev.material();
  if (!a[0].is_undef()) {
    glm::vec4 col;
    if (!parse_color_value(a[0], col)) c.fail("material(): cannot use " + a[0].to_echo() + " as a colour");
    m.color = col;
  }
  m.ambient = number_arg(c, a[1], "ambient", m.ambient);
  m.diffuse = number_arg(c, a[2], "diffuse", m.diffuse);
  m.specular = number_arg(c, a[3], "specular", m.specular);
  m.shininess = number_arg(c, a[4], "shininess", m.shininess);
  m.color.a = number_arg(c, a[5], "alpha", m.color.a);
  if (!a[6].is_undef()) {
    const std::optional<Lighting> l = a[6].is_string() ? parse_lighting(a[6].as_string()) : std::nullopt;
    if (!l) c.fail("material(): shading must be \"flat\", \"gouraud\" or \"phong\", not " + a[6].to_echo());
    m.lighting = *l;
  }
  // Ray tracing: a mirrored fraction, and the index of refraction of see-through materials.
  m.reflect = number_arg(c, a[7], "reflect", m.reflect);
  if (!(m.reflect >= 0 && m.reflect <= 1)) c.fail("material(): reflect must be between 0 and 1");
  m.ior = number_arg(c, a[8], "ior", m.ior);
  if (!(m.ior > 0) || !std::isfinite(m.ior)) c.fail("material(): ior must be a positive number (glass: 1.5)");
  return with_appearance(c, m);
}

csg::NodePtr m_camera(ModuleCall& c) {
  auto a = c.bind({"eye", "center", "up", "fov", "projection"}, {"vanishing"});
  c.warn_if_children();
  Camera cam;
  if (!a[5].is_undef()) {
    // The seed's 1/2/3-point perspective: intercepts d_i on the world axes, 0 = none.
    cam.vanishing = vec3_arg(c, a[5], "vanishing", vec3(0));
    for (int i = 0; i < 3; ++i)
      if (!std::isfinite(cam.vanishing[i])) c.fail("camera(): vanishing must hold finite numbers");
  }
  cam.eye = vec3_arg(c, a[0], "eye", cam.eye);
  cam.center = vec3_arg(c, a[1], "center", cam.center);
  cam.up = vec3_arg(c, a[2], "up", cam.up);
  cam.fov = number_arg(c, a[3], "fov", float(cam.fov));
  if (!a[4].is_undef()) {
    if (!a[4].is_string()) c.fail("camera(): projection must be a string, not " + a[4].to_echo());
    try {
      cam.projection = parse_projection(a[4].as_string(), "camera(): projection");
    } catch (const UsageError& e) {
      c.fail(e.what());
    }
  }
  if (glm::length(cam.center - cam.eye) == 0) c.fail("camera(): eye and center are the same point");
  if (!(cam.fov > 0 && cam.fov < 180)) c.fail("camera(): fov must be between 0 and 180 degrees");
  c.ev.set_camera(cam, c.loc());
  return nullptr;
}

csg::NodePtr m_light(ModuleCall& c) {
  auto a = c.bind({"direction", "position", "color", "intensity", "shadows"}, {"size", "samples"});
  c.warn_if_children();
  Light l;
  if (!a[0].is_undef() && !a[1].is_undef()) c.fail("light(): give direction= or position=, not both");
  if (!a[0].is_undef()) {
    l.kind = Light::Kind::directional;
    l.direction = vec3_arg(c, a[0], "direction", l.direction);
    if (glm::length(l.direction) == 0) c.fail("light(): direction must not be [0, 0, 0]");
  } else if (!a[1].is_undef()) {
    l.kind = Light::Kind::point;
    l.position = vec3_arg(c, a[1], "position", l.position);
  } else {
    c.fail("light() needs direction=[x, y, z] or position=[x, y, z]");
  }
  if (!a[2].is_undef()) {
    glm::vec4 col;
    if (!parse_color_value(a[2], col)) c.fail("light(): cannot use " + a[2].to_echo() + " as a colour");
    l.color = vec3(col.r, col.g, col.b);
  }
  l.intensity = number_arg(c, a[3], "intensity", float(l.intensity));
  if (!a[4].is_undef()) {
    if (!a[4].is_bool()) c.fail("light(): shadows must be true or false, not " + a[4].to_echo());
    l.shadows = a[4].as_bool();
  }
  // An area light (soft shadows when ray traced): a square of side `size`, samples x samples points.
  l.size = number_arg(c, a[5], "size", 0.0f);
  if (!(l.size >= 0) || !std::isfinite(l.size)) c.fail("light(): size must be a number >= 0");
  if (l.size > 0 && l.kind != Light::Kind::point) c.fail("light(): an area light (size > 0) needs position=");
  if (!a[6].is_undef()) {
    const double n = number_arg(c, a[6], "samples", 1.0f);
    if (!(n >= 1 && n <= kMaxLightSamples) || n != std::floor(n))
      c.fail("light(): samples must be a whole number from 1 to " + std::to_string(kMaxLightSamples) +
             " (per side of the light's square)");
    l.samples = int(n);
  }
  c.ev.add_light(l);
  return nullptr;
}

// axes(length): the coordinate axes, drawn by the renderer (red x, green y, blue z).
csg::NodePtr m_axes(ModuleCall& c) {
  auto a = c.bind({"length"});
  c.warn_if_children();
  const double length = a[0].is_undef() ? 10.0 : number_arg(c, a[0], "length", 10.0f);
  if (!(length > 0) || !std::isfinite(length)) c.fail("axes(): length must be a positive number");
  c.ev.set_axes(length);
  return nullptr;
}

}  // namespace

void add_scene_modules(Builtins& b) {
  auto& m = b.modules;
  m["color"] = m_color;
  m["material"] = m_material;
  m["camera"] = m_camera;
  m["light"] = m_light;
  m["axes"] = m_axes;
}

}  // namespace r3d::lang
