#include "r3d/render/view.h"

#include "r3d/core/error.h"
#include "r3d/core/names.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace r3d {
namespace {

constexpr std::array<Named<NamedView>, 7> kNamedViews{{{"iso", NamedView::iso},
                                                      {"front", NamedView::front},
                                                      {"back", NamedView::back},
                                                      {"left", NamedView::left},
                                                      {"right", NamedView::right},
                                                      {"top", NamedView::top},
                                                      {"bottom", NamedView::bottom}}};

// Rotation about a world axis by degrees, as OpenSCAD's glRotated.
mat4 rot(double deg, const vec3& axis) { return glm::rotate(mat4(1.0), radians(deg), axis); }

// Fits the eye distance so the bounding sphere of `b` fills the view.
void fit_distance(Camera& cam, const Bounds& b, double aspect) {
  const double r = std::max(b.radius(), 1e-6);
  vec3 dir = cam.eye - cam.center;
  dir = glm::length(dir) > 0 ? glm::normalize(dir) : vec3(0, 0, 1);
  const double half_v = radians(cam.fov) / 2;
  const double half_h = std::atan(std::tan(half_v) * aspect);
  const double d = r / std::sin(std::min(half_v, half_h));
  cam.eye = cam.center + dir * d;
  if (cam.projection == Projection::parallel) cam.view_height = 2 * r * std::max(1.0, 1.0 / aspect);
}

void fit_clip_planes(Camera& cam, const Bounds& b) {
  const vec3 fwd = glm::normalize(cam.center - cam.eye);
  double dmin = std::numeric_limits<double>::infinity(), dmax = -dmin;
  for (int i = 0; i < 8; ++i) {
    const vec3 corner((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                      (i & 4) ? b.max.z : b.min.z);
    const double d = glm::dot(corner - cam.eye, fwd);
    dmin = std::min(dmin, d);
    dmax = std::max(dmax, d);
  }
  if (b.empty()) { dmin = 0.1; dmax = 100; }
  const double margin = std::max(1e-6, (dmax - dmin) * 0.01);
  double near_plane = dmin - margin, far_plane = dmax + margin;
  if (cam.projection == Projection::perspective)
    near_plane = std::max(near_plane, far_plane * 1e-5);  // keep depth precision
  if (cam.near_plane <= 0) cam.near_plane = near_plane;
  if (cam.far_plane <= 0) cam.far_plane = far_plane;
  if (cam.far_plane <= cam.near_plane) cam.far_plane = cam.near_plane + 1;
}

// A vanishing-point camera: the parallel view window (centre and height) and clip planes fitted
// to the scene's vertices after the perspective transform (the transform maps planes to
// planes, so a triangle's image is the triangle of its vertices' images while they stay in
// front of the vanishing planes, w > 0); vertices beyond those planes are left out (what is
// beyond is clipped). An empty scene is fitted by its box's corners.
void fit_vanishing(Camera& cam, const Scene& scene, const Bounds& b, double aspect) {
  cam.projection = Projection::parallel;
  const mat4 v = vanishing_matrix(cam.vanishing);
  const mat4 view = view_matrix(cam);
  const double inf = std::numeric_limits<double>::infinity();
  vec3 lo(inf), hi(-inf);
  auto add = [&](const vec3& p) {
    const vec4 h = v * vec4(p, 1.0);
    if (!(h.w > 1e-9)) return;
    const vec3 q = vec3(view * vec4(vec3(h) / h.w, 1.0));
    lo = glm::min(lo, vec3(q.x, q.y, -q.z));
    hi = glm::max(hi, vec3(q.x, q.y, -q.z));
  };
  for (const auto& o : scene.objects)
    if (o.mesh)
      for (const auto& p : o.mesh->positions) add(p);
  if (lo.x > hi.x)
    for (int i = 0; i < 8; ++i)
      add(vec3((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z));
  if (lo.x > hi.x) {  // the whole box is beyond a vanishing plane: nothing to see
    lo = vec3(-1, -1, 0.1);
    hi = vec3(1, 1, 1);
  }
  const vec3 mid = (lo + hi) * 0.5, half = (hi - lo) * 0.5;
  cam.shift_x = mid.x;
  cam.shift_y = mid.y;
  cam.view_height = 2.12 * std::max({half.y, half.x / aspect, 1e-9});  // 6 % margin
  const double margin = std::max(1e-6, (hi.z - lo.z) * 0.01);
  if (cam.near_plane == 0) cam.near_plane = lo.z - margin;
  if (cam.far_plane == 0) cam.far_plane = hi.z + margin;
  if (cam.far_plane <= cam.near_plane) cam.far_plane = cam.near_plane + 1;
}

}  // namespace

ViewDirection named_view_direction(NamedView view) {
  const double s = 1 / std::sqrt(3.0);
  switch (view) {
    case NamedView::iso: return {{s, -s, s}, {0, 0, 1}};
    case NamedView::front: return {{0, -1, 0}, {0, 0, 1}};
    case NamedView::back: return {{0, 1, 0}, {0, 0, 1}};
    case NamedView::left: return {{-1, 0, 0}, {0, 0, 1}};
    case NamedView::right: return {{1, 0, 0}, {0, 0, 1}};
    case NamedView::top: return {{0, 0, 1}, {0, 1, 0}};
    case NamedView::bottom: return {{0, 0, -1}, {0, -1, 0}};
  }
  return {{0, -1, 0}, {0, 0, 1}};  // not reached: every view is listed
}

NamedView parse_named_view(std::string_view name, std::string_view what) {
  if (const auto v = find_named(kNamedViews, name)) return *v;
  throw UsageError(std::string(what) + ": unknown view '" + std::string(name) + "' (expected " +
                   named_list(kNamedViews) + ")");
}

std::optional<Camera> camera_from_values(const std::vector<double>& v) {
  for (double x : v) if (!std::isfinite(x)) return std::nullopt;
  Camera cam;
  if (v.size() == 6 || v.size() == 9) {
    cam.eye = {v[0], v[1], v[2]};
    cam.center = {v[3], v[4], v[5]};
    if (v.size() == 9) cam.up = {v[6], v[7], v[8]};
    if (glm::length(cam.eye - cam.center) == 0 || glm::length(cam.up) == 0) return std::nullopt;
    return cam;
  }
  if (v.size() == 7) {
    // OpenSCAD: view = lookAt((0,-dist,0), 0, z) * Rx(90-rx) * Ry(-ry) * Rz(-rz) * T(-t);
    // so the eye and up in world space are the inverse rotation applied to (0,-dist,0), z.
    if (!(v[6] > 0)) return std::nullopt;
    const mat4 inv = rot(v[5], {0, 0, 1}) * rot(v[4], {0, 1, 0}) * rot(v[3] - 90, {1, 0, 0});
    cam.center = {v[0], v[1], v[2]};
    cam.eye = cam.center + vec3(inv * vec4(0, -v[6], 0, 0));
    cam.up = vec3(inv * vec4(0, 0, 1, 0));
    return cam;
  }
  return std::nullopt;
}

Camera resolve_camera(const Scene& scene, const ViewOptions& options, double aspect) {
  return resolve_camera(scene, scene.bounds(), options, aspect);
}

Camera resolve_camera(const Scene& scene, const Bounds& bounds, const ViewOptions& options, double aspect) {
  const Bounds fit = bounds.empty() ? Bounds{vec3(-1), vec3(1)} : bounds;
  bool viewall = options.viewall, autocenter = options.autocenter;
  Camera cam;
  if (options.camera) cam = *options.camera;
  else if (scene.camera) cam = *scene.camera;
  else {
    // OpenSCAD's default orientation ($vpr = [55, 0, 25]), fitted to the scene.
    cam = *camera_from_values({0, 0, 0, 55, 0, 25, 1});
    viewall = autocenter = true;
  }
  if (options.projection) cam.projection = *options.projection;
  if (options.fov) cam.fov = *options.fov;
  if (options.named_view) {
    const ViewDirection dir = named_view_direction(*options.named_view);
    cam.eye = cam.center + dir.to_eye * std::max(cam.distance(), 1e-6);
    cam.up = dir.up;
    viewall = autocenter = true;
  }
  if (autocenter) {
    const vec3 shift = fit.center() - cam.center;
    cam.center += shift;
    cam.eye += shift;
  }
  if (cam.has_vanishing()) {
    fit_vanishing(cam, scene, fit, aspect);
    return cam;
  }
  if (viewall) fit_distance(cam, fit, aspect);
  Bounds depth = fit;
  depth.add(options.also_in_depth);
  fit_clip_planes(cam, depth);
  return cam;
}

std::vector<Light> resolve_lights(const Scene& scene, const Camera& camera) {
  if (!scene.lights.empty()) return scene.lights;
  // Over the viewer's left shoulder: up, to the left, and behind the viewer.
  const vec3 back = glm::normalize(camera.eye - camera.center);
  const mat4 view = view_matrix(camera);
  const vec3 right(view[0][0], view[1][0], view[2][0]);
  const vec3 up(view[0][1], view[1][1], view[2][1]);
  Light light;
  light.direction = glm::normalize(-right + up + back);
  // A viewing light, as OpenSCAD's: no shadows unless asked for (RenderOptions::shadows).
  light.shadows = false;
  return {light};
}

AreaLightAxes area_light_axes(const Light& light, const vec3& target) {
  AreaLightAxes a;
  if (light.kind != Light::Kind::point || !(light.size > 0)) return a;
  vec3 d = target - light.position;
  d = glm::length(d) > 0 ? glm::normalize(d) : vec3(0, 0, -1);
  // Any side square to d will do; this one keeps axis1 horizontal unless d is vertical.
  const vec3 helper = std::abs(d.z) > 0.99 ? vec3(0, 1, 0) : vec3(0, 0, 1);
  const vec3 u = glm::normalize(glm::cross(d, helper));
  a.axis1 = u * light.size;
  a.axis2 = glm::normalize(glm::cross(d, u)) * light.size;
  return a;
}

}  // namespace r3d
