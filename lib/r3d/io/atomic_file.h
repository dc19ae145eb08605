// Output files appear whole or not at all: written under a temporary name in the same
// folder, renamed into place on success, removed on failure (SPEC §3). See docs/security.md.
#pragma once

#include <functional>
#include <string>

namespace r3d {

// What write_atomically does when `path` is a symbolic link.
enum class SymlinkAtPath {
  replace,  // the link is replaced by the new file (outputs: a link planted there is not followed)
  follow,   // the file it points to is replaced and the link kept (the editor's Save)
};

// Calls write(temp_path) and renames temp_path to path when it returns; on an exception the
// temporary file is removed and the exception propagates. The temporary is created by
// TemporaryFile (below); a file already at path keeps its mode and, where permitted, its
// owner. Throws IoError when the temporary cannot be made or the rename fails.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write,
                      SymlinkAtPath symlink = SymlinkAtPath::replace);

// Writes text to path through write_atomically; IoError when it cannot be written.
void write_text_atomically(const std::string& path, const std::string& text);

// A new, empty temporary file for an output `path`: in the same folder (so the rename is
// atomic), with the same extension (writers that choose the format by the name still can), an
// unpredictable name, created O_CREAT|O_EXCL|O_NOFOLLOW so that nothing planted there (a
// symbolic link) is ever followed. Removed by the destructor unless commit() renamed it.
// While it exists, abandon_output_files() removes it.
class TemporaryFile {
 public:
  explicit TemporaryFile(const std::string& path, SymlinkAtPath symlink = SymlinkAtPath::replace);
  ~TemporaryFile();
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;

  const std::string& path() const { return temp_; }
  // Renames the temporary over the target, after checking that its name still holds the file
  // created (not something put in its place). Throws IoError; the temporary is then removed.
  void commit();

 private:
  std::string target_, temp_;
  int fd_ = -1;  // kept open to know the file created
  bool committed_ = false;
};

// For a process stopped from outside (a signal, a timeout), from any thread: waits for a
// rename in progress, removes every TemporaryFile still open and every file given to
// remove_if_abandoned(), and leaves every later commit() blocked until the process exits.
void abandon_output_files();
// A finished output that abandon_output_files() removes too (the outputs of one run appear
// all or none).
void remove_if_abandoned(const std::string& path);
// The run is complete: a later abandon_output_files() waits forever instead of removing.
void keep_output_files();

// The file name's extension in lower case, with its dot (".stl"), or "".
std::string lower_extension(const std::string& path);

// Reads a whole file; IoError when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace r3d
