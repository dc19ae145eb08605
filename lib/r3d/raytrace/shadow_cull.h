// Shadow rays that provably meet nothing, found without tracing them: the convex hull of the
// rays (one segment, or an area light's rays from a point to its square) is shown apart from
// every object's bounding box by a separating axis. A ray culled so is one Embree would find
// open, so culling changes no result, only the time: a floor point's 81 rays to an area light
// cost one test where no object stands between.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <vector>

namespace r3d::detail {

struct CullBox {
  glm::dvec3 centre{0}, half{0};  // of an object's float positions (what Embree intersects)
};

// Points of a convex hull, each widened by its own radius (the slack of the rays' ends).
struct HullPoint {
  glm::dvec3 p;
  double radius;
};

// Whether the hull of `points` and the box lie on either side of a plane normal to `axis`.
inline bool apart_along(const HullPoint* points, int count, const CullBox& box, const glm::dvec3& axis) {
  const double len = glm::length(axis);
  if (!(len > 0)) return false;
  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < count; ++i) {
    const double c = glm::dot(points[i].p, axis), r = points[i].radius * len;
    lo = c - r < lo ? c - r : lo;  // not std::fmin: a libm call here
    hi = c + r > hi ? c + r : hi;
  }
  const double c = glm::dot(box.centre, axis);
  const double e = box.half.x * std::abs(axis.x) + box.half.y * std::abs(axis.y) + box.half.z * std::abs(axis.z);
  return hi < c - e || lo > c + e;
}

// True when, for every box, one of `axes` (or x, y, z) separates it from the hull.
inline bool hull_apart(const HullPoint* points, int count, const glm::dvec3* axes, int naxes,
                       const std::vector<CullBox>& boxes) {
  static const glm::dvec3 unit[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const CullBox& b : boxes) {
    bool apart = false;
    for (int a = 0; a < 3 && !apart; ++a) apart = apart_along(points, count, b, unit[a]);
    for (int a = 0; a < naxes && !apart; ++a) apart = apart_along(points, count, b, axes[a]);
    if (!apart) return false;
  }
  return true;
}

}  // namespace r3d::detail
