#include "r3d/core/diagnostics.h"

namespace r3d {

std::string Diagnostic::formatted() const {
  static const char* names[] = {"note", "warning", "error"};
  std::string s = loc.known() ? loc.str() + ": " : "";
  s += names[int(severity)];
  s += ": " + message;
  for (const auto& n : notes) s += "\nnote: " + n;
  return s;
}

void Diagnostics::warn(std::string message, SourceLoc loc, std::vector<std::string> notes) {
  add({Diagnostic::Severity::warning, std::move(message), std::move(loc), std::move(notes)});
}

void Diagnostics::add(Diagnostic d) {
  std::lock_guard lock(mutex_);
  items_.push_back(std::move(d));
}

std::vector<Diagnostic> Diagnostics::all() const {
  std::lock_guard lock(mutex_);
  return items_;
}

std::size_t Diagnostics::count() const {
  std::lock_guard lock(mutex_);
  return items_.size();
}

}  // namespace r3d
