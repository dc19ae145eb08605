// Image comparison for reference tests: the metrics of OpenImageIO's ImageBufAlgo::compare
// (mean, RMS, largest difference) on the 8-bit sRGB values a file would hold, with silhouette
// and coverage masks.
#pragma once

#include "r3d/image/image.h"

#include <cstddef>
#include <string>

namespace r3d {

struct CompareOptions {
  float threshold = 2.0f / 255.0f;  // a pixel fails when a channel differs by more (sRGB)
  double allowed_fraction = 0.0;    // of compared pixels that may fail
  double allowed_coverage = 0.0;    // of all pixels whose coverage may differ
  int edge_band = 0;                // pixels within this distance of an edge are not compared
  const Image* ids = nullptr;       // object ids (1 channel); their changes are edges
};

struct CompareResult {
  std::size_t pixels = 0;             // width * height
  std::size_t compared = 0;           // covered in both, outside the edge band
  std::size_t failed = 0;             // compared pixels over the threshold
  std::size_t coverage_mismatch = 0;  // covered in one image only, outside the edge band
  std::size_t masked = 0;             // pixels in the edge band
  // Over the compared pixels, in sRGB units of 0..1 (OpenImageIO's metrics).
  double mean_error = 0, rms_error = 0, max_error = 0, psnr = 0;
  int max_x = -1, max_y = -1;
  bool pass = false;
  Image diff;  // RGB visualisation: error x 10, masked pixels blue, coverage mismatch magenta

  std::string summary() const;
  std::string json() const;
};

// a and b: linear premultiplied RGBA (or RGB) of the same size.
CompareResult compare_images(const Image& a, const Image& b, const CompareOptions& options);

}  // namespace r3d
