#include "r3d/render/axes.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace r3d {

double default_axes_length(const Bounds& b) {
  if (b.empty()) return 1.0;
  const double extent = std::max(glm::length(glm::max(glm::abs(b.min), glm::abs(b.max))), 1e-6);
  return 1.2 * extent;
}

double axes_length(const Scene& scene, const Bounds& bounds, bool asked) {
  return scene.axes > 0 ? scene.axes : asked ? default_axes_length(bounds) : 0.0;
}

ViewOptions view_with_axes(ViewOptions view, double length) {
  if (length > 0)
    for (int i = 0; i < 3; ++i) {
      vec3 end(0);
      end[i] = length;
      view.also_in_depth.add(end);
      view.also_in_depth.add(-end);
    }
  return view;
}

std::vector<Object> axes_objects(double length, const Camera& cam, double aspect, int width, int height,
                                 double pixel, const AxisLabel& label) {
  const mat4 m = camera_matrix(cam, aspect);
  const CameraCentre centre = camera_centre(cam, aspect);
  // Screen position (samples) of a world point; false behind the eye or beyond a vanishing plane.
  auto screen = [&](const vec3& p, glm::dvec2& out) {
    const vec4 c = m * vec4(p, 1.0);
    if (!(c.w > 0)) return false;
    out = {(c.x / c.w * 0.5 + 0.5) * width, (0.5 - c.y / c.w * 0.5) * height};
    return true;
  };
  // World half width at p along s for `pixel` * 0.75 samples on screen, measured through the
  // camera itself (so perspective, parallel and vanishing-point cameras are alike).
  const double probe = 1e-4 * length;
  auto half_width = [&](const vec3& p, const vec3& s, double& hw) {
    glm::dvec2 a, b;
    if (!screen(p, a) || !screen(p + probe * s, b)) return false;
    const double samples = glm::length(b - a);
    if (!(samples > 0)) return false;
    hw = 0.75 * pixel * probe / samples;
    return true;
  };
  // "X", "Y", "Z" just past each positive end, facing the viewer, about 12 output pixels tall:
  // drawn in the plane through the end across the line of sight, placed through the screen's
  // local mapping (the inverse of its Jacobian there), so every kind of camera is alike.
  Mesh letters[3];
  for (int axis = 0; axis < 3 && label; ++axis) {
    try {
      letters[axis] = label(std::string(1, "XYZ"[axis]));
    } catch (const Error&) {
      // No font: that axis is drawn unlabelled.
    }
  }
  auto add_label = [&](Mesh& mesh, int axis, const vec3& tip) {
    const Mesh& t = letters[axis];
    glm::dvec2 s0, s1, s2, origin;
    const vec3 view = centre.finite ? centre.eye - tip : -centre.forward;
    if (t.triangles.empty() || !(glm::length(view) > 0) || !screen(tip, s0)) return;
    const vec3 helper = std::abs(view.z) < 0.9 * glm::length(view) ? vec3(0, 0, 1) : vec3(0, 1, 0);
    const vec3 e1 = glm::normalize(glm::cross(view, helper)), e2 = glm::normalize(glm::cross(view, e1));
    if (!screen(tip + probe * e1, s1) || !screen(tip + probe * e2, s2)) return;
    const glm::dmat2 jacobian((s1 - s0) / probe, (s2 - s0) / probe);  // world (e1, e2) -> samples
    if (!(std::abs(glm::determinant(jacobian)) > 0)) return;
    const glm::dmat2 to_world = glm::inverse(jacobian);
    // The label's centre: beyond the end, away from the origin on screen (right if end-on).
    const double letter_height = 12 * pixel;
    glm::dvec2 out(1, 0);
    if (screen(vec3(0), origin) && glm::length(s0 - origin) > 1e-9) out = glm::normalize(s0 - origin);
    const glm::dvec2 centre_px = s0 + out * (0.9 * letter_height);
    const auto base = std::uint32_t(mesh.positions.size());
    for (const vec3& g : t.positions) {
      const glm::dvec2 w = to_world * (centre_px + letter_height * glm::dvec2(g.x, -g.y) - s0);
      mesh.positions.push_back(tip + e1 * w.x + e2 * w.y);
    }
    for (const uvec3& tri : t.triangles) mesh.triangles.push_back(tri + uvec3(base));
  };
  const vec3 colors[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const char* names[3] = {"x axis", "y axis", "z axis"};
  std::vector<Object> out;
  constexpr int kPieces = 64;  // per half; short pieces follow the perspective's change of width
  for (int axis = 0; axis < 3; ++axis) {
    vec3 u(0);
    u[axis] = 1;
    Mesh mesh;
    for (int half = 0; half < 2; ++half)
      for (int k = 0; k < kPieces; ++k) {
        if (half == 1 && k % 2 == 1) continue;  // the negative half is dashed
        const double sign = half == 0 ? 1.0 : -1.0;
        const vec3 a = u * (sign * length * k / kPieces), b = u * (sign * length * (k + 1) / kPieces);
        const vec3 mid = (a + b) * 0.5;
        const vec3 to_viewer = centre.finite ? centre.eye - mid : -centre.forward;
        vec3 s = glm::cross(u, to_viewer);
        if (!(glm::length(s) > 1e-12 * glm::length(to_viewer))) continue;  // seen end-on
        s = glm::normalize(s);
        double ha, hb;
        if (!half_width(a, s, ha) || !half_width(b, s, hb)) continue;
        const auto base = std::uint32_t(mesh.positions.size());
        mesh.positions.insert(mesh.positions.end(), {a - s * ha, a + s * ha, b + s * hb, b - s * hb});
        mesh.triangles.push_back({base, base + 1, base + 2});
        mesh.triangles.push_back({base, base + 2, base + 3});
      }
    add_label(mesh, axis, u * length);
    if (mesh.triangles.empty()) continue;
    Object o;
    o.mesh = std::make_shared<const Mesh>(std::move(mesh));
    o.material.color = glm::vec4(glm::vec3(colors[axis]), 1.0f);
    o.material.ambient = 1.0f;
    o.material.diffuse = 0.0f;
    o.material.specular = 0.0f;
    o.material.lighting = Lighting::flat;
    o.name = names[axis];
    o.two_sided = true;
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace r3d
