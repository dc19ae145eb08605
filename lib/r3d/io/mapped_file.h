// A file's bytes read-only in memory, mapped rather than copied: a mesh file of 80 MB is then
// neither zero-filled nor copied before its parsers (which run in parallel over it) start.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace r3d {

class MappedFile {
 public:
  // Throws IoError "cannot open the <what> file '<path>'" (or "cannot read") when it cannot.
  MappedFile(const std::string& path, const char* what);
  ~MappedFile();
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  std::string_view text() const { return {data_, size_}; }

 private:
  const char* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;     // else data_ is copy_'s (a file that cannot be mapped: a pipe)
  std::vector<char> copy_;
};

}  // namespace r3d
