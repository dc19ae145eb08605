#include "r3d/scene/camera.h"

#include "r3d/core/error.h"
#include "r3d/core/names.h"

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <string>

namespace r3d {
namespace {
constexpr std::array<Named<Projection>, 6> kProjections{{{"perspective", Projection::perspective},
                                                          {"parallel", Projection::parallel},
                                                          {"p", Projection::perspective, true},
                                                          {"o", Projection::parallel, true},
                                                          {"ortho", Projection::parallel, true},
                                                          {"orthogonal", Projection::parallel, true}}};

}  // namespace

Projection parse_projection(std::string_view name, std::string_view what) {
  if (const auto p = find_named(kProjections, name)) return *p;
  throw UsageError(std::string(what) + ": expected " + named_list(kProjections) + ", got '" +
                   std::string(name) + "'");
}

const char* projection_name(Projection projection) { return name_of(kProjections, projection); }


double Camera::height_at_center() const {
  if (projection == Projection::parallel && view_height > 0) return view_height;
  return 2.0 * distance() * std::tan(radians(fov) / 2);
}

mat4 view_matrix(const Camera& camera) {
  vec3 up = camera.up;
  const vec3 dir = glm::normalize(camera.center - camera.eye);
  // An up vector parallel to the view direction has no meaning; pick the nearest usable one.
  if (glm::length(glm::cross(dir, up)) < 1e-9 * glm::length(up))
    up = std::abs(dir.z) < 0.9 ? vec3(0, 0, 1) : vec3(0, 1, 0);
  return glm::lookAtRH(camera.eye, camera.center, up);
}

mat4 projection_matrix(const Camera& camera, double aspect, double near_plane, double far_plane) {
  if (camera.projection == Projection::parallel) {
    const double h = camera.height_at_center() / 2, w = h * aspect;
    const double sx = camera.shift_x, sy = camera.shift_y;
    return glm::orthoRH_ZO(-w + sx, w + sx, -h + sy, h + sy, near_plane, far_plane);
  }
  if (camera.shift_x != 0 || camera.shift_y != 0) {
    const double t = std::tan(radians(camera.fov) / 2), r = t * aspect;
    const double sx = camera.shift_x, sy = camera.shift_y;
    return glm::frustumRH_ZO(near_plane * (-r + sx), near_plane * (r + sx), near_plane * (-t + sy),
                             near_plane * (t + sy), near_plane, far_plane);
  }
  return glm::perspectiveRH_ZO(radians(camera.fov), aspect, near_plane, far_plane);
}

mat4 vanishing_matrix(const vec3& d) {
  mat4 m(1.0);
  for (int i = 0; i < 3; ++i)
    if (d[i] != 0) m[i][3] = -1.0 / d[i];  // glm is column-major: m[column][row]
  return m;
}

mat4 camera_matrix(const Camera& camera, double aspect) {
  const mat4 vp = projection_matrix(camera, aspect, camera.near_plane, camera.far_plane) * view_matrix(camera);
  return camera.has_vanishing() ? vp * vanishing_matrix(camera.vanishing) : vp;
}

CameraCentre camera_centre(const Camera& camera, double aspect) {
  CameraCentre c;
  if (!camera.has_vanishing()) {
    c.eye = camera.eye;
    c.forward = glm::normalize(camera.center - camera.eye);
    c.finite = camera.projection == Projection::perspective;
    return c;
  }
  // The centre of projection is the null vector of the rows giving x, y and w: the 4D cross
  // product of those three rows (cofactors of the 3 x 4 matrix).
  const mat4 m = camera_matrix(camera, aspect);
  const vec4 r0(m[0][0], m[1][0], m[2][0], m[3][0]), r1(m[0][1], m[1][1], m[2][1], m[3][1]),
      r3(m[0][3], m[1][3], m[2][3], m[3][3]);
  vec4 n;
  for (int k = 0; k < 4; ++k) {
    double minor[3][3];
    for (int row = 0; row < 3; ++row) {
      const vec4& r = row == 0 ? r0 : row == 1 ? r1 : r3;
      for (int col = 0, j = 0; j < 4; ++j)
        if (j != k) minor[row][col++] = r[j];
    }
    const double det = minor[0][0] * (minor[1][1] * minor[2][2] - minor[1][2] * minor[2][1]) -
                       minor[0][1] * (minor[1][0] * minor[2][2] - minor[1][2] * minor[2][0]) +
                       minor[0][2] * (minor[1][0] * minor[2][1] - minor[1][1] * minor[2][0]);
    n[k] = (k % 2 ? -1.0 : 1.0) * det;
  }
  const double scale = glm::length(vec3(n));
  if (std::abs(n.w) > 1e-12 * scale) {
    c.eye = vec3(n) / n.w;
    c.forward = glm::normalize(camera.center - camera.eye);
    return c;
  }
  // At infinity: the direction along which depth (clip z) grows.
  c.finite = false;
  vec3 d = vec3(n) / scale;
  const vec4 z_row(m[0][2], m[1][2], m[2][2], m[3][2]);
  if (glm::dot(vec4(d, 0.0), z_row) < 0) d = -d;
  c.forward = d;
  return c;
}

}  // namespace r3d
