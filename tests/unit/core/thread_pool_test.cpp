// The thread pool and errors.
#include "r3d/core/error.h"
#include "r3d/core/thread_pool.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <stdexcept>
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
