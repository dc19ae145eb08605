#include "r3d/raster/clip.h"

namespace r3d {
namespace {

// Signed distance-like value of p to plane k; >= 0 is inside.
float plane_value(const glm::vec4& p, int k, float guard) {
  switch (k) {
    case 0: return p.z;                 // near: z >= 0
    case 1: return p.w - p.z;           // far: z <= w
    case 2: return guard * p.w + p.x;   // left
    case 3: return guard * p.w - p.x;   // right
    case 4: return guard * p.w + p.y;   // bottom
    default: return guard * p.w - p.y;  // top
  }
}

}  // namespace

unsigned outcode(const glm::vec4& p, float guard) {
  unsigned code = 0;
  for (int k = 0; k < 6; ++k)
    if (plane_value(p, k, guard) < 0) code |= 1u << k;
  return code;
}

int clip_triangle(const glm::vec4& a, const glm::vec4& b, const glm::vec4& c, unsigned planes,
                  float guard, glm::vec4 out[kMaxClipVertices]) {
  // Sutherland-Hodgman, one plane at a time, ping-ponging between two buffers.
  glm::vec4 buf[2][kMaxClipVertices];
  int n = 3;
  buf[0][0] = a; buf[0][1] = b; buf[0][2] = c;
  int src = 0;
  for (int k = 0; k < 6; ++k) {
    if (!(planes & (1u << k))) continue;
    const glm::vec4* in = buf[src];
    glm::vec4* dst = buf[1 - src];
    int m = 0;
    for (int i = 0; i < n; ++i) {
      const glm::vec4& p = in[i];
      const glm::vec4& q = in[(i + 1) % n];
      const float dp = plane_value(p, k, guard), dq = plane_value(q, k, guard);
      if (dp >= 0) dst[m++] = p;
      // The crossing point is computed from the inside vertex towards the outside one, so a
      // shared edge of two triangles is cut at exactly the same point (no cracks).
      if ((dp >= 0) != (dq >= 0)) {
        if (dp >= 0) dst[m++] = p + (q - p) * (dp / (dp - dq));
        else dst[m++] = q + (p - q) * (dq / (dq - dp));
      }
    }
    n = m;
    src = 1 - src;
    if (n < 3) return 0;
  }
  for (int i = 0; i < n; ++i) out[i] = buf[src][i];
  return n;
}

}  // namespace r3d
