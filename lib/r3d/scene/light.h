// Lights. Colours are linear RGB.
#pragma once

#include "r3d/math/types.h"

namespace r3d {

struct Light {
  enum class Kind { directional, point };
  Kind kind = Kind::directional;
  vec3 direction{0, 0, 1};  // directional: towards the light, world space (need not be unit)
  vec3 position{0, 0, 0};   // point: world units
  vec3 color{1, 1, 1};
  double intensity = 1.0;
  bool shadows = true;
  // An area light (point lights, ray tracing): a square of this side, facing the scene's
  // centre, sampled at samples x samples points spread over it, edges included (soft shadows).
  // The rasterizer draws it as a point light.
  double size = 0.0;
  int samples = 1;
};

}  // namespace r3d
