// Exact hidden-line removal for one parallel view, in vector form: the scene's feature and
// silhouette edges, projected, split where visibility can change, each piece marked visible
// or hidden. No sampling: every piece's visibility is decided at its midpoint against the
// occluding triangles' projections and depth planes.
#pragma once

#include "r3d/scene/scene.h"

#include <vector>

namespace r3d {

// An orthonormal view frame in world space: drawings map a world point p to the view-plane
// point (dot(p, right), dot(p, up)); to_eye points from the scene towards the viewer.
struct ViewFrame {
  vec3 right{1, 0, 0}, up{0, 0, 1}, to_eye{0, -1, 0};

  // The frame of a parallel view looking along -to_eye, with `up` projected into the view
  // plane (to_eye and up must not be parallel).
  static ViewFrame looking_from(const vec3& to_eye, const vec3& up);
  vec2 project(const vec3& p) const { return {glm::dot(p, right), glm::dot(p, up)}; }
};

// A straight piece of a drawn edge, in view-plane coordinates (world units).
struct ViewLine {
  vec2 a, b;
  bool hidden = false;
};

struct HiddenLineOptions {
  // An edge between two faces meeting at more than this angle is drawn (a crease); smaller
  // angles are facets of a curved surface, drawn only where they form the silhouette.
  double crease_degrees = 40.0;
  bool hidden = true;  // also return the hidden pieces (else only the visible ones)
};

// The drawing of `scene` seen along -frame.to_eye: feature edges (boundaries, creases, edges
// of more than two faces) and silhouette edges (between a face turned towards the viewer and
// one turned away or edge-on). Collinear overlapping pieces are merged, and a hidden piece
// under a visible one is dropped, so each line on the paper appears once. Deterministic.
std::vector<ViewLine> hidden_lines(const Scene& scene, const ViewFrame& frame, const HiddenLineOptions& options = {});

// Merges collinear pieces (within `tolerance` world units) into maximal lines; where a
// visible and a hidden piece overlap, the visible one wins.
std::vector<ViewLine> merge_collinear(const std::vector<ViewLine>& lines, double tolerance);

}  // namespace r3d
