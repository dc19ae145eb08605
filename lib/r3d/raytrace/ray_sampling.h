// Deterministic sample patterns of the ray tracer: every pattern is a fixed function of the
// sample's image position, never of a shared random state, so threads cannot change it.
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace r3d::detail {

// A well-mixed 32-bit hash of two integers (an integer finaliser in the style of MurmurHash3).
inline std::uint32_t hash2(std::uint32_t a, std::uint32_t b) {
  std::uint32_t h = a * 0x9E3779B9u ^ (b + 0x7F4A7C15u + (a << 6) + (a >> 2));
  h ^= h >> 16;
  h *= 0x85EBCA6Bu;
  h ^= h >> 13;
  h *= 0xC2B2AE35u;
  h ^= h >> 16;
  return h;
}

inline float unit_float(std::uint32_t bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

// Van der Corput's radical inverse in base 2: the second coordinate of Hammersley's points.
inline float radical_inverse2(std::uint32_t i) {
  i = (i << 16) | (i >> 16);
  i = ((i & 0x00FF00FFu) << 8) | ((i & 0xFF00FF00u) >> 8);
  i = ((i & 0x0F0F0F0Fu) << 4) | ((i & 0xF0F0F0F0u) >> 4);
  i = ((i & 0x33333333u) << 2) | ((i & 0xCCCCCCCCu) >> 2);
  i = ((i & 0x55555555u) << 1) | ((i & 0xAAAAAAAAu) >> 1);
  return float(i >> 8) * (1.0f / 16777216.0f);
}

// Direction k of `count` over the hemisphere about unit n, cosine-weighted: Hammersley's
// points shifted (modulo 1) by `shift`, one shift per sample, so neighbouring samples use
// differently placed directions and the noise has no visible pattern.
inline glm::vec3 hemisphere_direction(const glm::vec3& n, int k, int count, const glm::vec2& shift) {
  float u = (float(k) + 0.5f) / float(count) + shift.x;
  float v = radical_inverse2(std::uint32_t(k)) + shift.y;
  u -= std::floor(u);
  v -= std::floor(v);
  const float r = std::sqrt(u), phi = 6.28318530718f * v;
  const float x = r * std::cos(phi), y = r * std::sin(phi), z = std::sqrt(std::max(0.0f, 1.0f - u));
  // An orthonormal frame about n (Duff et al.'s branchless construction).
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z), b = n.x * n.y * a;
  const glm::vec3 t(1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x);
  const glm::vec3 bt(b, sign + n.y * n.y * a, -n.y);
  return x * t + y * bt + z * n;
}

}  // namespace r3d::detail
