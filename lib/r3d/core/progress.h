// A progress bar on stderr for work that takes over about a second, shown only when stderr is
// a terminal (SPEC §3). step() may be called from any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace r3d {

class Progress {
 public:
  // label: "CSG", "render"; unit: what is counted ("booleans", "bands").
  Progress(bool enabled, std::size_t total, std::string label, std::string unit);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  void step();

 private:
  using Clock = std::chrono::steady_clock;
  const bool enabled_;
  const std::size_t total_;
  const std::string label_, unit_;
  std::atomic<std::size_t> done_{0};
  std::mutex print_;
  bool shown_ = false;
  double last_shown_ = 0;  // seconds since start
  const Clock::time_point start_ = Clock::now();
};

}  // namespace r3d
