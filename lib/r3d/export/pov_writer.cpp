#include "r3d/export/pov_writer.h"

#include "r3d/io/atomic_file.h"

#include <fmt/format.h>

#include <cmath>

namespace r3d {
namespace {

std::string vec(const vec3& v) { return fmt::format("<{:.10g},{:.10g},{:.10g}>", v.x, v.y, v.z); }

// A see-through material with an index of refraction: the ray tracer refracts through it.
bool dielectric(const Material& m) { return m.color.a < 1.0f && m.ior != 1.0f; }

// The ray tracer's reflection as POV-Ray's finish (ray_tracer.cpp combines them alike): a
// constant fraction, or for a dielectric Fresnel's from `reflect` up to 1, conserving energy
// (what is reflected is not transmitted).
std::string ray_finish(const Material& m) {
  if (dielectric(m)) return fmt::format(" reflection {{ {:.9g}, 1 fresnel on }} conserve_energy", m.reflect);
  if (m.reflect > 0) return fmt::format(" reflection {{ {:.9g} }}", m.reflect);
  return "";
}

// POV-Ray's trace depth: one ray per pixel, unless something reflects or refracts (then the
// ray tracer's depth bound, past which both return black, and POV-Ray's default adc_bailout
// 1/255, which is the ray tracer's kRayBailout).
std::string trace_settings(const Scene& scene, const RenderOptions& opt) {
  bool rays = false;
  for (const auto& obj : scene.objects)
    if (obj.mesh && !obj.mesh->triangles.empty()) rays |= obj.material.reflect > 0 || dielectric(obj.material);
  return rays ? fmt::format("max_trace_level {}", opt.max_depth + 1) : "max_trace_level 1";
}

std::string area_light(const Light& l, const vec3& target) {
  if (l.kind != Light::Kind::point || !(l.size > 0) || l.samples < 2) return "";
  const AreaLightAxes a = area_light_axes(l, target);
  // Jitter off; adaptive deep enough that POV-Ray tests every grid point (the ray tracer's
  // subdivision), not only the corners of regions whose corners agree.
  return fmt::format(" area_light {}, {}, {}, {} adaptive 64", vec(a.axis1), vec(a.axis2), l.samples, l.samples);
}

void write_object(std::string& out, const Object& obj, const Material& drawn, bool casts_shadows) {
  const auto mesh = shading_mesh(obj, drawn);  // keep it alive while writing
  const Mesh& m = *mesh;
  const Material& mat = obj.material;
  out += fmt::format("// {}\nmesh2 {{\n  vertex_vectors {{ {}", obj.name.empty() ? "object" : obj.name,
                     m.positions.size());
  for (const auto& p : m.positions) out += ",\n    " + vec(p);
  out += "\n  }\n";
  // POV-Ray interpolates mesh2 normals per pixel, which is Phong shading (it has no Gouraud);
  // without normals it shades with the face normal, which is flat shading.
  const bool smooth = smooth_shaded(drawn) && m.has_normals();
  if (smooth) {
    out += fmt::format("  normal_vectors {{ {}", m.normals.size());
    for (const auto& n : m.normals) out += ",\n    " + vec(n);
    out += "\n  }\n";
  }
  out += fmt::format("  face_indices {{ {}", m.triangles.size());
  for (const auto& t : m.triangles) out += fmt::format(",\n    <{},{},{}>", t.x, t.y, t.z);
  out += "\n  }\n";
  // A refracting closed mesh gets an inside (any direction serves POV-Ray's test of a closed mesh).
  if (dielectric(mat) && !obj.two_sided) out += "  inside_vector <0,0,1>\n";
  out += fmt::format("  pigment {{ rgbt <{:.9g},{:.9g},{:.9g},{:.9g}> }}\n", mat.color.r, mat.color.g,
                     mat.color.b, 1.0f - mat.color.a);
  // The seed's lighting model term by term: ambient Ka*C (ambient_light 1), Lambert diffuse
  // Kd*C*(N.L), untinted specular Ks*(N.H)^n with roughness = 1/n.
  out += fmt::format("  finish {{ ambient {:.9g} diffuse {:.9g} specular {:.9g} roughness {:.9g}{} }}\n",
                     mat.ambient, mat.diffuse, mat.specular, 1.0 / mat.shininess, ray_finish(mat));
  if (dielectric(mat)) out += fmt::format("  interior {{ ior {:.9g} }}\n", mat.ior);
  // Without shadows the objects cast none (rather than `shadowless` lights, which in POV-Ray
  // 3.7 also lose their highlights).
  out += casts_shadows ? "}\n" : "  no_shadow\n}\n";
}

}  // namespace

std::string pov_scene(const Scene& scene, const RenderOptions& opt) {
  const double aspect = double(opt.width) / opt.height;
  const Camera cam = resolve_camera(scene, opt.view, aspect);

  std::string out;
  out += "// Written by render3d export: the same triangles, camera, lights and finish as\n";
  out += fmt::format("// `render3d render` at {}x{}. Render with:\n", opt.width, opt.height);
  out += fmt::format("//   povray +I<this file> +O<out.png> +W{} +H{} -D -A +UA +FN\n", opt.width, opt.height);
  out += fmt::format("#version 3.7;\nglobal_settings {{ assumed_gamma 1.0 {} ambient_light rgb 1 }}\n",
                     trace_settings(scene, opt));
  if (opt.transparent) out += "background { rgbt <0,0,0,1> }\n";
  else
    out += fmt::format("background {{ rgbt <{:.9g},{:.9g},{:.9g},{:.9g}> }}\n", opt.background.r,
                       opt.background.g, opt.background.b, 1.0f - opt.background.a);

  // The camera as explicit vectors, no look_at: POV-Ray's ray through image coordinates
  // (u, v) in [-1/2, 1/2] is direction + u*right + v*up, which is exactly our projection.
  const mat4 view = view_matrix(cam);
  const vec3 right(view[0][0], view[1][0], view[2][0]);
  const vec3 up(view[0][1], view[1][1], view[2][1]);
  const vec3 fwd = -vec3(view[0][2], view[1][2], view[2][2]);
  if (cam.has_vanishing()) {
    // The vanishing-point transform and the parallel view make one projective camera: rows x,
    // y and w of the clip matrix are a 3 x 4 pinhole matrix [A | b]. Its centre is -A^-1 b, and
    // the ray through NDC (X, Y) is A^-1 (X, Y, 1): POV-Ray's direction + u*right + v*up with
    // u = X/2, v = Y/2 (the vectors need not be perpendicular: the view may be skewed).
    const mat4 m = camera_matrix(cam, aspect);
    // glm is column-major: column j of A is (m[j][0], m[j][1], m[j][3]).
    const glm::dmat3 a(vec3(m[0][0], m[0][1], m[0][3]), vec3(m[1][0], m[1][1], m[1][3]),
                       vec3(m[2][0], m[2][1], m[2][3]));
    const vec3 b(m[3][0], m[3][1], m[3][3]);
    if (!(std::abs(glm::determinant(a)) > 1e-300))
      throw UsageError("POV-Ray export: this vanishing-point camera has its centre of projection at infinity");
    const glm::dmat3 inv = glm::inverse(a);
    out += fmt::format("camera {{ perspective location {} direction {} right {} up {} }}\n", vec(-(inv * b)),
                       vec(inv * vec3(0, 0, 1)), vec(inv * vec3(2, 0, 0)), vec(inv * vec3(0, 2, 0)));
  } else if (cam.projection == Projection::parallel) {
    const double h = cam.height_at_center(), w = h * aspect;
    // Rays start on the plane through the eye; the fitted eye is outside the scene.
    out += fmt::format("camera {{ orthographic location {} direction {} right {} up {} }}\n",
                       vec(cam.eye), vec(fwd), vec(right * w), vec(up * h));
  } else {
    const double h = 2 * std::tan(radians(cam.fov) / 2), w = h * aspect;
    out += fmt::format("camera {{ perspective location {} direction {} right {} up {} }}\n",
                       vec(cam.eye), vec(fwd), vec(right * w), vec(up * h));
  }
  const double far = std::max(1.0, scene.bounds().empty() ? 1.0 : scene.bounds().radius()) * 1e4;
  std::vector<Light> lights = resolve_lights(scene, cam);
  if (opt.shadows)
    for (auto& l : lights) l.shadows = *opt.shadows;
  // The renderer draws no shadows in line drawings.
  const bool lines = opt.draw && *opt.draw != DrawMode::surface;
  bool any_shadows = false;
  for (const auto& l : lights) any_shadows |= l.shadows && !lines;
  for (const auto& l : lights) {
    const vec3 c = l.color * l.intensity;
    // Only when other lights cast shadows does one without need `shadowless` (which costs
    // its highlights in POV-Ray 3.7: a known difference for such mixed scenes).
    const char* shadowless = any_shadows && !l.shadows ? " shadowless" : "";
    if (l.kind == Light::Kind::directional) {
      const vec3 d = glm::normalize(l.direction);
      out += fmt::format("light_source {{ {} color rgb {} parallel point_at {}{} }}\n",
                         vec(cam.center + d * far), vec(c), vec(cam.center), shadowless);
    } else {
      out += fmt::format("light_source {{ {} color rgb {}{}{} }}\n", vec(l.position), vec(c),
                         area_light(l, scene.bounds().empty() ? vec3(0) : scene.bounds().center()), shadowless);
    }
  }
  for (const auto& obj : scene.objects) {
    if (!obj.mesh || obj.mesh->triangles.empty()) continue;
    const Material drawn = drawn_material(obj, opt);
    write_object(out, obj, drawn, any_shadows && drawn.draw != DrawMode::wireframe);
  }
  return out;
}

void write_pov(const Scene& scene, const RenderOptions& options, const std::string& path) {
  write_text_atomically(path, pov_scene(scene, options));
}

}  // namespace r3d
