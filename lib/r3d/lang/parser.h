// The recursive-descent parser: source text -> Program (plain data, SourceLoc on every node).
// The same entry points feed the evaluator, a formatter and the editor.
#pragma once

#include "r3d/lang/ast.h"

#include <string>
#include <string_view>

namespace r3d::lang {

// Parses a whole file. Throws ParseError pointing at the offending token
// ("scene.scad:3:5: expected ';' before 'cube'").
Program parse(std::string_view text, const std::string& filename);

// Parses one expression (all of text).
ExprPtr parse_expression(std::string_view text, const std::string& filename);

// Parses `name = expression` (a -D override); the result is an assignment statement.
StmtPtr parse_assignment(std::string_view text, const std::string& filename);

}  // namespace r3d::lang
