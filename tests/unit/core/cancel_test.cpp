// Cancellation (core/cancel.h, issue 14 item 4): a token's deadline and cancel flag stop work
// at its cancellation points, on the threads parallel_for and the evaluation start too.
#include "r3d/core/cancel.h"
#include "r3d/core/thread_pool.h"
#include "r3d/modeling/primitives.h"
#include "r3d/render/renderer.h"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <thread>

#include "lang/lang_test_util.h"

using namespace r3d;

namespace {

std::string cancelled_message(const std::function<void()>& f) {
  try {
    f();
  } catch (const CancelledError& e) {
    return e.message();
  }
  return "";
}

}  // namespace

TEST_CASE("CancelToken: a deadline, a cancel from another thread, the first reason kept", "[core][cancel]") {
  const CancelToken none;
  CHECK_NOTHROW(none.check());
  CHECK_FALSE(none.stopped());

  CancelToken soon(0.05, "timed out after 0.05 s");
  CHECK_NOTHROW(soon.check());
  std::this_thread::sleep_for(std::chrono::milliseconds(80));
  CHECK(soon.stopped());
  CHECK_FALSE(soon.cancelled());
  CHECK(cancelled_message([&] { soon.check(); }) == "timed out after 0.05 s");

  CancelToken t;
  std::thread([&] { t.cancel("first"); }).join();
  t.cancel("second");
  CHECK(t.cancelled());
  CHECK(cancelled_message([&] { t.check(); }) == "first");
}

TEST_CASE("check_cancelled: only the token of this thread's scope", "[core][cancel]") {
  CancelToken t;
  t.cancel("stop");
  CHECK_NOTHROW(check_cancelled());  // no scope: nothing to stop
  {
    const CancelScope scope(&t);
    CHECK_THROWS_AS(check_cancelled(), CancelledError);
    {
      const CancelScope inner(nullptr);
      CHECK_NOTHROW(check_cancelled());
    }
    CHECK_THROWS_AS(check_cancelled(), CancelledError);
  }
  CHECK_NOTHROW(check_cancelled());
}

TEST_CASE("parallel_for: the caller's token stops its workers", "[core][cancel]") {
  for (unsigned threads : {1u, 4u}) {
    CancelToken t;
    const CancelScope scope(&t);
    std::atomic<int> calls{0};
    const std::string why = cancelled_message([&] {
      parallel_for(100000, threads, [&](std::size_t i) {
        ++calls;
        if (i == 10) t.cancel("cancelled at 10");
        check_cancelled();  // a worker's own check sees the caller's token
      });
    });
    CHECK(why == "cancelled at 10");
    CHECK(calls < 1000);
  }
}

TEST_CASE("long work stops at its cancellation points", "[core][cancel]") {
  Scene s;
  s.add(make_cube(vec3(1), true));
  CancelToken t;
  t.cancel("cancelled");
  const CancelScope scope(&t);
  // A sphere of 2000 fragments (8 million triangles): stopped at its first band.
  Resolution res;
  res.fn = 2000;
  CHECK_THROWS_AS(make_sphere(1, res), CancelledError);
  // The evaluation (on its own big-stack thread): an endless-looking loop.
  CHECK_THROWS_AS(test::eval_scad("for (i = [0:1e9]) echo(i);"), CancelledError);
  // Rendering: every band checks.
  RenderOptions opt;
  opt.width = 64;
  opt.height = 48;
  CHECK_THROWS_AS(render(s, opt), CancelledError);
}

TEST_CASE("a deadline ends an evaluation that would run for minutes", "[core][cancel]") {
  const CancelToken t(0.3, "timed out after 0.3 s");
  const CancelScope scope(&t);
  const auto t0 = std::chrono::steady_clock::now();
  std::string where;
  try {
    test::eval_scad("x = 1;\ny = [for (i = [0:1e5]) for (j = [0:1e5]) if (i < 0) 1];");
  } catch (const CancelledError& e) {
    where = e.what();
  }
  // At the place the evaluation had reached (the editor shows it at that line).
  CHECK(where.rfind("test.scad:2:", 0) == 0);
  CHECK(where.find("timed out after 0.3 s") != std::string::npos);
  CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
}
