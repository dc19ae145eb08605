// SIGINT, SIGTERM and --timeout for the commands that write files: one watcher thread waits
// for either and stops the process at once, leaving no temporary file and no partial output
// (io/atomic_file.h's abandon_output_files). See docs/security.md.
#pragma once

#include <optional>

namespace cli {

// Blocks SIGINT and SIGTERM in the calling thread and every thread started after it, so that
// only the watcher (or the editor's own) takes them. Call first thing in main().
void block_stop_signals();

// Starts the watcher: on SIGINT/SIGTERM it removes what was being written and ends the process
// by that signal; past timeout_seconds + grace_seconds it prints "error: timed out after S s"
// (JSON with json) and exits 1. The work itself stops at the timeout, at its next
// cancellation point (r3d::CancelToken, installed by main): the grace is for work that has
// none (an exact boolean on the Nef path). The run's own end must call
// r3d::keep_output_files() (then the watcher does nothing more).
void start_stop_watcher(std::optional<double> timeout_seconds, bool json, double grace_seconds = 0);

}  // namespace cli
