// Stopping long work from outside: one request's wall-clock deadline and a flag another thread
// may raise (the editor's newer edit, Ctrl+C). Long loops (tessellation, CSG, 2D clipping,
// rasterization) call check_cancelled(), which throws CancelledError once the work running on
// this thread should stop. A token is installed for a thread by CancelScope and passed on to the
// threads that parallel_for and lang::run_with_stack start, so no function needs a parameter
// for it. Without a token, check_cancelled() costs one thread-local load.
#pragma once

#include "r3d/core/error.h"

#include <atomic>
#include <chrono>
#include <mutex>
#include <string>

namespace r3d {

// Work stopped by its deadline or by cancel(); the message says which.
class CancelledError : public Error {
 public:
  using Error::Error;
};

class CancelToken {
 public:
  using Clock = std::chrono::steady_clock;
  // seconds <= 0: no deadline (only cancel() stops the work). timeout_message: the error past
  // the deadline ("timed out after 5 s").
  explicit CancelToken(double seconds = 0, std::string timeout_message = {});
  CancelToken(const CancelToken&) = delete;
  CancelToken& operator=(const CancelToken&) = delete;

  // From any thread; the first reason given is the one reported.
  void cancel(const std::string& reason);
  bool stopped() const;
  bool cancelled() const { return cancelled_; }  // by cancel(), not by the deadline
  // Throws CancelledError when cancelled or past the deadline.
  void check() const;

 private:
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  std::string reason_;
  bool has_deadline_;
  Clock::time_point deadline_;
  std::string timeout_message_;
};

// Installs token (may be null) for the calling thread until the scope ends.
class CancelScope {
 public:
  explicit CancelScope(const CancelToken* token);
  ~CancelScope();
  CancelScope(const CancelScope&) = delete;
  CancelScope& operator=(const CancelScope&) = delete;

 private:
  const CancelToken* previous_;
};

// The calling thread's token, or null.
const CancelToken* current_cancel_token();

// Throws CancelledError when the calling thread's work should stop. Reads the clock: call it
// per row, slice or boolean, not per pixel.
inline void check_cancelled() {
  if (const CancelToken* t = current_cancel_token()) t->check();
}

// An error from a library that hides the cause (catch (...) around Clipper): a cancellation is
// passed on as it is. Call first in such a handler.
void rethrow_if_cancelled();

}  // namespace r3d
