// Runs programs as child processes, a few at a time, collecting what each prints (stdout and
// stderr together). A child whose parent dies is stopped with SIGTERM (no orphan renders).
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace cli::batch {

struct Finished {
  std::size_t index = 0;  // into the argument lists
  int exit_code = 0;      // 128 + N when ended by signal N
  std::string output;     // what it printed
  double seconds = 0;     // wall clock
};

// Runs `program` once with each argument list (argv[1...]), at most `parallel` at once, in
// order of index; calls on_finish on this thread as each ends.
void run_processes(const std::string& program, const std::vector<std::vector<std::string>>& args,
                   unsigned parallel, const std::function<void(const Finished&)>& on_finish);

}  // namespace cli::batch
