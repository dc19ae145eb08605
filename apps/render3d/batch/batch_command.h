// `render3d batch`: many renders from a job list (or the frames of an animation) on a pool of
// render3d processes, with OUT/results.jsonl and resumption (docs/batch.md).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace cli::batch {

struct BatchArgs {
  std::string input;         // the job file, or the scene with --animate
  std::string out_dir;       // -o OUT
  unsigned jobs = 0;         // --jobs N: processes at once (0 = one per core)
  int animate = 0;           // --animate N: N frames of $t
  std::string assemble;      // --assemble F.gif|F.png: the frames as one animation (in OUT)
  double fps = 10;           // --fps for --assemble
  bool force = false;        // --force: render every job, up to date or not
  bool quiet = false;        // -q: no progress bar, no summary
  std::vector<std::string> render_options;  // with --animate: options for every frame
};

void add_batch_options(CLI::App& cmd, BatchArgs& args);
// Exit code: 0 when every job rendered (or was up to date), 1 when any failed.
int run_batch(const BatchArgs& args);

}  // namespace cli::batch
