// Warnings and notes collected while loading a scene; the CLI prints them (or JSON).
#pragma once

#include "r3d/core/error.h"

#include <mutex>
#include <string>
#include <vector>

namespace r3d {

struct Diagnostic {
  enum class Severity { note, warning, error };
  Severity severity = Severity::warning;
  std::string message;
  SourceLoc loc;
  std::vector<std::string> notes;

  // "file:line:col: warning: message" plus "note:" lines.
  std::string formatted() const;
};

class Diagnostics {
 public:
  void warn(std::string message, SourceLoc loc = {}, std::vector<std::string> notes = {});
  void add(Diagnostic d);
  std::vector<Diagnostic> all() const;
  std::size_t count() const;

 private:
  mutable std::mutex mutex_;
  std::vector<Diagnostic> items_;
};

}  // namespace r3d
