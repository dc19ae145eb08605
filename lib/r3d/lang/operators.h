// OpenSCAD 2021.01's operator semantics on values (vector arithmetic, matrix products,
// lexicographic comparison). Undefined combinations give undef and a warning text.
#pragma once

#include "r3d/lang/value.h"

#include <string>

namespace r3d::lang {

// `warning` receives OpenSCAD's message ("undefined operation (number + string)") when the
// result is undef because the operands do not fit; it is left alone otherwise.
Value unary_op(Op op, const Value& a, std::string& warning);
Value binary_op(Op op, const Value& a, const Value& b, std::string& warning);

// The numbers a binary operator goes through, for EvalOptions::max_steps (counted up to a
// little past `cap`): a product of matrices rows x inner x columns, anything else its operands,
// nested lists all the way. (A unary operator costs Evaluator::step_through.)
std::uint64_t binary_cost(Op op, const Value& a, const Value& b, std::uint64_t cap);

}  // namespace r3d::lang
