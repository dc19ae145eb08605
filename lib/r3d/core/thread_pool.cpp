#include "r3d/core/thread_pool.h"

#include "r3d/core/cancel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace r3d {

unsigned resolve_threads(unsigned requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& fn) {
  const std::size_t workers = std::min<std::size_t>(resolve_threads(threads), count);
  // Each item is a cancellation point (items are bands, chunks: coarse enough for a clock read).
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      check_cancelled();
      fn(i);
    }
    return;
  }
  const CancelToken* token = current_cancel_token();  // the workers stop with the caller
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    const CancelScope scope(token);
    for (std::size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        check_cancelled();
        fn(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;  // stop handing out work
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers - 1);
  for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace r3d
