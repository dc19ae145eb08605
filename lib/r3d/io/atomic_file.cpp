#include "r3d/io/atomic_file.h"

#include "r3d/core/error.h"

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <sys/stat.h>
#include <unistd.h>

namespace r3d {
namespace {

namespace fs = std::filesystem;

// The temporaries alive and the finished outputs of the run, for abandon_output_files().
// Never destroyed: a watcher thread may use it while the process exits.
struct Registry {
  std::mutex mutex;
  std::set<std::string> temporaries, finished;
};

Registry& registry() {
  static Registry* r = new Registry;
  return *r;
}

std::string system_error(const std::string& what, const std::string& path) {
  const int error = errno;
  return "cannot " + what + " '" + path + "': " + std::strerror(error);
}

// The file a chain of symbolic links at `path` ends at (which may not exist yet).
std::string link_target(const std::string& path) {
  fs::path p = path;
  std::error_code ec;
  for (int hops = 0; fs::is_symlink(p, ec); ++hops) {
    if (hops == 40) throw IoError("cannot write '" + path + "': too many levels of symbolic links");
    const fs::path next = fs::read_symlink(p, ec);
    if (ec) throw IoError("cannot write '" + path + "': " + ec.message());
    p = next.is_absolute() ? next : p.parent_path() / next;
  }
  return p.string();
}

// 12 letters or digits from the system's random source (71 bits: not guessable in advance).
std::string random_word() {
  static const char kChars[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789";
  std::random_device source;
  std::uniform_int_distribution<int> pick(0, int(sizeof kChars) - 2);
  std::string w(12, ' ');
  for (char& c : w) c = kChars[pick(source)];
  return w;
}

}  // namespace

TemporaryFile::TemporaryFile(const std::string& path, SymlinkAtPath symlink)
    : target_(symlink == SymlinkAtPath::follow ? link_target(path) : path) {
  const fs::path target(target_);
  // A regular file already there gives the new one its mode and owner (a 0600 file stays
  // private); otherwise the mode is 0666 less the umask, as for any new file.
  struct stat old {};
  const bool replaces = ::lstat(target_.c_str(), &old) == 0 && S_ISREG(old.st_mode);
  const mode_t mode = replaces ? (old.st_mode & 0777) : 0666;
  std::lock_guard lock(registry().mutex);  // created and registered as one step
  for (int attempt = 0; fd_ < 0; ++attempt) {
    temp_ = (target.parent_path() / ("." + target.filename().string() + ".tmp-" + random_word() +
                                     target.extension().string()))
                .string();
    fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, mode);
    if (fd_ < 0 && (errno != EEXIST || attempt == 100)) throw IoError(system_error("write", path));
  }
  if (replaces) {
    // Where permitted: another owner needs privileges, another group membership of it.
    if (::fchown(fd_, old.st_uid, old.st_gid) != 0 && ::fchown(fd_, uid_t(-1), old.st_gid) != 0) {
      // neither: the file stays the user's own, in their group
    }
    ::fchmod(fd_, mode);  // the bits the umask took off the created file
  }
  registry().temporaries.insert(temp_);
}

TemporaryFile::~TemporaryFile() {
  if (!committed_) {
    std::lock_guard lock(registry().mutex);
    ::unlink(temp_.c_str());
    registry().temporaries.erase(temp_);
  }
  ::close(fd_);
}

void TemporaryFile::commit() {
  // A writer that opens the file by its name must have written into the file made here; if
  // something else was put at that name meanwhile, it is not renamed into place.
  struct stat made {}, named {};
  if (::fstat(fd_, &made) != 0 || ::lstat(temp_.c_str(), &named) != 0 || made.st_dev != named.st_dev ||
      made.st_ino != named.st_ino)
    throw IoError("cannot write '" + target_ + "': its temporary file '" + temp_ + "' was replaced while being written");
  std::lock_guard lock(registry().mutex);
  if (::rename(temp_.c_str(), target_.c_str()) != 0) throw IoError(system_error("write", target_));
  registry().temporaries.erase(temp_);
  committed_ = true;
}

void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write,
                      SymlinkAtPath symlink) {
  TemporaryFile temp(path, symlink);
  write(temp.path());
  temp.commit();
}

void abandon_output_files() {
  Registry& r = registry();
  r.mutex.lock();  // held until the process ends: no rename after this
  for (const auto& p : r.temporaries) ::unlink(p.c_str());
  for (const auto& p : r.finished) ::unlink(p.c_str());
}

void remove_if_abandoned(const std::string& path) {
  std::lock_guard lock(registry().mutex);
  registry().finished.insert(path);
}

void keep_output_files() { registry().mutex.lock(); }

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

void write_text_atomically(const std::string& path, const std::string& text) {
  write_atomically(path, [&](const std::string& temp) {
    std::ofstream f(temp, std::ios::binary);
    f << text;
    f.close();
    if (!f) throw IoError("cannot write '" + path + "'");
  });
}

std::string read_text_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot open '" + path + "': " + std::strerror(errno));
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw IoError("cannot read '" + path + "'");
  return s.str();
}

}  // namespace r3d
