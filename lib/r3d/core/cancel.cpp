#include "r3d/core/cancel.h"

#include <exception>

namespace r3d {
namespace {

thread_local const CancelToken* current_token = nullptr;

}  // namespace

CancelToken::CancelToken(double seconds, std::string timeout_message)
    : has_deadline_(seconds > 0), timeout_message_(std::move(timeout_message)) {
  if (has_deadline_)
    deadline_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  if (timeout_message_.empty()) timeout_message_ = "timed out";
}

void CancelToken::cancel(const std::string& reason) {
  std::lock_guard lock(mutex_);
  if (cancelled_) return;
  reason_ = reason;
  cancelled_ = true;
}

bool CancelToken::stopped() const { return cancelled_ || (has_deadline_ && Clock::now() >= deadline_); }

void CancelToken::check() const {
  if (cancelled_) {
    std::lock_guard lock(mutex_);
    throw CancelledError(reason_);
  }
  if (has_deadline_ && Clock::now() >= deadline_) throw CancelledError(timeout_message_);
}

CancelScope::CancelScope(const CancelToken* token) : previous_(current_token) { current_token = token; }

CancelScope::~CancelScope() { current_token = previous_; }

const CancelToken* current_cancel_token() { return current_token; }

void rethrow_if_cancelled() {
  try {
    throw;
  } catch (const CancelledError&) {
    throw;
  } catch (...) {
  }
}

}  // namespace r3d
