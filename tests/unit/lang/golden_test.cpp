// Golden files under tests/lang/: echo/*.scad must echo exactly what OpenSCAD 2021.01 writes
// to its .echo file (NAME.expected was made with `openscad -o NAME.echo NAME.scad`);
// parse_errors/ and eval_errors/ hold scenes that fail, with the error text render3d prints.
#include "r3d/core/diagnostics.h"
#include "r3d/lang/interpreter.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using namespace r3d;

namespace {

// An absolute path from the build (not __FILE__, which ccache may make relative).
fs::path golden_dir(const char* name) { return fs::path(R3D_TESTS_DIR) / "lang" / name; }

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::vector<fs::path> scenes(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".scad" && fs::exists(fs::path(e.path()).replace_extension(".expected")))
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Messages name files relative to the golden folder, so the expected text is portable.
std::string relative(std::string text, const fs::path& dir) {
  const std::string prefix = dir.string() + "/";
  for (std::size_t at; (at = text.find(prefix)) != std::string::npos;) text.erase(at, prefix.size());
  return text;
}

lang::EvalOptions options() {
  lang::EvalOptions o;
  o.use_openscadpath = false;
  o.use_system_libraries = false;
  return o;
}

}  // namespace

TEST_CASE("golden: echo output matches OpenSCAD 2021.01 byte for byte", "[lang][golden]") {
  const fs::path dir = golden_dir("echo");
  const auto files = scenes(dir);
  REQUIRE(files.size() >= 10);
  for (const auto& f : files) {
    INFO(f.filename().string());
    Diagnostics d;
    std::string out;
    try {
      for (const auto& line : lang::evaluate_file(f.string(), options(), d).echo) out += line + "\n";
    } catch (const Error& e) {
      FAIL(relative(e.formatted(), dir));
    }
    CHECK(out == read(fs::path(f).replace_extension(".expected")));
    CHECK(d.count() == 0);
  }
}

TEST_CASE("golden: errors", "[lang][golden]") {
  for (const char* kind : {"parse_errors", "eval_errors"}) {
    const fs::path dir = golden_dir(kind);
    const auto files = scenes(dir);
    REQUIRE(files.size() >= 5);
    for (const auto& f : files) {
      INFO(f.filename().string());
      Diagnostics d;
      std::string got;
      try {
        lang::evaluate_file(f.string(), options(), d);
      } catch (const Error& e) {
        got = relative(e.formatted(), dir) + "\n";
        if (std::string(kind) == "parse_errors") CHECK(dynamic_cast<const ParseError*>(&e));
      }
      CHECK(got == read(fs::path(f).replace_extension(".expected")));
    }
  }
}
