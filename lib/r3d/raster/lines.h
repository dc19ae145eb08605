// Line segments for wireframe drawings: clipped in clip space, drawn as capsules of a given
// half width in sample units (no depth test: a wireframe shows hidden edges too).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace r3d {

// Sample coordinates (x right, y down), like ScreenTriangle.
struct ScreenSegment {
  float x0, y0, x1, y1;
  std::uint16_t tag;  // written into the mask
};

// Clips the clip-space segment (a, b) against the near and far planes and projects it.
// Returns false when nothing of it is in front of the eye.
bool setup_segment(glm::vec4 a, glm::vec4 b, int width, int height, std::uint16_t tag, ScreenSegment& out);

// Sets mask[(row - y0) * width + col] = seg.tag for every sample of rows [y0, y1) whose centre
// is within half_width of the segment.
void rasterize_segment(const ScreenSegment& seg, float half_width, std::uint16_t* mask, int width,
                       int y0, int y1) noexcept;

}  // namespace r3d
