#include "r3d/core/progress.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace r3d {

Progress::Progress(bool enabled, std::size_t total, std::string label, std::string unit)
    : enabled_(enabled && ::isatty(2)),
      total_(std::max<std::size_t>(total, 1)),
      label_(std::move(label)),
      unit_(std::move(unit)) {}

Progress::~Progress() {
  if (shown_) std::fputs("\n", stderr);
}

void Progress::step() {
  const std::size_t done = std::min(++done_, total_);
  if (!enabled_) return;
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  if (elapsed < 1.0) return;  // quiet for short work
  std::lock_guard lock(print_);
  if (shown_ && done < total_ && elapsed - last_shown_ < 0.1) return;  // ten updates a second
  shown_ = true;
  last_shown_ = elapsed;
  const int width = 30, filled = static_cast<int>(width * done / total_);
  std::fprintf(stderr, "\r%s [%.*s%*s] %zu/%zu %s, %.1f s", label_.c_str(), filled,
               "##############################", width - filled, "", done, total_, unit_.c_str(), elapsed);
  std::fflush(stderr);
}

}  // namespace r3d
