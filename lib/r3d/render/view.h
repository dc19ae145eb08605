// Choosing the camera and lights a render uses: the scene's own, overridden by options.
#pragma once

#include "r3d/scene/scene.h"

#include <optional>
#include <string_view>
#include <vector>

namespace r3d {

// The standard views: looking at the scene from a side, or from its (+x, -y, +z) octant.
enum class NamedView { iso, front, back, left, right, top, bottom };

// How the caller wants the view set up; unset fields keep what the scene says (SPEC §3).
struct ViewOptions {
  std::optional<Camera> camera;            // replaces the scene's camera
  std::optional<NamedView> named_view;
  bool viewall = false;                    // fit the distance to the scene's bounds
  bool autocenter = false;                 // look at the centre of the scene's bounds
  std::optional<Projection> projection;
  std::optional<double> fov;               // vertical, degrees
  Bounds also_in_depth;                    // kept inside the fitted clip planes too (the axes)
};

// The unit direction from the look-at point towards the eye for a named view, and its up vector.
struct ViewDirection { vec3 to_eye; vec3 up; };
ViewDirection named_view_direction(NamedView view);
// "iso", "front", "back", "left", "right", "top", "bottom" (the CLI's --view, Python's view=,
// the editor's "view"); throws UsageError "what: unknown view 'name' (expected ...)" otherwise.
NamedView parse_named_view(std::string_view name, std::string_view what);

// OpenSCAD's --camera forms: 6 values eye,center or 7 values tx,ty,tz,rx,ry,rz,dist (gimbal:
// look at t, rotations in degrees as OpenSCAD's $vpr, distance dist); render3d also takes
// 9 values eye,center,up for models stored Y-up.
std::optional<Camera> camera_from_values(const std::vector<double>& values);

// The camera a render of `scene` uses, with near/far planes fitted to the scene's bounds.
Camera resolve_camera(const Scene& scene, const ViewOptions& options, double aspect);
// The same with the scene's bounds already known (scene.bounds()).
Camera resolve_camera(const Scene& scene, const Bounds& bounds, const ViewOptions& options, double aspect);

// The lights a render uses: the scene's, or the default light (SPEC §1: a white directional
// light over the viewer's left shoulder, casting no shadows) when it has none.
std::vector<Light> resolve_lights(const Scene& scene, const Camera& camera);

// An area light's square (a point light with size > 0): its two sides, world units, square to
// the direction from the light to `target` (the scene's centre); zero for other lights. The
// ray tracer samples it and the POV-Ray exporter writes it as area_light with these axes.
struct AreaLightAxes {
  vec3 axis1{0}, axis2{0};
};
AreaLightAxes area_light_axes(const Light& light, const vec3& target);

}  // namespace r3d
