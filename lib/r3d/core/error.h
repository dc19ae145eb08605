// Errors with source locations. Every failure a user can cause is one of these.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace r3d {

// A position in a source file; line and column are 1-based, 0 means unknown.
struct SourceLoc {
  std::string file;
  int line = 0;
  int column = 0;

  bool known() const { return !file.empty(); }
  // "file:line:col", "file:line", "file" or "" as far as known.
  std::string str() const;
};

// A note under an error or warning: "in module 'box' instantiated at a.scad:3:1". The place
// is kept apart from the words so that JSON diagnostics can give it as fields.
struct Note {
  std::string message;  // the words before the place: "in module 'box' instantiated"
  SourceLoc loc;        // the place the note points at; unknown for notes about no place
  std::string suffix;   // words after the place: " (3 nested calls)"

  Note(std::string message = {}, SourceLoc loc = {}, std::string suffix = {})
      : message(std::move(message)), loc(std::move(loc)), suffix(std::move(suffix)) {}
  Note(const char* message) : message(message) {}
  // What is printed after "note: ": message, " at " and the place when known, suffix.
  std::string text() const;
};

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message, SourceLoc loc = {}, std::vector<Note> notes = {});
  const SourceLoc& loc() const { return loc_; }
  const std::string& message() const { return message_; }
  const std::vector<Note>& notes() const { return notes_; }
  // The process exit status the CLI uses for this kind of error (SPEC §3).
  virtual int exit_code() const { return 1; }
  // The compiler-style text: "file:line:col: error: message" plus "note:" lines.
  std::string formatted() const;

 private:
  std::string message_;
  SourceLoc loc_;
  std::vector<Note> notes_;
};

// The scene text could not be parsed.
class ParseError : public Error { using Error::Error; };
// The scene parsed but could not be evaluated.
class EvalError : public Error { using Error::Error; };
// Geometry is invalid (a mesh that cannot be used, a failed boolean).
class GeometryError : public Error { using Error::Error; };

// A file could not be read or written.
class IoError : public Error {
 public:
  using Error::Error;
  int exit_code() const override { return 3; }
};

// The command line or an API argument is wrong.
class UsageError : public Error {
 public:
  using Error::Error;
  int exit_code() const override { return 2; }
};

}  // namespace r3d
