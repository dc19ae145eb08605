// Where the scene is seen from. World units, Z up.
#pragma once

#include "r3d/math/types.h"

#include <string_view>

namespace r3d {

enum class Projection { perspective, parallel };

// "perspective" or "parallel" (also "p", "o", "ortho", "orthogonal"), for every edge that
// takes a projection by name (CLI, language, Python, editor); throws UsageError
// "what: expected 'perspective' or 'parallel', got 'name'" otherwise.
Projection parse_projection(std::string_view name, std::string_view what);
const char* projection_name(Projection projection);

struct Camera {
  vec3 eye{1, -1, 1};
  vec3 center{0, 0, 0};
  vec3 up{0, 0, 1};
  double fov = 45.0;  // vertical field of view, degrees (perspective)
  Projection projection = Projection::perspective;
  // Parallel projection: visible height in world units; 0 = the height a perspective camera
  // with `fov` sees at the centre's distance.
  double view_height = 0.0;
  // Clip planes' distances from the eye; 0 = fitted to the scene's bounds.
  double near_plane = 0.0, far_plane = 0.0;
  // Off-axis (asymmetric) frustum: the view window's centre moved right/up by this much, per
  // unit of distance from the eye (perspective) or in world units (parallel). Stereo eyes use it.
  double shift_x = 0.0, shift_y = 0.0;
  // The classic 1/2/3-point perspective (camera(vanishing=[d1, d2, d3])): d_i is where the
  // centre of projection of the perspective transform sits on world axis i (0 = no vanishing
  // point for that axis). The transform's homogeneous row is (-1/d1, -1/d2, -1/d3, 1), so lines
  // parallel to axis i meet at the point -d_i on that axis; the transformed scene is then seen
  // by a parallel view from `eye` towards `center`, fitted to it (fov and projection unused).
  vec3 vanishing{0.0};

  bool has_vanishing() const { return vanishing != vec3(0.0); }

  double distance() const { return glm::length(center - eye); }
  // Visible height at the centre, world units.
  double height_at_center() const;
};

// World -> view (right-handed, looking down -z).
mat4 view_matrix(const Camera& camera);
// View -> clip (depth 0 at near, 1 at far) for an aspect ratio width/height.
mat4 projection_matrix(const Camera& camera, double aspect, double near_plane, double far_plane);

// The vanishing-point transform, world -> world (homogeneous): the identity with the bottom row
// (-1/d1, -1/d2, -1/d3, 1), terms with d_i = 0 left out. Identity without vanishing points.
mat4 vanishing_matrix(const vec3& d);

// World -> clip: projection * view * vanishing transform, with the camera's own clip planes.
mat4 camera_matrix(const Camera& camera, double aspect);

// Where a camera sees from, in world space: the centre of projection of camera_matrix (for a
// vanishing-point camera, the point its perspective converges to), or, when that is at
// infinity (parallel views), nothing; `forward` is then the unit viewing direction.
struct CameraCentre {
  bool finite = true;
  vec3 eye{0};
  vec3 forward{0, 0, -1};
};
CameraCentre camera_centre(const Camera& camera, double aspect);

}  // namespace r3d
