// Diagnostics: collected in order; count() and take() for callers that pass them on.
#include "r3d/core/diagnostics.h"

#include <catch2/catch.hpp>

using namespace r3d;

TEST_CASE("Diagnostics keep their order, and take() hands them over and leaves none", "[core][diagnostics]") {
  Diagnostics d;
  CHECK(d.count() == 0);
  d.warn("first");
  d.warn("second", SourceLoc{"a.scad", 2, 3});
  REQUIRE(d.count() == 2);
  CHECK(d.warnings() == 2);
  const std::vector<Diagnostic> taken = d.take();
  REQUIRE(taken.size() == 2);
  CHECK(taken[0].message == "first");
  CHECK_FALSE(taken[0].loc.known());
  CHECK(taken[1].formatted() == "a.scad:2:3: warning: second");
  CHECK(d.count() == 0);
  CHECK(d.all().empty());
  d.warn("third");
  CHECK(d.count() == 1);
  CHECK(d.all()[0].message == "third");
}
