// The thread pool and errors.
#include "r3d/core/error.h"
#include "r3d/core/thread_pool.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <mutex>
#include <vector>

using namespace r3d;

TEST_CASE("parallel_for calls every index exactly once", "[core]") {
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    for (std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(7), std::size_t(1000)}) {
      std::vector<std::atomic<int>> calls(count);
      parallel_for(count, threads, [&](std::size_t i) { calls[i]++; });
      for (std::size_t i = 0; i < count; ++i) REQUIRE(calls[i] == 1);
    }
  }
}

TEST_CASE("parallel_for rethrows the first exception", "[core]") {
  for (unsigned threads : {1u, 4u}) {
    CHECK_THROWS_AS(parallel_for(100, threads, [](std::size_t i) {
                      if (i == 37) throw IoError("boom");
                    }),
                    IoError);
  }
}

TEST_CASE("parallel_for inside parallel_for, and from two threads at once, calls every index once", "[core]") {
  // The inner loops cannot wait for the pool that runs the outer one: they get threads of
  // their own, as do loops started while another caller's loop holds the pool.
  std::vector<std::atomic<int>> calls(8 * 50);
  parallel_for(8, 2, [&](std::size_t i) { parallel_for(50, 2, [&](std::size_t j) { calls[i * 50 + j]++; }); });
  for (auto& c : calls) REQUIRE(c == 1);
  std::vector<std::atomic<int>> a(5000), b(5000);
  std::thread other([&] {
    for (int r = 0; r < 20; ++r) parallel_for(250, 2, [&](std::size_t i) { a[r * 250 + i]++; });
  });
  for (int r = 0; r < 20; ++r) parallel_for(250, 3, [&](std::size_t i) { b[r * 250 + i]++; });
  other.join();
  for (std::size_t i = 0; i < a.size(); ++i) REQUIRE((a[i] == 1 && b[i] == 1));
}

TEST_CASE("parallel_for keeps its helper threads from one loop to the next", "[core]") {
  // A helper counts, in a thread-local, the loops it took part in: a thread started for one
  // loop only would count 1.
  const auto caller = std::this_thread::get_id();
  std::atomic<int> most{0};
  for (int loop = 0; loop < 5; ++loop)
    parallel_for(64, 8, [&](std::size_t) {
      thread_local int last = -1, loops = 0;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (std::this_thread::get_id() == caller || last == loop) return;
      last = loop;
      ++loops;
      for (int m = most; loops > m && !most.compare_exchange_weak(m, loops);) {}
    });
  CHECK(most >= 2);
}

TEST_CASE("resolve_threads: 0 means all hardware threads", "[core]") {
  CHECK(resolve_threads(0) >= 1);
  CHECK(resolve_threads(5) == 5);
}

TEST_CASE("errors carry their location and exit code", "[core]") {
  const ParseError e("unknown module 'arch'", {"scene.scad", 12, 7}, {"in macro 'house'"});
  CHECK(std::string(e.what()) == "scene.scad:12:7: unknown module 'arch'");
  CHECK(e.formatted() == "scene.scad:12:7: error: unknown module 'arch'\nnote: in macro 'house'");
  CHECK(e.exit_code() == 1);
  CHECK(IoError("x").exit_code() == 3);
  CHECK(UsageError("x").exit_code() == 2);
  CHECK(IoError("x").formatted() == "error: x");
  CHECK(SourceLoc{"f", 3, 0}.str() == "f:3");
  CHECK(SourceLoc{}.str().empty());
}
