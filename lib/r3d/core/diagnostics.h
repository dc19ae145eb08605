// Warnings and notes collected while loading a scene; the CLI prints them (or JSON).
#pragma once

#include "r3d/core/error.h"

#include <atomic>
#include <mutex>
#include <string>
#include <vector>

namespace r3d {

struct Diagnostic {
  enum class Severity { note, warning, error };
  Severity severity = Severity::warning;
  std::string message;
  SourceLoc loc;
  std::vector<Note> notes;

  // An error as a diagnostic (severity error, same message, place and notes).
  static Diagnostic from(const Error& e);
  // "note", "warning" or "error".
  const char* severity_name() const;
  // "file:line:col: warning: message" plus "note:" lines.
  std::string formatted() const;
  // One line of JSON (no newline): {"file","line","column","severity","message","notes":[
  // {"file","line","column","message"}]}; file is null and line/column 0 when unknown.
  std::string json() const;
};

class Diagnostics {
 public:
  void warn(std::string message, SourceLoc loc = {}, std::vector<Note> notes = {});
  void add(Diagnostic d);
  std::vector<Diagnostic> all() const;
  // All of them, leaving none: for a caller that passes them on with their place.
  std::vector<Diagnostic> take();
  std::size_t count() const;  // without taking the lock (cheap for a hot path that rarely warns)
  std::size_t warnings() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Diagnostic> items_;
  std::atomic<std::size_t> count_{0};  // items_.size()
};

}  // namespace r3d
