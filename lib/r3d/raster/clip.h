// Clipping in homogeneous clip space (before the perspective divide).
// Clip space is glm's right-handed zero-to-one convention: visible points satisfy
// -w <= x <= w, -w <= y <= w, 0 <= z <= w.
#pragma once

#include <glm/glm.hpp>

namespace r3d {

// A triangle clipped by 6 planes has at most 9 vertices.
constexpr int kMaxClipVertices = 9;

// Bit per plane a clip-space point is outside of: near, far, and the four sides widened by
// `guard` (a guard band: triangles poking a little out of the screen are not clipped, the
// rasterizer's own bounds take care of them; only huge ones are, to keep fixed point in range).
unsigned outcode(const glm::vec4& p, float guard);

// Clips triangle (a, b, c) against the planes whose bits are in `planes` (see outcode).
// Writes the resulting convex polygon to out and returns its vertex count (0 when nothing is
// left).
int clip_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, unsigned planes,
                  float guard, glm::vec4 out[kMaxClipVertices]);

}  // namespace r3d
