// `render3d edit SCENE [--port N]`: the interactive editor, a web page served on 127.0.0.1.
#pragma once

#include <cstdint>
#include <string>

// CLI11's App, declared only: the header is slow to compile, so only the files that register
// options include it.
namespace CLI {
class App;
}

namespace editor {

struct EditArgs {
  std::string scene;
  int port = 8080;  // 0: any free port (the URL printed says which)
  // Each evaluation's bound (lang::EvalOptions::max_steps): a typing mistake such as a huge
  // loop ends in an error after a few seconds instead of hanging the editor. 0 = none.
  std::uint64_t max_steps = 50'000'000;
  // Each request's wall-clock deadline (tessellation, CSG, rendering included), seconds; 0 = none.
  double max_time = 5;
};

void add_edit_options(CLI::App& cmd, EditArgs& args);
// Serves until SIGINT/SIGTERM (gone within a second); returns the exit status. Throws r3d::Error subclasses.
int run_edit(const EditArgs& args);

}  // namespace editor
