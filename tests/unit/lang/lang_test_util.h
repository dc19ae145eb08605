// Helpers for the scene-language tests: evaluate a snippet, collect echo output or the error.
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/csg/evaluate.h"
#include "r3d/lang/interpreter.h"

#include <string>

namespace r3d::test {

inline lang::EvalResult eval_scad(const std::string& src, const lang::EvalOptions& options = {},
                                  Diagnostics* diagnostics = nullptr) {
  Diagnostics local;
  return lang::evaluate_source(src, "test.scad", options, diagnostics ? *diagnostics : local);
}

// The snippet's parts, evaluated to meshes.
inline std::vector<csg::Part> parts_of(const std::string& src, Diagnostics* diagnostics = nullptr) {
  Diagnostics local;
  Diagnostics& d = diagnostics ? *diagnostics : local;
  return csg::evaluate(lang::evaluate_source(src, "test.scad", {}, d).root, d);
}

// The echo lines, each followed by '\n' (as OpenSCAD's .echo files).
inline std::string echo_of(const std::string& src, const lang::EvalOptions& options = {}) {
  std::string out;
  for (const auto& line : eval_scad(src, options).echo) out += line + "\n";
  return out;
}

// The formatted error ("test.scad:1:2: error: ..." and notes), or "" when there is none.
inline std::string error_of(const std::string& src, const lang::EvalOptions& options = {}) {
  try {
    eval_scad(src, options);
  } catch (const Error& e) {
    return e.formatted();
  }
  return "";
}

}  // namespace r3d::test
