#include "stop_watcher.h"

#include "cli_options.h"

#include "r3d/core/error.h"
#include "r3d/io/atomic_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <ctime>
#include <iostream>
#include <pthread.h>
#include <thread>
#include <unistd.h>

namespace cli {
namespace {

sigset_t stop_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

// The signal that came, or 0 when the deadline passed first.
int wait_for_signal(const sigset_t& set, std::optional<std::chrono::steady_clock::time_point> deadline) {
  for (;;) {
    int sig;
    if (!deadline) {
      sig = sigwaitinfo(&set, nullptr);
    } else {
      const auto left = *deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::steady_clock::duration::zero()) return 0;
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
      const timespec wait{time_t(ns / 1'000'000'000), long(ns % 1'000'000'000)};
      sig = sigtimedwait(&set, nullptr, &wait);
    }
    if (sig > 0) return sig;
    if (errno != EINTR && errno != EAGAIN) return SIGTERM;  // cannot wait: behave as stopped
  }
}

}  // namespace

void block_stop_signals() {
  const sigset_t set = stop_signals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
}

void start_stop_watcher(std::optional<double> timeout_seconds, bool json, double grace_seconds) {
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (timeout_seconds)
    deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                      std::chrono::duration<double>(*timeout_seconds + grace_seconds));
  std::thread([=] {
    const sigset_t set = stop_signals();
    const int sig = wait_for_signal(set, deadline);
    r3d::abandon_output_files();  // waits for a rename under way; none after it
    if (sig == 0) {
      print_error(r3d::Error(fmt::format("timed out after {} s", *timeout_seconds)), json);
      std::cerr.flush();
      _exit(1);
    }
    // Ended by the signal itself, as without the watcher (a shell sees 130 for Ctrl+C).
    std::signal(sig, SIG_DFL);
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    raise(sig);
    _exit(128 + sig);
  }).detach();
}

}  // namespace cli
