#include "r3d/image/compare.h"

#include "r3d/core/error.h"
#include "r3d/image/color.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace r3d {
namespace {

// The straight-alpha sRGB values an 8-bit file holds, as floats 0..1.
std::vector<float> encoded_rgb(const Image& im, std::vector<bool>& covered) {
  const std::size_t n = std::size_t(im.width()) * im.height();
  std::vector<float> out(n * 3);
  covered.assign(n, true);
  for (std::size_t i = 0; i < n; ++i) {
    const float* p = im.data() + i * im.channels();
    const float a = im.channels() == 4 ? p[3] : 1.0f;
    covered[i] = a >= 0.5f;
    for (int c = 0; c < 3; ++c) {
      const float v = im.channels() >= 3 ? p[c] : p[0];
      out[i * 3 + c] = linear_to_srgb8(a > 0 ? v / a : 0.0f) / 255.0f;
    }
  }
  return out;
}

}  // namespace

std::string CompareResult::summary() const {
  return fmt::format(
      "{}: compared {} of {} pixels ({} in the edge band), {} over threshold, {} coverage "
      "mismatches; mean {:.3f}/255, rms {:.3f}/255, max {:.1f}/255 at ({}, {}), PSNR {:.2f} dB",
      pass ? "PASS" : "FAIL", compared, pixels, masked, failed, coverage_mismatch, mean_error * 255,
      rms_error * 255, max_error * 255, max_x, max_y, psnr);
}

std::string CompareResult::json() const {
  return fmt::format(
      "{{\"pass\": {}, \"pixels\": {}, \"compared\": {}, \"masked\": {}, \"failed\": {}, "
      "\"coverage_mismatch\": {}, \"mean_error\": {:.6g}, \"rms_error\": {:.6g}, \"max_error\": "
      "{:.6g}, \"max_x\": {}, \"max_y\": {}, \"psnr\": {:.6g}}}",
      pass ? "true" : "false", pixels, compared, masked, failed, coverage_mismatch, mean_error,
      rms_error, max_error, max_x, max_y, std::isfinite(psnr) ? psnr : 999.0);
}

CompareResult compare_images(const Image& a, const Image& b, const CompareOptions& opt) {
  if (a.width() != b.width() || a.height() != b.height())
    throw UsageError(fmt::format("images differ in size: {}x{} and {}x{}", a.width(), a.height(),
                                 b.width(), b.height()));
  const int w = a.width(), h = a.height();
  if (opt.ids && (opt.ids->width() != w || opt.ids->height() != h))
    throw UsageError("the id image differs in size from the images");
  std::vector<bool> cov_a, cov_b;
  std::vector<float> ea = encoded_rgb(a, cov_a), eb = encoded_rgb(b, cov_b);

  // Edge pixels: where the id or either coverage changes between neighbours, grown by the band.
  const std::size_t n = std::size_t(w) * h;
  std::vector<bool> edge(n, false);
  auto id = [&](int x, int y) { return opt.ids ? opt.ids->at(x, y, 0) : 0.0f; };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const std::size_t i = std::size_t(y) * w + x;
      for (auto [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}}) {
        const int nx = x + dx, ny = y + dy;
        if (nx >= w || ny >= h) continue;
        const std::size_t j = std::size_t(ny) * w + nx;
        if (id(x, y) != id(nx, ny) || cov_a[i] != cov_a[j] || cov_b[i] != cov_b[j]) edge[i] = edge[j] = true;
      }
    }
  std::vector<bool> masked(n, false);
  if (opt.edge_band > 0) {
    const int r = opt.edge_band;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!edge[std::size_t(y) * w + x]) continue;
        for (int yy = std::max(0, y - r); yy <= std::min(h - 1, y + r); ++yy)
          for (int xx = std::max(0, x - r); xx <= std::min(w - 1, x + r); ++xx)
            masked[std::size_t(yy) * w + xx] = true;
      }
  }

  CompareResult res;
  res.pixels = n;
  res.diff = Image(w, h, 3);
  // Mean, RMS and largest difference over the channel values of the compared pixels, the
  // largest where it first occurs: the metrics of OpenImageIO's ImageBufAlgo::compare.
  double sum = 0, sum_squares = 0;
  for (std::size_t i = 0; i < n; ++i) {
    float* d = res.diff.data() + i * 3;
    if (masked[i]) {
      ++res.masked;
      d[2] = 1.0f;
    } else if (cov_a[i] != cov_b[i]) {
      ++res.coverage_mismatch;
      d[0] = d[2] = 1.0f;
    } else if (cov_a[i]) {
      ++res.compared;
      float worst = 0;
      for (int c = 0; c < 3; ++c) {
        const double error = std::abs(double(ea[i * 3 + c]) - double(eb[i * 3 + c]));
        const float e = float(error);  // exactly the float difference
        worst = std::max(worst, e);
        d[c] = std::min(1.0f, e * 10.0f);
        sum += error;
        sum_squares += error * error;
        if (error > res.max_error) {
          res.max_error = error;
          res.max_x = int(i % std::size_t(w));
          res.max_y = int(i / std::size_t(w));
        }
      }
      // Compare to the nearest code: both values are exact multiples of 1/255.
      if (worst * 255.0f > opt.threshold * 255.0f + 0.01f) ++res.failed;
    }
  }
  const double values = 3.0 * double(res.compared);
  res.mean_error = res.compared ? sum / values : 0.0;
  res.rms_error = res.compared ? std::sqrt(sum_squares / values) : 0.0;
  res.psnr = res.rms_error > 0 ? 20.0 * std::log10(1.0 / res.rms_error) : INFINITY;
  res.pass = double(res.failed) <= opt.allowed_fraction * double(res.compared) &&
             double(res.coverage_mismatch) <= opt.allowed_coverage * double(n);
  return res;
}

}  // namespace r3d
