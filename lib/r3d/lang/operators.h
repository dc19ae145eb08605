// OpenSCAD 2021.01's operator semantics on values (vector arithmetic, matrix products,
// lexicographic comparison). Undefined combinations give undef and a warning text.
#pragma once

#include "r3d/core/diagnostics.h"
#include "r3d/lang/value.h"

#include <string>

namespace r3d::lang {

// When the result is undef because the operands do not fit, OpenSCAD's message ("undefined
// operation (number + string)") is warned in diagnostics, without a place (the caller has it).
Value unary_op(Op op, const Value& a, Diagnostics& diagnostics);
Value binary_op(Op op, const Value& a, const Value& b, Diagnostics& diagnostics);

// The numbers a binary operator goes through, for EvalOptions::max_steps (counted up to a
// little past `cap`): a product of matrices rows x inner x columns, anything else its operands,
// nested lists all the way. (A unary operator costs Evaluator::step_through.)
std::uint64_t binary_cost(Op op, const Value& a, const Value& b, std::uint64_t cap);

}  // namespace r3d::lang
