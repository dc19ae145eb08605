// Output files appear whole or not at all: written under a temporary name in the same
// folder, renamed into place on success, removed on failure (SPEC §3).
#pragma once

#include <functional>
#include <string>

namespace r3d {

// Calls write(temp_path) and renames temp_path to path when it returns; on an exception the
// temporary file is removed and the exception propagates. Throws IoError when the rename fails.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write);

// The temporary name write_atomically uses for path (same folder, same extension).
std::string temporary_path_for(const std::string& path);
// Renames temp to path; on failure removes temp and throws IoError.
void commit_temporary(const std::string& temp, const std::string& path);

// The file name's extension in lower case, with its dot (".stl"), or "".
std::string lower_extension(const std::string& path);

// Reads a whole file; IoError when it cannot be read.
std::string read_text_file(const std::string& path);

}  // namespace r3d
