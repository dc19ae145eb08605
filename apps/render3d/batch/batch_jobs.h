// The jobs of `render3d batch`: JSON lines, one job a line, each turned into the words of a
// `render3d render` run (docs/batch.md).
#pragma once

#include <string>
#include <vector>

namespace cli::batch {

struct Job {
  int line = 0;             // in the job file; 0 for --animate frames
  std::string scene;        // as the run opens it: relative to the job file's folder, as given
  std::string output;       // as the job names it, relative to OUT
  std::string output_path;  // OUT/output
  // The render options as command-line words ("--imgsize=320,240", "-D", "teeth=20", ...).
  std::vector<std::string> args;
  bool sets_threads = false;  // the job gives "threads" (else the batch shares the cores out)
  // What the job asks for, as canonical text (sorted keys): part of its inputs' hash.
  std::string request;
  // Set when the line cannot be a job (bad JSON, wrong types): one JSON diagnostic at its
  // place; the job fails with it and the others run.
  std::string error;
};

// Throws IoError when the file cannot be read and UsageError when two jobs write one output.
std::vector<Job> read_job_file(const std::string& path, const std::string& out_dir);

// Frames i = 0..frames-1 of `scene` at $t = i / frames, written as OUT/frame00000.png, ...;
// extra_args are render options for every frame.
std::vector<Job> animation_jobs(const std::string& scene, int frames, const std::string& out_dir,
                                const std::vector<std::string>& extra_args);

}  // namespace cli::batch
