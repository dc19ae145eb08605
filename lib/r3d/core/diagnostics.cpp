#include "r3d/core/diagnostics.h"

#include "r3d/core/printable.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <utility>

namespace r3d {
namespace {

nlohmann::ordered_json place(const SourceLoc& loc) {
  nlohmann::ordered_json j;
  j["file"] = loc.file.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(loc.file);
  j["line"] = loc.line;
  j["column"] = loc.column;
  return j;
}

}  // namespace

Diagnostic Diagnostic::from(const Error& e) {
  return {Severity::error, e.message(), e.loc(), e.notes()};
}

const char* Diagnostic::severity_name() const {
  static const char* names[] = {"note", "warning", "error"};
  return names[int(severity)];
}

std::string Diagnostic::formatted() const {
  std::string s = loc.known() ? printable(loc.str()) + ": " : "";
  s += severity_name();
  s += ": " + printable(message);
  for (const auto& n : notes) s += "\nnote: " + printable(n.text());
  return s;
}

std::string Diagnostic::json() const {
  nlohmann::ordered_json j = place(loc);
  j["severity"] = severity_name();
  j["message"] = message;
  j["notes"] = nlohmann::ordered_json::array();
  for (const auto& n : notes) {
    nlohmann::ordered_json o = place(n.loc);
    o["message"] = n.message + n.suffix;
    j["notes"].push_back(std::move(o));
  }
  // Invalid UTF-8 in a message (a file name, a string from the scene) is replaced, not thrown.
  return j.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void Diagnostics::warn(std::string message, SourceLoc loc, std::vector<Note> notes) {
  add({Diagnostic::Severity::warning, std::move(message), std::move(loc), std::move(notes)});
}

void Diagnostics::add(Diagnostic d) {
  std::lock_guard lock(mutex_);
  items_.push_back(std::move(d));
  count_.store(items_.size(), std::memory_order_release);
}

std::vector<Diagnostic> Diagnostics::all() const {
  std::lock_guard lock(mutex_);
  return items_;
}

std::vector<Diagnostic> Diagnostics::take() {
  std::lock_guard lock(mutex_);
  count_.store(0, std::memory_order_release);
  return std::exchange(items_, {});
}

std::size_t Diagnostics::count() const { return count_.load(std::memory_order_acquire); }

std::size_t Diagnostics::warnings() const {
  std::lock_guard lock(mutex_);
  return std::size_t(std::count_if(items_.begin(), items_.end(),
                                   [](const Diagnostic& d) { return d.severity == Diagnostic::Severity::warning; }));
}

}  // namespace r3d
