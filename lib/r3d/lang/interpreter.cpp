// Public entry points. Evaluation runs on a thread of its own with a large stack, so deep
// (but legal) recursion works; the evaluator's stack guard turns deeper recursion into an
// EvalError instead of a crash.
#include "r3d/lang/interpreter.h"

#include "r3d/core/cancel.h"
#include "r3d/lang/evaluator.h"
#include "r3d/lang/parser.h"

#include <pthread.h>

#include <exception>
#include <fstream>
#include <functional>
#include <sstream>

namespace r3d::lang {

void run_with_stack(std::size_t stack_size, const std::function<void()>& f) {
  struct Job {
    const std::function<void()>* f;
    std::exception_ptr error;
    const CancelToken* token;  // the caller's holds on the new thread too
  } job{&f, nullptr, current_cancel_token()};
  auto entry = [](void* p) -> void* {
    auto* j = static_cast<Job*>(p);
    const CancelScope scope(j->token);
    try {
      (*j->f)();
    } catch (...) {
      j->error = std::current_exception();
    }
    return nullptr;
  };
  pthread_attr_t attr;
  pthread_t thread;
  bool started = false;
  if (pthread_attr_init(&attr) == 0) {
    if (pthread_attr_setstacksize(&attr, stack_size) == 0)
      started = pthread_create(&thread, &attr, entry, &job) == 0;
    pthread_attr_destroy(&attr);
  }
  if (!started) {
    f();
    return;
  }
  pthread_join(thread, nullptr);
  if (job.error) std::rethrow_exception(job.error);
}

EvalResult evaluate_source(const std::string& text, const std::string& filename, const EvalOptions& options,
                           Diagnostics& diagnostics) {
  EvalResult result;
  run_with_stack(options.stack_size, [&] {
    auto prog = std::make_shared<const Program>(parse(text, filename));
    Evaluator ev(options, diagnostics);
    result = ev.run(std::move(prog));
  });
  return result;
}

EvalResult evaluate_file(const std::string& path, const EvalOptions& options, Diagnostics& diagnostics) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "'", SourceLoc{path});
  std::stringstream ss;
  ss << in.rdbuf();
  EvalResult result = evaluate_source(ss.str(), path, options, diagnostics);
  result.files.insert(result.files.begin(), path);
  return result;
}

}  // namespace r3d::lang
