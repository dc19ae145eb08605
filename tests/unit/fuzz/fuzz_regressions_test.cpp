// Replays the inputs the fuzz targets once failed on (tests/fuzz/regressions/<target>/) through
// the same code as the targets: each must now end in a located error or a result, never a
// crash, a sanitizer report or an abort.
#include "../../fuzz/fuzz_bodies.h"

#include "r3d/core/error.h"
#include "r3d/lang/evaluator.h"
#include "r3d/lang/interpreter.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> out;
  const fs::path dir = fs::path(R3D_TESTS_DIR) / "fuzz" / "regressions" / target;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void replay(const std::string& target, void (*body)(const std::uint8_t*, std::size_t)) {
  for (const auto& p : inputs(target)) {
    INFO(p.string());
    const std::string data = bytes_of(p);
    body(reinterpret_cast<const std::uint8_t*>(data.data()), data.size());
  }
}

}  // namespace

TEST_CASE("fuzz regressions: parser", "[fuzz]") { replay("parse", r3d::fuzz::parse_one); }
TEST_CASE("fuzz regressions: evaluator", "[fuzz]") { replay("eval", r3d::fuzz::eval_one); }
TEST_CASE("fuzz regressions: mesh readers", "[fuzz]") { replay("mesh", r3d::fuzz::mesh_one); }
TEST_CASE("fuzz regressions: exact booleans", "[fuzz]") { replay("csg", r3d::fuzz::csg_one); }

// fuzz_csg's checks on the cases exact booleans find hardest: its seed programs
// (tests/fuzz/csg_programs.txt). Each aborts the tests if the two boolean paths or the set
// identities disagree.
TEST_CASE("fuzz_csg: corefinement and Nef agree on overlapping, touching and moved solids", "[fuzz][csg]") {
  std::ifstream in(fs::path(R3D_TESTS_DIR) / "fuzz" / "csg_programs.txt");
  REQUIRE(in);
  int programs = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream bytes(line);
    std::vector<std::uint8_t> program;
    for (int b; bytes >> b;) program.push_back(static_cast<std::uint8_t>(b));
    INFO(line);
    r3d::fuzz::csg_one(program.data(), program.size());
    ++programs;
  }
  CHECK(programs >= 14);
}

TEST_CASE("EvalOptions::max_steps stops endless work with a located error", "[fuzz][lang]") {
  r3d::lang::EvalOptions options;
  options.max_steps = 10000;
  r3d::Diagnostics diagnostics;
  // Nested statement loops: 1000^3 iterations without the budget.
  const std::string src = "for (i = [0:999]) for (j = [0:999]) for (k = [0:999]) cube(1);\n";
  try {
    r3d::lang::evaluate_source(src, "budget.scad", options, diagnostics);
    FAIL("no error");
  } catch (const r3d::EvalError& e) {
    CHECK(e.loc().file == "budget.scad");
    CHECK(e.loc().line == 1);
    CHECK(std::string(e.message()).find("stopped after 10000 steps") != std::string::npos);
  }
  // str() doubling a string: few expressions, exponential size; counted by size.
  const std::string doubling = "function f(s, n) = n == 0 ? s : f(str(s, s), n - 1);\nx = f(\"ab\", 40);\n";
  CHECK_THROWS_AS(r3d::lang::evaluate_source(doubling, "budget.scad", options, diagnostics), r3d::EvalError);
  // A builtin's list counts by its length, once: rands() made 44 million numbers (1.8 GB and
  // 16 s under the sanitizers, found by fuzz_eval) before the call's result was counted; now
  // it refuses first. Only the fuzzer's time and memory limits see that difference; this pins
  // the error's place, and that 5000 numbers still fit in 10000 steps (counted once).
  try {
    r3d::lang::evaluate_source("echo(len(rands(0, 1, 44444440)));\n", "budget.scad", options, diagnostics);
    FAIL("no error");
  } catch (const r3d::EvalError& e) {
    CHECK(e.loc().column == 10);  // at rands()
  }
  CHECK_NOTHROW(r3d::lang::evaluate_source("x = rands(0, 1, 5000);\n", "budget.scad", options, diagnostics));
  // Lists whose rows are shared: 500 rows of one 500-list cost 1000 steps to make but hold
  // 250,000 numbers, so what walks them counts what it goes through (operators, a matrix
  // product's rows x inner x columns, echo, assert, a builtin module's arguments, a warning
  // that prints one), and search() counts terms x rows.
  const std::string shared = "r = [for (i = [0:499]) i]; m = [for (i = [0:499]) r];\n";
  const std::string s1900(1900, 'a');
  for (const std::string& walk : {std::string("x = m * m;"), std::string("x = m + m;"), std::string("x = -m;"),
                                  std::string("x = m == m;"), std::string("echo(m);"), std::string("assert(false, m);"),
                                  std::string("polyhedron(points = [[0, 0, 0]], faces = m);"),
                                  std::string("for (i = [0:99]) echo(lookup(m, []));"),
                                  std::string("for (i = [0:99]) echo(ord(m));"),
                                  std::string("for (i = [0:99]) echo(search(\"a\", [m], 1, 600));"),
                                  std::string("z = [for (i = [0:499]) 0]; n = [for (i = [0:499]) z];"
                                              "for (i = [0:99]) echo(len(chr(n)));"),
                                  std::string("for (i = [0:9]) echo(len(max(m)));"),
                                  "x = search(\"" + s1900 + "\", \"" + s1900 + "\", 0);"}) {
    INFO(walk);
    CHECK_THROWS_WITH(r3d::lang::evaluate_source(shared + walk + "\n", "budget.scad", options, diagnostics),
                      Catch::Contains("stopped after 10000 steps"));
  }
  CHECK_NOTHROW(r3d::lang::evaluate_source(
      "m = [[1, 2], [3, 4]] * [[5, 6], [7, 8]]; echo(m, -m, m + m, m == m, search(\"ab\", \"abc\", 0));\n",
      "budget.scad", options, diagnostics));
  // Geometry made during evaluation counts too: 10^6 slices of a 100-gon (10^8 points), and a
  // long text (its glyphs' outline points).
  const std::string slices = "linear_extrude(height = 1, slices = 1e6) circle(1, $fn = 100);\n";
  CHECK_THROWS_WITH(r3d::lang::evaluate_source(slices, "budget.scad", options, diagnostics),
                    Catch::Contains("stopped after 10000 steps"));
  const std::string spin = "rotate_extrude($fn = 100) translate([2, 0]) circle(1, $fn = 200);\n";
  CHECK_THROWS_WITH(r3d::lang::evaluate_source(spin, "budget.scad", options, diagnostics),
                    Catch::Contains("stopped after 10000 steps"));
  const std::string letters = "text(\"" + std::string(400, 'S') + "\");\n";
  CHECK_THROWS_WITH(r3d::lang::evaluate_source(letters, "budget.scad", options, diagnostics),
                    Catch::Contains("stopped after 10000 steps"));
  CHECK_NOTHROW(r3d::lang::evaluate_source("linear_extrude(1) text(\"Ok\");\n", "budget.scad", options, diagnostics));
  // The same scenes are fine without a budget when small.
  // projection() evaluates its child exactly, cut or not (the cut was not charged: 7.9 s of
  // CGAL under the sanitizers within 2000 steps, found by fuzz_eval).
  // Nested round offsets double the points at each level (each counts the points it makes); a
  // 2D Minkowski sum costs the product of its operands' points.
  const std::string nested = "module o(n) { if (n > 0) offset(r = 0.1) o(n - 1); else circle(1, $fn = 100); }\n"
                             "o(12);\n";
  CHECK_THROWS_WITH(r3d::lang::evaluate_source(nested, "budget.scad", options, diagnostics),
                    Catch::Contains("stopped after 10000 steps"));
  CHECK_THROWS_WITH(r3d::lang::evaluate_source("minkowski() { circle(1, $fn = 100); circle(2, $fn = 100); }\n",
                                               "budget.scad", options, diagnostics),
                    Catch::Contains("stopped after 10000 steps"));
  CHECK_NOTHROW(r3d::lang::evaluate_source(
      "offset(r = 1) square(1); minkowski() { square(1); circle(1, $fn = 8); }\n", "budget.scad", options, diagnostics));
  for (const char* cut : {"false", "true"}) {
    const std::string proj = std::string("projection(cut = ") + cut +
                             ") difference() { sphere(25, $fn = 24); cylinder(h = 60, r = 9, center = true); }\n";
    CHECK_THROWS_WITH(r3d::lang::evaluate_source(proj, "budget.scad", options, diagnostics),
                      Catch::Contains("stopped after 10000 steps"));
  }
  options.max_steps = 0;
  CHECK_NOTHROW(r3d::lang::evaluate_source("for (i = [0:9]) cube(i);\n", "budget.scad", options, diagnostics));
}

TEST_CASE("EvalOptions::max_steps: a count of any size stops when over the steps left", "[fuzz][lang]") {
  r3d::lang::EvalOptions options;
  options.max_steps = 100;
  r3d::Diagnostics diagnostics;
  r3d::lang::Evaluator ev(options, diagnostics);
  const r3d::SourceLoc loc{"count.scad", 1, 1};
  ev.step(loc, 50);
  CHECK(ev.steps_left() == 50);
  // Saturated counts (search()'s terms x rows, converted from a double) are UINT64_MAX at most;
  // added first, they wrapped the total back under max_steps.
  CHECK_THROWS_AS(ev.step(loc, UINT64_MAX), r3d::EvalError);
  CHECK_THROWS_AS(ev.step(loc, UINT64_MAX - 40), r3d::EvalError);
  CHECK_THROWS_AS(ev.step(loc, 51), r3d::EvalError);
  ev.step(loc, 50);
  CHECK(ev.steps_left() == 0);
  CHECK_THROWS_AS(ev.step(loc), r3d::EvalError);
}

TEST_CASE("lists nested too deep are a located error, not a stack overflow", "[lang]") {
  // Printing a list 3 million deep overflowed the 512 MB evaluation stack (SIGSEGV); with no
  // budget at all, as the CLI runs.
  r3d::lang::EvalOptions options;
  r3d::Diagnostics diagnostics;
  const std::string deep = "function f(x, n) = n == 0 ? x : f([x], n - 1);\nx = f(0, 3e6);\necho(str(x) == \"\");\n";
  CHECK_THROWS_WITH(r3d::lang::evaluate_source(deep, "deep.scad", options, diagnostics),
                    Catch::Contains("deep.scad:1:35") && Catch::Contains("nested more than 10000 deep"));
  CHECK_NOTHROW(r3d::lang::evaluate_source("function f(x, n) = n == 0 ? x : f([x], n - 1);\necho(len(str(f(0, 9999))));\n",
                                           "deep.scad", options, diagnostics));
}

TEST_CASE("EvalOptions::max_fragments refuses huge $fn and tiny $fa", "[fuzz][lang]") {
  r3d::lang::EvalOptions options;
  options.max_fragments = 100;
  r3d::Diagnostics diagnostics;
  CHECK_NOTHROW(r3d::lang::evaluate_source("sphere(1, $fn=100);\n", "frag.scad", options, diagnostics));
  CHECK_THROWS_AS(r3d::lang::evaluate_source("sphere(1, $fn=1e9);\n", "frag.scad", options, diagnostics),
                  r3d::EvalError);
  CHECK_THROWS_AS(r3d::lang::evaluate_source("$fa = 1; sphere(100);\n", "frag.scad", options, diagnostics),
                  r3d::EvalError);
}
