// Text of messages for a terminal.
#pragma once

#include <string>

namespace r3d {

// Control bytes (NUL, ESC, newlines, DEL...) as \xNN, so that a name or word taken from a file
// can neither cut a message short nor drive the terminal. Other bytes (UTF-8) stay.
std::string printable(const std::string& text);

}  // namespace r3d
