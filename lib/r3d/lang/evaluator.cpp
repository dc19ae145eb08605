// The evaluator's frame: global scope, errors with the call trace, files, include/use, the
// stack guard, and the helpers builtins use.
#include "r3d/lang/evaluator.h"

#include "r3d/core/cancel.h"
#include "r3d/lang/library_folder.h"
#include "r3d/lang/parser.h"
#include "r3d/lang/solid_modules.h"

#include <pthread.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace r3d::lang {
namespace fs = std::filesystem;

namespace {

// Unseeded rands() are deterministic too (SPEC: same input, same output).
constexpr unsigned kDefaultSeed = 0x5eed;
// Stack left free below the guard for the work between two checks and for throwing.
constexpr std::size_t kStackMargin = std::size_t(512) << 10;

std::vector<std::string> split_path_list(const char* s) {
  std::vector<std::string> out;
  if (!s) return out;
  std::string cur;
  for (const char* p = s;; ++p) {
    if (*p == ':' || *p == '\0') {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
      if (*p == '\0') break;
    } else {
      cur += *p;
    }
  }
  return out;
}

}  // namespace

Evaluator::Evaluator(const EvalOptions& options, Diagnostics& diagnostics)
    : options_(options), diag_(diagnostics), rng_(kDefaultSeed) {
  materials_.push_back(Material{});
  global_ = std::make_shared<Scope>();
  global_->set("PI", Value::number(kPi));
  global_->set("$fn", Value::number(0));
  global_->set("$fa", Value::number(12));
  global_->set("$fs", Value::number(2));
  global_->set("$t", Value::number(options.time));
  global_->set("$preview", Value::boolean(options.preview));
  auto vec3v = [](double x, double y, double z) {
    return Value::vector({Value::number(x), Value::number(y), Value::number(z)});
  };
  // The viewport variables of OpenSCAD's command line.
  global_->set("$vpr", vec3v(0, 0, 0));
  global_->set("$vpt", vec3v(0, 0, 0));
  global_->set("$vpd", Value::number(500));
  global_->set("$vpf", Value::number(22.5));

  pthread_attr_t attr;
  if (pthread_getattr_np(pthread_self(), &attr) == 0) {
    void* addr = nullptr;
    std::size_t size = 0;
    if (pthread_attr_getstack(&attr, &addr, &size) == 0 && size > 2 * kStackMargin)
      stack_limit_ = static_cast<const char*>(addr) + kStackMargin;
    pthread_attr_destroy(&attr);
  }
}

Evaluator::~Evaluator() {
  // Break closure cycles (scope -> variable -> function value -> scope).
  for (auto& w : captured_)
    if (auto s = w.lock()) s->clear();
  for (auto& [path, lib] : libraries_)
    if (lib->scope) lib->scope->clear();
}

EvalResult Evaluator::run(std::shared_ptr<const Program> main) {
  keep_.push_back(main);
  main_statements_ = &main->statements;
  for (const auto& d : options_.defines) defines_.push_back(parse_assignment(d, "<command line>"));

  auto top = std::make_shared<Scope>();
  top->lexical = global_;
  top->dynamic = global_.get();
  std::vector<csg::NodePtr> out;
  run_block(main->statements, top, out);
  csg::NodePtr root = root_override_ ? root_override_ : group_of(std::move(out), SourceLoc{main->file}, "root");
  if (!root) root = csg::make(csg::Op::group, {}, SourceLoc{main->file}, "root");
  if (root_override_) result_.top_level = {{root_override_->loc, root_override_->name, root_override_}};
  result_.root = std::move(root);
  top->clear();
  return std::move(result_);
}

void Evaluator::check_stack(const SourceLoc& loc) {
  char probe;
  if (stack_limit_ && &probe < stack_limit_)
    fail("recursion too deep: the evaluation stack is exhausted", loc);
}

void Evaluator::over_budget(const SourceLoc& loc) {
  fail("evaluation stopped after " + std::to_string(options_.max_steps) +
           " steps (EvalOptions::max_steps; an endless loop?)", loc);
}

void Evaluator::check_cancel(const SourceLoc& loc) {
  until_cancel_check_ = 4096;
  try {
    check_cancelled();
  } catch (const CancelledError& e) {
    throw CancelledError(e.message(), loc);  // where the evaluation was: the likely culprit
  }
}

void Evaluator::charge_triangles(const SourceLoc& loc, const char* what, std::uint64_t triangles) {
  if (!options_.max_steps || triangles <= steps_left()) return step(loc, triangles);
  fail(std::string(what) + "() would make " + std::to_string(triangles) +
           " triangles, more than the evaluation's budget allows (" + std::to_string(steps_left()) +
           " steps left of EvalOptions::max_steps; lower $fn or raise the budget)",
       loc);
}

void Evaluator::step_exact_csg(const csg::Node& root, const SourceLoc& loc) {
  if (options_.max_steps) step(loc, 1000 * triangles_in(root));
}

std::uint64_t Evaluator::triangles_in(const csg::Node& root) {
  std::uint64_t triangles = 0;
  std::vector<const csg::Node*> todo{&root};
  while (!todo.empty()) {
    const csg::Node* n = todo.back();
    todo.pop_back();
    if (n->mesh) triangles += n->mesh->triangles.size();
    for (const auto& c : n->children) todo.push_back(c.get());
  }
  return triangles;
}

void Evaluator::push_frame(const char* kind, const std::string& name, const SourceLoc& loc) {
  stack_.push_back(Frame{kind, name, loc});
}

std::vector<Note> Evaluator::trace_notes() const {
  // Innermost call first; runs of the same call (recursion) are folded into one note.
  std::vector<Note> notes;
  for (std::size_t i = stack_.size(); i-- > 0;) {
    const Frame& f = stack_[i];
    std::size_t j = i;
    while (j > 0 && stack_[j - 1].name == f.name && stack_[j - 1].loc.line == f.loc.line &&
           stack_[j - 1].loc.column == f.loc.column && stack_[j - 1].loc.file == f.loc.file)
      --j;
    const std::size_t times = i - j + 1;
    const char* verb = std::string(f.kind) == "module" ? "instantiated" : "called";
    notes.emplace_back("in " + std::string(f.kind) + " '" + f.name + "' " + verb, f.loc,
                       times > 1 ? " (" + std::to_string(times) + " nested calls)" : "");
    i = j;
  }
  constexpr std::size_t kShown = 10;
  if (notes.size() > kShown + 2) {
    const std::size_t hidden = notes.size() - kShown - 1;
    Note last = notes.back();
    notes.resize(kShown);
    notes.push_back("... " + std::to_string(hidden) + " more ...");
    notes.push_back(std::move(last));
  }
  return notes;
}

void Evaluator::fail(const std::string& msg, const SourceLoc& loc, std::vector<Note> notes) {
  for (auto& n : trace_notes()) notes.push_back(std::move(n));
  throw EvalError(msg, loc, std::move(notes));
}

void Evaluator::warn(const std::string& msg, const SourceLoc& loc) {
  // The same warning at the same place (a loop) is reported once.
  const std::string key = loc.str() + "\n" + msg;
  if (warned_[key]++ > 0) return;
  diag_.warn(msg, loc, stack_.empty() ? std::vector<Note>{} : trace_notes());
}

void Evaluator::echo(const std::string& line) {
  result_.echo.push_back(line);
  if (options_.on_echo) options_.on_echo(line);
}

void Evaluator::set_camera(const Camera& c, const SourceLoc& loc) {
  if (result_.camera) warn("camera() is given more than once; the last one is used", loc);
  result_.camera = c;
}

namespace {

// Whether path lies inside folder, links resolved in both (a link in the folder pointing
// out is outside).
bool inside_folder(const fs::path& path, const fs::path& folder) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  if (ec) return false;
  const fs::path f = fs::weakly_canonical(folder, ec);
  if (ec) return false;
  auto pi = p.begin();
  for (auto fi = f.begin(); fi != f.end(); ++fi, ++pi) {
    if (fi->empty() && std::next(fi) == f.end()) break;  // a trailing separator
    if (pi == p.end() || *pi != *fi) return false;
  }
  return true;
}

}  // namespace

std::string Evaluator::data_file(const std::string& name, const SourceLoc& from) {
  std::string path = data_file_path(name, from);
  if (!options_.confine_to.empty() && !inside_folder(path, options_.confine_to))
    throw IoError("cannot read '" + path + "': outside the scene's folder " + options_.confine_to +
                      " (the editor reads no other files)",
                  from);
  note_file(path);
  return path;
}

std::string Evaluator::resolve_path(const std::string& name, const SourceLoc& from) const {
  const fs::path p(name);
  std::vector<fs::path> libraries;  // searched after the including file's own folder
  if (options_.use_openscadpath)
    for (const auto& d : split_path_list(std::getenv("OPENSCADPATH"))) libraries.push_back(d);
  for (const auto& d : options_.library_paths) libraries.push_back(d);
  if (options_.use_standard_library && !standard_library_folder().empty())
    libraries.push_back(standard_library_folder());
  if (options_.use_system_libraries) {
    if (const char* home = std::getenv("HOME")) libraries.push_back(fs::path(home) / ".local/share/OpenSCAD/libraries");
    libraries.push_back("/usr/share/openscad/libraries");
  }
  std::vector<fs::path> candidates;
  if (p.is_absolute()) {
    candidates.push_back(p);
  } else {
    candidates.push_back(fs::path(from.file).parent_path() / p);
    for (const auto& d : libraries) candidates.push_back(d / p);
  }
  // Confined (EvalOptions::confine_to): only files inside that folder or a library folder.
  auto allowed = [&](const fs::path& c) {
    if (options_.confine_to.empty() || inside_folder(c, options_.confine_to)) return true;
    return std::any_of(libraries.begin(), libraries.end(), [&](const fs::path& d) { return inside_folder(c, d); });
  };
  for (const auto& c : candidates) {
    std::error_code ec;
    if (!fs::is_regular_file(c, ec)) continue;
    if (!allowed(c))
      throw IoError("cannot read '" + c.lexically_normal().string() + "': outside the scene's folder " +
                        options_.confine_to + " and the library folders (the editor reads no other files)",
                    from);
    return c.lexically_normal().string();
  }
  throw IoError("cannot find '" + name + "' (searched next to " +
                    (from.file.empty() ? std::string("the scene") : from.file) +
                    ", OPENSCADPATH and the library folders)",
                from);
}

std::shared_ptr<const Program> Evaluator::load_file(const std::string& path, const SourceLoc& from) {
  if (auto it = files_.find(path); it != files_.end()) return it->second;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "'", from);
  std::stringstream ss;
  ss << in.rdbuf();
  std::shared_ptr<const Program> prog;
  try {
    prog = std::make_shared<const Program>(parse(ss.str(), path));
  } catch (const ParseError& e) {
    std::vector<Note> notes = e.notes();
    notes.emplace_back("in the file included", from);
    throw ParseError(e.message(), e.loc(), std::move(notes));
  }
  files_.emplace(path, prog);
  note_file(path);
  return prog;
}

void Evaluator::note_file(const std::string& path) {
  if (std::find(result_.files.begin(), result_.files.end(), path) == result_.files.end())
    result_.files.push_back(path);
}

const Library* Evaluator::load_library(const Stmt& st) {
  const std::string path = resolve_path(st.text, st.loc);
  if (auto it = libraries_.find(path); it != libraries_.end()) return it->second.get();
  auto prog = load_file(path, st.loc);
  auto lib = std::make_unique<Library>();
  Library* raw = lib.get();
  lib->path = path;
  lib->scope = std::make_shared<Scope>();
  lib->scope->lexical = global_;
  lib->scope->dynamic = global_.get();
  // Registered before it is prepared, so files that use each other terminate.
  FlatBlock empty_block;
  lib->block = &empty_block;
  libraries_.emplace(path, std::move(lib));
  const FlatBlock& fb = flat(prog->statements);
  raw->block = &fb;
  raw->scope->block = &fb;
  // A used file's top-level variables are visible to its own modules and functions; its
  // module instantiations are ignored (OpenSCAD's `use`).
  for (const Stmt* a : fb.assignments) {
    Value v = eval(*a->expr, raw->scope);
    raw->scope->set(a->text, std::move(v));
  }
  return raw;
}

// ---- builtin helpers ----

std::vector<Value> bind_args(Evaluator& ev, const CallArgs& args, std::initializer_list<const char*> positional,
                             std::initializer_list<const char*> named) {
  std::vector<const char*> names(positional);
  names.insert(names.end(), named.begin(), named.end());
  std::vector<Value> out(names.size());
  std::vector<bool> by_name(names.size(), false);
  std::size_t pos = 0;
  for (const CallArg& a : args.list) {
    if (a.name.empty()) {
      if (pos < positional.size() && !by_name[pos]) out[pos] = a.value;
      ++pos;
      continue;
    }
    std::size_t i = 0;
    while (i < names.size() && a.name != names[i]) ++i;
    if (i < names.size()) {
      out[i] = a.value;
      by_name[i] = true;
    } else if (a.name[0] != '$') {
      ev.warn(args.name + "() has no parameter '" + a.name + "'", a.loc);
    }
  }
  if (pos > positional.size()) ev.warn("too many arguments to " + args.name + "()", args.loc);
  return out;
}

void FunctionCall::warn(const std::string& msg) const { ev.warn(msg, args.loc); }

Value ModuleCall::special(const std::string& name) const { return ev.special(name, *frame); }

Resolution ModuleCall::resolution() const {
  Resolution r;
  auto num = [&](const char* name, double def) {
    Value v = special(name);
    return v.is_number() ? v.as_number() : def;
  };
  r.fn = num("$fn", 0);
  r.fa = num("$fa", 0);
  r.fs = num("$fs", 0);
  constexpr double kMin = 0.01;
  if (r.fs < kMin) {
    warn("$fs too small - clamping to 0.010000");
    r.fs = kMin;
  }
  if (r.fa < kMin) {
    warn("$fa too small - clamping to 0.010000");
    r.fa = kMin;
  }
  // Whatever the options: no model wants more, and past 2^31 the count would not even fit
  // an int (OpenSCAD's conversion is undefined there; here it was a run out of memory).
  constexpr int kMostFragments = 10'000'000;
  if (r.fn > kMostFragments)
    fail("$fn = " + Value::number(r.fn).to_echo() + " is more fragments per circle than render3d makes (at most " +
         std::to_string(kMostFragments) + ")");
  if (const int limit = ev.options_.max_fragments) {
    const double most = r.fn > 0 ? r.fn : 360.0 / r.fa;
    if (std::isfinite(most) && most > limit)
      fail("$fn/$fa allow up to " + Value::number(most).to_echo() + " fragments per circle; the limit is " +
           std::to_string(limit) + " (EvalOptions::max_fragments)");
  }
  return r;
}

std::vector<csg::NodePtr> ModuleCall::children() const { return ev.children_in(stmt, caller, frame.get()); }

std::string Evaluator::mesh_key(const std::string& name, std::initializer_list<double> params) {
  std::string k = name;
  char buf[32];
  for (double x : params) {
    std::snprintf(buf, sizeof buf, ",%a", x);  // hexadecimal: exact
    k += buf;
  }
  return k;
}

void ModuleCall::warn_if_children() const {
  if (has_children()) warn(name() + "() takes no children; they are ignored (is a ';' missing?)");
}

void ModuleCall::warn(const std::string& msg) const { ev.warn(msg, stmt.loc); }

void ModuleCall::fail(const std::string& msg) const { ev.fail(msg, stmt.loc); }

}  // namespace r3d::lang
