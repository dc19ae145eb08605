// Evaluation semantics: scoping, calls, recursion, errors. Expected echo text comes from
// OpenSCAD 2021.01 unless a test says it is render3d's stricter behaviour.
#include "lang_test_util.h"
#include "test_util.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace r3d;
using r3d::test::echo_of;
using r3d::test::error_of;
using r3d::test::eval_scad;

TEST_CASE("eval: echo formats values and named arguments", "[lang][eval]") {
  CHECK(echo_of("echo(1, \"a\", [1, 2]);") == "ECHO: 1, \"a\", [1, 2]\n");
  CHECK(echo_of("echo(x = 5);") == "ECHO: x = 5\n");
  CHECK(echo_of("echo();") == "ECHO: \n");
  CHECK(echo_of("echo(a = 1, 2, b = [3]);") == "ECHO: a = 1, 2, b = [3]\n");
  CHECK(echo_of("echo(function(x) x + 1);") == "ECHO: function(x) (x + 1)\n");
  CHECK(echo_of("echo(str(\"a\", 1, [1, \"b\"], undef, true));") == "ECHO: \"a1[1, \"b\"]undeftrue\"\n");
}

TEST_CASE("eval: assignments run before instantiations, in order", "[lang][eval]") {
  CHECK(echo_of("echo(x); x = 5;") == "ECHO: 5\n");
  CHECK(echo_of("v = echo(\"inside\") 7; echo(v);") == "ECHO: \"inside\"\nECHO: 7\n");
  // An inner assignment may read the outer variable of the same name (a common idiom).
  CHECK(echo_of("b = 1; module k() { b = b + 1; echo(b); } k();") == "ECHO: 2\n");
  CHECK(echo_of("module m(a) { a = a + 1; echo(a); } m(1);") == "ECHO: 2\n");
  CHECK(echo_of("function g(x) = let(x = x + 1) x; echo(g(1));") == "ECHO: 2\n");
}

TEST_CASE("eval: assigning twice in one scope is an error (stricter than OpenSCAD)", "[lang][eval]") {
  CHECK(error_of("x = 1;\ny = 2;\nx = 3;\n") ==
        "test.scad:3:1: error: 'x' is assigned twice in the same scope\n"
        "note: the first assignment is at test.scad:1:1");
  CHECK(error_of("module m() {\n  a = 1;\n  { a = 2; }\n}\nm();") ==
        "test.scad:3:5: error: 'a' is assigned twice in the same scope\n"
        "note: the first assignment is at test.scad:2:3\n"
        "note: in module 'm' instantiated at test.scad:5:1");
  CHECK(error_of("echo(let(a = 1, a = 2) a);").find("'a' is assigned twice in the same let()") != std::string::npos);
  // Different scopes are fine.
  CHECK(echo_of("x = 1; if (true) { x = 2; echo(x); } echo(x);") == "ECHO: 2\nECHO: 1\n");
}

TEST_CASE("eval: unknown names are errors with file:line:col and the call chain", "[lang][eval]") {
  CHECK(error_of("module house() {\n  wall();\n}\nmodule wall() {\n  arch(3);\n}\nhouse();\n") ==
        "test.scad:5:3: error: unknown module 'arch'\n"
        "note: in module 'wall' instantiated at test.scad:2:3\n"
        "note: in module 'house' instantiated at test.scad:7:1");
  CHECK(error_of("echo(foo(1));") == "test.scad:1:6: error: unknown function 'foo'");
  CHECK(error_of("echo(zzz);") == "test.scad:1:6: error: unknown variable 'zzz'");
  CHECK(error_of("a = b;\nb = 1;") ==
        "test.scad:1:5: error: unknown variable 'b'\n"
        "note: 'b' is assigned at test.scad:2:1, which runs after this use (assignments run in order)");
  CHECK(error_of("echo($nothere);") == "test.scad:1:6: error: unknown variable '$nothere'");
  CHECK(error_of("cube(1);\nsin(30);").find("unknown module 'sin'") != std::string::npos);
  CHECK(error_of("axes(5);") == "");
  CHECK(error_of("axes(-1);") == "test.scad:1:1: error: axes(): length must be a positive number");
  // is_undef() looks names up silently, as OpenSCAD does.
  CHECK(echo_of("echo(is_undef(nothere), is_undef($x), is_undef(undef), is_undef(1));") ==
        "ECHO: true, true, true, false\n");
}

TEST_CASE("eval: $variables are dynamically scoped", "[lang][eval]") {
  CHECK(echo_of("module m() { $x = 10; children(); } m() echo($x);") == "ECHO: 10\n");
  CHECK(echo_of("$fn = 5; module k() { echo($fn); } k($fn = 7); k();") == "ECHO: 7\nECHO: 5\n");
  CHECK(echo_of("$fn = 5; function f(x) = $fn + x; echo(f(1), f(1, $fn = 100));") == "ECHO: 6, 101\n");
  CHECK(echo_of("function g() = $a; module m() { $a = 3; echo(g()); } m();") == "ECHO: 3\n");
  CHECK(echo_of("echo($fn, $fa, $fs, $t, $preview);") == "ECHO: 0, 12, 2, 0, false\n");
  lang::EvalOptions preview;
  preview.preview = true;
  preview.time = 0.25;
  CHECK(echo_of("echo($preview, $t);", preview) == "ECHO: true, 0.25\n");
  CHECK(error_of("echo($children);") == "test.scad:1:6: error: unknown variable '$children'");  // as OpenSCAD: only in modules
}

TEST_CASE("eval: modules, default arguments, children", "[lang][eval]") {
  CHECK(echo_of("a = 1; module q(b = a + 1) { echo(b); } q(); q(5); q(b = 7);") == "ECHO: 2\nECHO: 5\nECHO: 7\n");
  CHECK(echo_of("module m() { echo(n = $children); children([0:1]); children(2); }\n"
                "m() { echo(\"a\"); echo(\"b\"); echo(\"c\"); }") ==
        "ECHO: n = 3\nECHO: \"a\"\nECHO: \"b\"\nECHO: \"c\"\n");
  CHECK(echo_of("module outer() { inner() children(); }\nmodule inner() { echo(\"inner\", $children); children(); }\n"
                "outer() echo(\"leaf\");") == "ECHO: \"inner\", 1\nECHO: \"leaf\"\n");
  CHECK(echo_of("module m() children(1); m() { echo(0); echo(1); }") == "ECHO: 1\n");
  CHECK(echo_of("module m() { x = 3; children(); } x = 1; m() echo(x);") == "ECHO: 1\n");  // lexical
  CHECK(echo_of("module n() m(); module m() { echo(parent_module(0), parent_module(1), $parent_modules); } n();") ==
        "ECHO: \"m\", \"n\", 2\n");
}

TEST_CASE("eval: functions, literals, closures, recursion", "[lang][eval]") {
  CHECK(echo_of("function fact(n) = n <= 1 ? 1 : n * fact(n - 1); echo(fact(10));") == "ECHO: 3.6288e+6\n");
  CHECK(echo_of("f = function(x) x * 2; echo(f(4), (function(y) y + 1)(1));") == "ECHO: 8, 2\n");
  CHECK(echo_of("function add(a, b = 10) = a + b; echo(add(1), add(1, 2), add(b = 1, a = 5));") ==
        "ECHO: 11, 3, 6\n");
  CHECK(echo_of("function adder(n) = function(x) x + n; a3 = adder(3); echo(a3(4));") == "ECHO: 7\n");
  // A variable holding a function wins over a function definition (OpenSCAD's lookup order).
  CHECK(echo_of("f = function(x) 1; function f(x) = 2; echo(f(0));") == "ECHO: 1\n");
  CHECK(echo_of("g = 5; function g(x) = 3; echo(g(0));") == "ECHO: 3\n");
  CHECK(echo_of("fib = function(n) n < 2 ? n : fib(n - 1) + fib(n - 2); echo(fib(15));") == "ECHO: 610\n");
  CHECK(error_of("x = 3; echo(x(1));") == "test.scad:1:13: error: 'x' is a number, not a function");
}

TEST_CASE("eval: tail calls do not nest, deep recursion is an error", "[lang][eval]") {
  CHECK(echo_of("function cnt(n, acc = 0) = n == 0 ? acc : cnt(n - 1, acc + 1); echo(cnt(200000));") ==
        "ECHO: 200000\n");
  CHECK(echo_of("function s(v, i = 0) = i >= len(v) ? 0 : v[i] + s(v, i + 1); echo(s([for (i = [1:5000]) 1]));") ==
        "ECHO: 5000\n");
  std::string e = error_of("function f(n) = 1 + f(n + 1);\necho(f(0));");
  CHECK(e.rfind("test.scad:1:21: error: recursion too deep: more than 10000 nested calls\n", 0) == 0);
  CHECK(e.find("note: in function 'f' called at test.scad:1:21 (9999 nested calls)") != std::string::npos);
  CHECK(e.find("note: in function 'f' called at test.scad:2:6") != std::string::npos);
  e = error_of("module r(n) { r(n + 1); }\nr(0);");
  CHECK(e.find("recursion too deep") != std::string::npos);
  // A small stack: the guard turns the overflow into an error.
  lang::EvalOptions small;
  small.max_recursion = 100000000;
  small.stack_size = std::size_t(4) << 20;
  e = error_of("module r(n) { r(n + 1); }\nr(0);", small);
  CHECK(e.find("recursion too deep: the evaluation stack is exhausted") != std::string::npos);
}

TEST_CASE("eval: control statements", "[lang][eval]") {
  CHECK(echo_of("for (i = [1:2], j = [3, 4]) echo(i, j);") == "ECHO: 1, 3\nECHO: 1, 4\nECHO: 2, 3\nECHO: 2, 4\n");
  CHECK(echo_of("for (i = [1:3], j = [i:3]) echo(i, j);") ==
        "ECHO: 1, 1\nECHO: 1, 2\nECHO: 1, 3\nECHO: 2, 2\nECHO: 2, 3\nECHO: 3, 3\n");
  CHECK(echo_of("for (c = \"ab\") echo(c); for (x = 5) echo(x); for (u = undef) echo(u);") ==
        "ECHO: \"a\"\nECHO: \"b\"\nECHO: 5\n");
  CHECK(echo_of("if (1 > 2) echo(\"no\"); else echo(\"yes\");") == "ECHO: \"yes\"\n");
  CHECK(echo_of("let (a = 2, b = a * 3) echo(a, b);") == "ECHO: 2, 6\n");
  CHECK(echo_of("*echo(\"disabled\"); echo(\"on\");") == "ECHO: \"on\"\n");
  CHECK(echo_of("assert(1 == 1, \"fine\"); echo(assert(true) 5);") == "ECHO: 5\n");
  CHECK(error_of("x = 3;\nassert(x < 2, \"x too big\");") ==
        "test.scad:2:1: error: assertion '(x < 2)' failed: \"x too big\"");
  CHECK(error_of("function f(x) = assert(x > 0) x;\ny = f(-1);") ==
        "test.scad:1:17: error: assertion '(x > 0)' failed\nnote: in function 'f' called at test.scad:2:5");
}

TEST_CASE("eval: OpenSCAD's for-range limits are warnings", "[lang][eval]") {
  Diagnostics d;
  auto r = eval_scad("for (i = [0:10000]) cube(); echo(len([for (i = [0:1000000]) i]));", {}, &d);
  CHECK(r.echo == std::vector<std::string>{"ECHO: 0"});
  REQUIRE(d.count() == 2);
  CHECK(d.all()[0].message == "Bad range parameter in for statement: too many elements (10001)");
}

TEST_CASE("eval: warnings are collected once per place", "[lang][eval]") {
  Diagnostics d;
  eval_scad("for (i = [1:3]) echo(i + \"a\");\necho(len(5));", {}, &d);
  auto all = d.all();
  REQUIRE(all.size() == 2);
  CHECK(all[0].formatted() == "test.scad:1:24: warning: undefined operation (number + string)");
  CHECK(all[1].formatted() == "test.scad:2:6: warning: len() parameter could not be converted");
}

TEST_CASE("eval: -D overrides replace or add assignments", "[lang][eval]") {
  lang::EvalOptions o;
  o.defines = {"size=10", "extra=[1, 2]", "label=\"hi\"", "$fn=3"};
  CHECK(echo_of("size = 5; half = size / 2; echo(size, half, extra, label, $fn);", o) ==
        "ECHO: 10, 5, [1, 2], \"hi\", 3\n");
  o.defines = {"twice=size*2"};
  CHECK(echo_of("size = 4; echo(twice);", o) == "ECHO: 8\n");
  o.defines = {"bad=("};
  CHECK_THROWS_AS(eval_scad("x = 1;", o), ParseError);
}

TEST_CASE("eval: rands is seeded like OpenSCAD's", "[lang][eval]") {
  CHECK(echo_of("echo(rands(0, 1, 3, 42), rands(0, 10, 2, 1));") ==
        "ECHO: [0.796543, 0.183435, 0.779691], [9.97185, 9.32557]\n");
  CHECK(echo_of("echo(rands(0, 1, 2, 1.5), rands(0, 1, 2, -3));") ==
        "ECHO: [0.7768, 0.0249309], [0.576201, 0.0424051]\n");
  // Unseeded calls are deterministic too (same input, same output).
  CHECK(echo_of("echo(rands(0, 1, 2));") == echo_of("echo(rands(0, 1, 2));"));
}

TEST_CASE("eval: ranges warn about their direction only when written as literals (OpenSCAD 2021.01)", "[lang][eval]") {
  auto warnings = [](const std::string& src) {
    Diagnostics d;
    eval_scad(src, {}, &d);
    return d.warnings();
  };
  CHECK(warnings("echo([2:1:0]);") == 1);
  CHECK(warnings("echo([0:-1:1]);") == 1);  // a signed literal is a literal
  CHECK(warnings("echo([-2:1:-3]);") == 1);
  CHECK(warnings("a = 2; echo([a:1:0]);") == 0);
  CHECK(warnings("s = 1; echo([0:-s:1]);") == 0);
  CHECK(warnings("echo([2 + 0:1:0]);") == 0);
  // [begin:end] the wrong way round is swapped with OpenSCAD's deprecation warning, computed or not.
  CHECK(warnings("a = 2; b = 0; echo([a:b]);") == 1);
  CHECK(echo_of("a = 2; b = 0; echo([a:b]);") == "ECHO: [0 : 1 : 2]\n");
}

TEST_CASE("eval: a second definition of a function or module replaces the first without a word", "[lang][eval]") {
  Diagnostics d;
  const auto r = eval_scad("function f() = 1;\nfunction f() = 2;\nmodule m() echo(1);\nmodule m() echo(2);\necho(f());\nm();", {}, &d);
  CHECK(d.count() == 0);
  REQUIRE(r.echo.size() == 2);
  CHECK(r.echo[0] == "ECHO: 2");
  CHECK(r.echo[1] == "ECHO: 2");
}

TEST_CASE("eval: a C-style for loop's update assigns each name once", "[lang][eval]") {
  CHECK(error_of("echo([for (i = 0; i < 3; i = i + 1, i = i + 2) i]);")
            .find("'i' is assigned twice in the same for loop's update") != std::string::npos);
  CHECK(error_of("echo([for (i = 0, i = 1; i < 3; i = i + 1) i]);")
            .find("'i' is assigned twice in the same for loop") != std::string::npos);
  // A name the update adds is unknown in the first pass (OpenSCAD: undef with a warning).
  CHECK(error_of("echo([for (i = 0; i < 3; k = i, i = i + 1) k]);").find("unknown variable 'k'") != std::string::npos);
}

TEST_CASE("eval: confine_to reads files only inside the scene's folder, links resolved (issue 14 item 10)", "[lang][eval]") {
  const test::TempDir tmp;
  namespace fs = std::filesystem;
  fs::create_directories(tmp.path() / "project" / "sub");
  auto write = [](const fs::path& p, const std::string& text) { std::ofstream(p) << text; };
  write(tmp.path() / "secret.dat", "1 2\n3 4\n");
  write(tmp.path() / "secret.scad", "cube(1);\n");
  write(tmp.path() / "project" / "sub" / "h.dat", "1 2\n3 4\n");
  fs::create_symlink(tmp.path() / "secret.dat", tmp.path() / "project" / "link.dat");
  const std::string scene = (tmp.path() / "project" / "scene.scad").string();
  lang::EvalOptions confined;
  confined.confine_to = (tmp.path() / "project").string();
  auto error_in = [&](const std::string& src, const lang::EvalOptions& o) {
    Diagnostics d;
    try {
      lang::evaluate_source(src, scene, o, d);
    } catch (const Error& e) {
      return e.message();
    }
    return std::string();
  };
  for (const std::string& src : {std::string("surface(file = \"../secret.dat\");"), std::string("surface(file = \"link.dat\");"),
                                 "surface(file = \"" + (tmp.path() / "secret.dat").string() + "\");",
                                 std::string("include <../secret.scad>"), std::string("import(\"/etc/passwd\");")}) {
    INFO(src);
    CHECK(error_in(src, confined).find("outside the scene's folder") != std::string::npos);
    CHECK(error_in(src, {}).find("outside the scene's folder") == std::string::npos);  // the CLI reads it
  }
  CHECK(error_in("surface(file = \"sub/h.dat\");", confined).empty());
  CHECK(error_in("surface(file = \"sub/../sub/h.dat\");", confined).empty());
}
