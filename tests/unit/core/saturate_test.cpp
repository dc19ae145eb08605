// Doubles to integers: clamped, never the undefined conversion (UBSan checks it in CI), and
// the language's numbers that reach such conversions.
#include "r3d/math/saturate.h"

#include "../lang/lang_test_util.h"

#include <catch2/catch.hpp>

#include <cstdint>
#include <limits>

using namespace r3d;

TEST_CASE("saturate clamps to the integer type and truncates toward zero", "[core]") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  CHECK(saturate<int>(2.9) == 2);
  CHECK(saturate<int>(-2.9) == -2);
  CHECK(saturate<int>(7e91) == std::numeric_limits<int>::max());
  CHECK(saturate<int>(-inf) == std::numeric_limits<int>::min());
  CHECK(saturate<int>(nan) == 0);
  CHECK(saturate<std::size_t>(-5.0) == 0);
  CHECK(saturate<std::size_t>(1e300) == std::numeric_limits<std::size_t>::max());
  CHECK(saturate<long long>(9.3e18) == std::numeric_limits<long long>::max());  // past 2^63
  CHECK(saturate<long long>(-9.3e18) == std::numeric_limits<long long>::min());
  CHECK(saturate<std::uint32_t>(4294967295.0) == 4294967295u);
  CHECK(grid_cell(-0.5) == -1);
  CHECK(grid_cell(3.99) == 3);
  CHECK(grid_cell(1e300) == std::int64_t(1) << 62);
  CHECK(grid_cell(-inf) == -(std::int64_t(1) << 62));
  CHECK(grid_cell(nan) == 0);
}

TEST_CASE("huge numbers where the language wants an integer: no undefined conversion", "[core][lang]") {
  using r3d::test::echo_of;
  using r3d::test::error_of;
  // chr() of a code point past any integer (found by fuzz_eval), a range's element far past 2.
  CHECK(echo_of("echo(chr(7e91), chr(-1e300), chr(65));") == "ECHO: \"\", \"\", \"A\"\n");
  CHECK(echo_of("echo([0 : 1 : 2][1e300]);") == "ECHO: undef\n");
  // Slice and fragment counts from huge twists and angles stop at the step budget.
  lang::EvalOptions limited;
  limited.max_steps = 20000;
  for (const char* src : {"linear_extrude(height = 1, twist = 1e300) square(1);",
                          "linear_extrude(height = 1, twist = 1e300, scale = 2) square(1);",
                          "twist(angle = 1e300) cube(1);"})
    CHECK_THAT(error_of(src, limited), Catch::Contains("steps"));
  // A circle of more fragments than an int holds is an error where it is asked for.
  CHECK_THAT(error_of("cube(1);\ncylinder(h = 1, r = 1, $fn = 1e300);"),
             Catch::Contains("test.scad:2:1") && Catch::Contains("at most 10000000"));
  CHECK(error_of("cylinder(h = 1, r = 1, $fn = 1000);").empty());
  // A Bezier patch with control points far out welds its vertices on a clamped grid.
  CHECK(error_of("bezier_patch([[[0, 0, 0], [1e300, 0, 0]], [[0, 1, 0], [1, 1, -1e300]]]);", limited).empty());
}
