#include "r3d/core/error.h"

#include "r3d/core/printable.h"

namespace r3d {

std::string SourceLoc::str() const {
  std::string s = file;
  if (line > 0) s.append(1, ':').append(std::to_string(line));
  if (line > 0 && column > 0) s.append(1, ':').append(std::to_string(column));
  return s;
}

std::string printable(const std::string& text) {
  static const char* hex = "0123456789abcdef";
  std::string out;
  out.reserve(text.size());
  for (const char ch : text) {
    const unsigned char c = static_cast<unsigned char>(ch);
    if (c >= 0x20 && c != 0x7f) out += ch;
    else out.append("\\x").append(1, hex[c >> 4]).append(1, hex[c & 15]);
  }
  return out;
}

std::string Note::text() const {
  return loc.known() ? message + " at " + loc.str() + suffix : message + suffix;
}

Error::Error(const std::string& message, SourceLoc loc, std::vector<Note> notes)
    : std::runtime_error(loc.known() ? loc.str() + ": " + message : message),
      message_(message),
      loc_(std::move(loc)),
      notes_(std::move(notes)) {}

std::string Error::formatted() const {
  std::string s = loc_.known() ? printable(loc_.str()) + ": error: " : "error: ";
  s += printable(message_);
  for (const auto& n : notes_) s += "\nnote: " + printable(n.text());
  return s;
}

}  // namespace r3d
