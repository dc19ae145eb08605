#include "r3d/core/thread_pool.h"

#include "r3d/core/cancel.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace r3d {

unsigned resolve_threads(unsigned requested) {
  if (requested > 0) return requested;
  return std::max(1u, std::thread::hardware_concurrency());
}

namespace {

// One index-parallel loop: each thread taking part claims the next index until none is left.
struct Loop {
  std::size_t count;
  const std::function<void(std::size_t)>& fn;
  const CancelToken* token;  // the caller's: the helpers stop with it
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex error_mutex;

  Loop(std::size_t n, const std::function<void(std::size_t)>& f)
      : count(n), fn(f), token(current_cancel_token()) {}

  void work() {
    const CancelScope scope(token);
    for (std::size_t i; (i = next.fetch_add(1)) < count;) {
      try {
        // Each item is a cancellation point (items are bands, chunks: coarse enough for a clock read).
        check_cancelled();
        fn(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        next = count;  // stop handing out work
      }
    }
  }
};

// Set on the threads working on the pool's loop (its helpers, and the caller while it takes part).
thread_local bool in_pool_worker = false;

// Worker threads kept for the whole process: a frame runs several short loops (vertices,
// triangle set-up, bands), and starting threads for each, with fresh thread-local scratch
// buffers to fault in, was a serial cost of every loop.
class Pool {
 public:
  ~Pool() {
    {
      std::lock_guard lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }

  // Runs loop on the calling thread and `helpers` pool threads; false (nothing run) when the
  // pool is already running another caller's loop.
  bool run(Loop& loop, std::size_t helpers) {
    std::unique_lock busy(busy_mutex_, std::try_to_lock);
    if (!busy.owns_lock()) return false;
    {
      std::lock_guard lock(mutex_);
      while (threads_.size() < helpers) threads_.emplace_back([this] { serve(); });
      loop_ = &loop;
      wanted_ = helpers;
      ++generation_;
    }
    wake_.notify_all();
    in_pool_worker = true;  // a loop inside this one must not wait for the busy pool
    loop.work();
    in_pool_worker = false;
    std::unique_lock lock(mutex_);
    // Helpers that have not joined yet will find no work left; stop waiting for them.
    wanted_ = 0;
    done_.wait(lock, [&] { return active_ == 0; });
    loop_ = nullptr;
    return true;
  }

 private:
  void serve() {
    in_pool_worker = true;
    std::uint64_t seen = 0;
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, [&] { return stop_ || (generation_ != seen && wanted_ > 0); });
      if (stop_) return;
      seen = generation_;
      --wanted_;
      ++active_;
      Loop* loop = loop_;
      lock.unlock();
      loop->work();
      lock.lock();
      if (--active_ == 0) done_.notify_all();
    }
  }

  std::mutex busy_mutex_;  // held by the caller whose loop the pool runs
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  std::vector<std::thread> threads_;
  Loop* loop_ = nullptr;
  std::uint64_t generation_ = 0;
  std::size_t wanted_ = 0;  // helpers still to join the current loop
  std::size_t active_ = 0;  // helpers working on it
  bool stop_ = false;
};

// Threads of its own for a loop the pool cannot take (a loop inside a pool thread's work, or
// while another caller's loop runs).
void run_on_new_threads(Loop& loop, std::size_t helpers) {
  std::vector<std::thread> threads;
  threads.reserve(helpers);
  for (std::size_t t = 0; t < helpers; ++t) threads.emplace_back([&] { loop.work(); });
  loop.work();
  for (auto& t : threads) t.join();
}

}  // namespace

void parallel_for(std::size_t count, unsigned threads, const std::function<void(std::size_t)>& fn) {
  const std::size_t workers = std::min<std::size_t>(resolve_threads(threads), count);
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) {
      check_cancelled();
      fn(i);
    }
    return;
  }
  static Pool pool;
  Loop loop(count, fn);
  if (in_pool_worker || !pool.run(loop, workers - 1)) run_on_new_threads(loop, workers - 1);
  if (loop.error) std::rethrow_exception(loop.error);
}

}  // namespace r3d
