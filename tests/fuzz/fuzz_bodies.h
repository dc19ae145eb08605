// What each fuzz target does with one input, shared by the libFuzzer targets (fuzz_*.cpp) and
// the unit test that replays the inputs that once failed (tests/fuzz/regressions/).
// Each function returns normally for any input: a located r3d::Error is the expected outcome
// of bad input; anything else (a crash, a sanitizer report, a different exception, a broken
// round trip) is a bug.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace r3d::fuzz {

// Lexer and parser; every assignment's expression must print (to_source) and parse back to
// the same text.
void parse_one(const std::uint8_t* data, std::size_t size);

// Parser and evaluator, with a step budget, a small recursion limit and no library folders,
// so that no input can make it hang or exhaust memory.
void eval_one(const std::uint8_t* data, std::size_t size);

// The mesh readers through read_mesh: the first byte picks the format (STL, OFF, OBJ, PLY),
// the rest is the file.
void mesh_one(const std::uint8_t* data, std::size_t size);

// The exact booleans (csg/cgal) on small solids the bytes describe, by corefinement and by Nef
// polyhedra: their volumes must agree and obey the set identities (fuzz_csg_body.cpp).
void csg_one(const std::uint8_t* data, std::size_t size);

// A broken property, reported the way a sanitizer's finding is: on stderr, then abort, which
// libFuzzer saves as a crash and the unit tests report.
[[noreturn]] inline void bug(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

}  // namespace r3d::fuzz
