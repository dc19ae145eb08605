// Numbers printed exactly as OpenSCAD 2021.01 prints them (echo, str): six significant digits,
// ties rounded away from zero, exponent form outside [1e-5, 1e6), no trailing zeros
// ("1e+6", "0.00001", "1.23457e+11", "inf", "nan", "-0" printed as "0").
#pragma once

#include <string>

namespace r3d::lang {

std::string format_number(double v);

}  // namespace r3d::lang
