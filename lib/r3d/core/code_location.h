// Where the binary holding render3d's code lives: the program, the shared library or the
// Python extension module. Plugins, the standard library's .scad files and the Python
// wheel's fonts are found next to it.
#pragma once

#include <filesystem>

namespace r3d {

// The folder of that binary (found with dladdr), or an empty path when it is unknown.
std::filesystem::path code_folder();

}  // namespace r3d
