// Scenes and cameras for the renderer tests.
#pragma once

#include "r3d/render/renderer.h"
#include "test_util.h"

#include <cmath>

namespace r3d::test {


// Looking down -z from (0, 0, distance) at the origin, +y up on screen.
inline Camera camera_down_z(double distance, Projection projection, double fov_or_height) {
  Camera cam;
  cam.eye = {0, 0, distance};
  cam.center = {0, 0, 0};
  cam.up = {0, 1, 0};
  cam.projection = projection;
  if (projection == Projection::parallel) cam.view_height = fov_or_height;
  else cam.fov = fov_or_height;
  return cam;
}

inline Material lambert_white() {
  Material m;
  m.color = {1, 1, 1, 1};
  m.ambient = 0;
  m.diffuse = 1;
  m.specular = 0;
  return m;
}

inline Light directional_light(const vec3& towards_light) {
  Light l;
  l.direction = towards_light;
  return l;
}

// The direction at `degrees` from +z, tilted towards +x.
inline vec3 tilted_from_z(double degrees) {
  return {std::sin(radians(degrees)), 0, std::cos(radians(degrees))};
}

inline RenderOptions options_for(const Camera& camera, int width, int height) {
  RenderOptions o;
  o.width = width;
  o.height = height;
  o.threads = 1;
  o.view.camera = camera;
  return o;
}

// Number of pixels with alpha > 0.
inline int covered_pixels(const Image& color) {
  int n = 0;
  for (int y = 0; y < color.height(); ++y)
    for (int x = 0; x < color.width(); ++x) n += color.at(x, y, 3) > 0.0f;
  return n;
}

}  // namespace r3d::test
