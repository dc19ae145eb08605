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

}  // namespace r3d::lang
