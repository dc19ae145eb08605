#include "r3d/io/mapped_file.h"

#include "r3d/core/error.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>


namespace r3d {
namespace {

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

MappedFile::MappedFile(const std::string& path, const char* what) {
  const Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) throw IoError(std::string("cannot open the ") + what + " file '" + path + "'", SourceLoc{path});
  struct stat st {};
  if (::fstat(f.fd, &st) == 0 && S_ISREG(st.st_mode)) {
    size_ = std::size_t(st.st_size);
    if (size_ == 0) return;
    // MAP_POPULATE: the page tables filled in one go, not page by page as the parsers fault.
    void* p = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE | MAP_POPULATE, f.fd, 0);
    if (p != MAP_FAILED) {
      data_ = static_cast<const char*>(p);
      mapped_ = true;
      return;
    }
  }
  // Not a regular file, or it would not map: read it as it comes.
  char buffer[1 << 16];
  for (ssize_t n; (n = ::read(f.fd, buffer, sizeof buffer)) != 0;) {
    if (n < 0) throw IoError(std::string("cannot read the ") + what + " file '" + path + "'", SourceLoc{path});
    copy_.insert(copy_.end(), buffer, buffer + n);
  }
  data_ = copy_.data();
  size_ = copy_.size();
}

MappedFile::~MappedFile() {
  if (mapped_) ::munmap(const_cast<char*>(data_), size_);
}

}  // namespace r3d
