// Vector and matrix types. Geometry is double precision (world units); the rasterizer's
// per-pixel work is single precision.
#pragma once

#include <glm/glm.hpp>

#include <limits>

namespace r3d {

using vec2 = glm::dvec2;
using vec3 = glm::dvec3;
using vec4 = glm::dvec4;
using mat3 = glm::dmat3;
using mat4 = glm::dmat4;
using fvec3 = glm::vec3;
using fvec4 = glm::vec4;
using uvec3 = glm::u32vec3;

constexpr double kPi = 3.14159265358979323846;
inline double radians(double deg) { return deg * (kPi / 180.0); }
inline double degrees(double rad) { return rad * (180.0 / kPi); }

// An axis-aligned box in world units; empty when min > max.
struct Bounds {
  vec3 min{std::numeric_limits<double>::infinity()};
  vec3 max{-std::numeric_limits<double>::infinity()};

  bool empty() const { return min.x > max.x; }
  void add(const vec3& p) { min = glm::min(min, p); max = glm::max(max, p); }
  void add(const Bounds& b) { if (!b.empty()) { add(b.min); add(b.max); } }
  vec3 center() const { return (min + max) * 0.5; }
  vec3 size() const { return max - min; }
  double radius() const { return glm::length(max - min) * 0.5; }
};

}  // namespace r3d
