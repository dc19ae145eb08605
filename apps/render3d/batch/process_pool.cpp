#include "process_pool.h"

#include "r3d/core/error.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace cli::batch {
namespace {

struct Running {
  std::size_t index;
  pid_t pid;
  int fd;  // the read end of the child's stdout + stderr
  std::string output;
  std::chrono::steady_clock::time_point start;
};

Running start(const std::string& program, const std::vector<std::string>& args, std::size_t index) {
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) throw r3d::IoError(std::string("cannot make a pipe: ") + std::strerror(errno));
  std::vector<char*> argv;
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const auto start_time = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) throw r3d::IoError(std::string("cannot start a process: ") + std::strerror(errno));
  if (pid == 0) {
    // Only async-signal-safe calls until exec.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(128 + SIGTERM);
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);  // the parent blocks SIGINT/SIGTERM for its watcher
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) dup2(null, 0);
    dup2(fds[1], 1);
    dup2(fds[1], 2);
    execv(program.c_str(), argv.data());
    const char message[] = "render3d: error: cannot start the render process\n";
    ssize_t ignored = write(2, message, sizeof message - 1);
    (void)ignored;
    _exit(127);
  }
  close(fds[1]);
  return Running{index, pid, fds[0], {}, start_time};
}

int wait_exit_code(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

}  // namespace

void run_processes(const std::string& program, const std::vector<std::vector<std::string>>& args,
                   unsigned parallel, const std::function<void(const Finished&)>& on_finish) {
  if (parallel == 0) parallel = 1;
  std::vector<Running> running;
  std::size_t next = 0;
  while (next < args.size() || !running.empty()) {
    while (next < args.size() && running.size() < parallel) {
      running.push_back(start(program, args[next], next));
      ++next;
    }
    std::vector<pollfd> fds;
    for (const auto& r : running) fds.push_back(pollfd{r.fd, POLLIN, 0});
    if (poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      throw r3d::IoError(std::string("cannot wait for the render processes: ") + std::strerror(errno));
    }
    for (std::size_t i = fds.size(); i-- > 0;) {
      if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Running& r = running[i];
      char buffer[4096];
      const ssize_t n = read(r.fd, buffer, sizeof buffer);
      if (n > 0) {
        r.output.append(buffer, std::size_t(n));
        continue;
      }
      if (n < 0 && errno == EINTR) continue;
      // End of its output: the child is ending.
      close(r.fd);
      Finished f;
      f.index = r.index;
      f.exit_code = wait_exit_code(r.pid);
      f.output = std::move(r.output);
      f.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
      running.erase(running.begin() + std::ptrdiff_t(i));
      on_finish(f);
    }
  }
}

}  // namespace cli::batch
