// The tree-walking evaluator (internal to lang/): expressions -> values, statements -> CSG nodes.
// Modules are macros: each instantiation evaluates the module body afresh, with a depth limit.
#pragma once

#include "r3d/lang/interpreter.h"
#include "r3d/lang/scope.h"
#include "r3d/lang/utf8.h"
#include "r3d/modeling/primitives.h"
#include "r3d/scene/material.h"

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

namespace r3d::lang {

struct CallArg {
  std::string name;  // empty for a positional argument
  Value value;
  SourceLoc loc;
};

struct CallArgs {
  std::vector<CallArg> list;
  SourceLoc loc;     // the call
  std::string name;  // the called function or module
};

class Evaluator;

// The deepest list the evaluator makes (Value::depth).
inline constexpr std::uint32_t kMaxListDepth = 10000;

// Binds arguments to parameter names as OpenSCAD's builtins do: positional arguments fill
// `positional` in order, named ones match `positional` or `named` (named win). The result has
// one value per name, positional first. Unknown names are warned about ($-names are not).
std::vector<Value> bind_args(Evaluator& ev, const CallArgs& args, std::initializer_list<const char*> positional,
                             std::initializer_list<const char*> named = {});

// What a builtin function sees of its call.
struct FunctionCall {
  Evaluator& ev;
  const CallArgs& args;
  const ScopePtr& scope;  // the caller's scope
  std::size_t size() const { return args.list.size(); }
  const Value& arg(std::size_t i) const { return args.list[i].value; }
  void warn(const std::string& msg) const;
};

// What a builtin module sees of its instantiation.
struct ModuleCall {
  Evaluator& ev;
  const Stmt& stmt;
  const CallArgs& args;
  ScopePtr caller;  // the scope the instantiation is written in
  ScopePtr frame;   // holds the $-arguments (the caller itself when there are none)

  const SourceLoc& loc() const { return stmt.loc; }
  const std::string& name() const { return stmt.text; }
  std::vector<Value> bind(std::initializer_list<const char*> positional,
                          std::initializer_list<const char*> named = {}) const {
    return bind_args(ev, args, positional, named);
  }
  // A $variable as the instantiation sees it.
  Value special(const std::string& name) const;
  // $fn, $fa, $fs ($fa and $fs clamped to 0.01 with a warning, as OpenSCAD).
  Resolution resolution() const;
  // Evaluates the children (in the caller's scope, seeing this call's $-arguments).
  std::vector<csg::NodePtr> children() const;
  bool has_children() const { return !stmt.body.empty(); }
  // For modules that take none: a warning when children were written (they are ignored).
  void warn_if_children() const;
  void warn(const std::string& msg) const;
  [[noreturn]] void fail(const std::string& msg) const;
};

using BuiltinFunction = Value (*)(FunctionCall&);
using BuiltinModule = csg::NodePtr (*)(ModuleCall&);

struct Builtins {
  std::unordered_map<std::string, BuiltinFunction> functions;
  std::unordered_map<std::string, BuiltinModule> modules;
};
const Builtins& builtins();

// Each builtins_*.cpp adds its own (called once, from builtins()).
void add_math_functions(Builtins& b);
void add_list_functions(Builtins& b);
void add_geometry_modules(Builtins& b);
void add_scene_modules(Builtins& b);
void add_text_modules(Builtins& b);
void add_2d_modules(Builtins& b);
void add_solid_modules(Builtins& b);  // hull, minkowski, surface, import, dxf_*
void add_modeling_modules(Builtins& b);  // torus, bezier_*, tea set, sweep, deformations
void add_molecule_modules(Builtins& b);  // molecule (builtins_molecule.cpp)
void add_terrain_modules(Builtins& b);   // terrain, heightfield (builtins_terrain.cpp)

// Groups nodes: nothing -> null, one -> itself, more -> a group named `name`.
csg::NodePtr group_of(std::vector<csg::NodePtr> nodes, const SourceLoc& loc, const std::string& name);

class Evaluator {
 public:
  Evaluator(const EvalOptions& options, Diagnostics& diagnostics);
  ~Evaluator();

  EvalResult run(std::shared_ptr<const Program> main);

  // ---- expressions ----
  Value eval(const Expr& e, const ScopePtr& scope);
  CallArgs eval_args(const std::vector<Argument>& args, const ScopePtr& scope, const SourceLoc& loc,
                     const std::string& name);
  // Calls a function value with evaluated arguments.
  Value call_function_value(const Value& f, const CallArgs& args, const ScopePtr& caller);
  // A $variable seen from `scope` (the dynamic chain); undef when unset.
  Value special(const std::string& name, const Scope& scope) const;

  // ---- statements ----
  // Evaluates a statement list in `scope` (its own scope): definitions, then assignments in
  // order, then the instantiations (only those at `select` when given).
  void run_block(const std::vector<StmtPtr>& stmts, const ScopePtr& scope, std::vector<csg::NodePtr>& out,
                 const std::vector<std::size_t>* select = nullptr);
  const FlatBlock& flat(const std::vector<StmtPtr>& stmts);

  // ---- services for builtins ----
  void warn(const std::string& msg, const SourceLoc& loc);
  // Charges exact CSG done during evaluation (projection, resize) against max_steps before it
  // runs: 1000 steps per input triangle, as a Nef boolean costs that much more than a step.
  void step_exact_csg(const csg::Node& root, const SourceLoc& loc);
  // The triangles of the meshes under a node.
  static std::uint64_t triangles_in(const csg::Node& root);
  // Counts n steps of work against EvalOptions::max_steps.
  void step(const SourceLoc& loc, std::uint64_t n = 1) {
    // Every few thousand steps, whether the request was cancelled (core/cancel.h): a clock
    // read each time would cost more than the step.
    if (--until_cancel_check_ == 0) check_cancel(loc);
    // Compared before adding, so any n (saturated counts included) is safe: steps_ stays at
    // most max_steps.
    if (!options_.max_steps) return;
    if (n > steps_left()) over_budget(loc);
    steps_ += n;
  }
  // Counts what a walk through v costs (Value::deep_count), before it is walked: printing,
  // comparing or an operator on a list whose rows are shared.
  void step_through(const SourceLoc& loc, const Value& v) {
    if (options_.max_steps && v.is_vector()) step(loc, v.deep_count(steps_left()));
  }
  // The steps still allowed (all of them when there is no limit): a cap for work whose size is
  // known only as it is done (a deformation's refinement).
  // The estimate of what a primitive will make (what: "sphere"), charged against max_steps
  // before it is made: one step per triangle, so that $fn = 1e5 fails at once instead of
  // allocating gigabytes.
  void charge_triangles(const SourceLoc& loc, const char* what, std::uint64_t triangles);
  std::uint64_t steps_left() const {
    return options_.max_steps ? options_.max_steps - steps_ : UINT64_MAX;
  }
  [[noreturn]] void fail(const std::string& msg, const SourceLoc& loc, std::vector<Note> notes = {});
  // The path of a data file a builtin reads (import, surface, terrain, molecules), named
  // relative to the file at `from`; inside EvalOptions::confine_to when that is set. Noted
  // among the files the scene reads (EvalResult::files).
  std::string data_file(const std::string& name, const SourceLoc& from);
  void echo(const std::string& line);
  std::mt19937& rng() { return rng_; }
  const Material& material() const { return materials_.back(); }
  void push_material(const Material& m) { materials_.push_back(m); }
  void pop_material() { materials_.pop_back(); }
  void set_camera(const Camera& c, const SourceLoc& loc);
  void add_light(const Light& l) { result_.lights.push_back(l); }
  void set_axes(double length) { result_.axes = length; }
  // A file the scene reads (EvalResult::files), listed once.
  void note_file(const std::string& path);
  const std::vector<std::string>& module_stack() const { return module_names_; }
  Diagnostics& diagnostics() { return diag_; }
  // Primitives with the same parameters share one mesh (a scene of 1000 equal spheres holds
  // one sphere mesh), keyed by the primitive's name and the exact bits of its parameters.
  template <class Make>
  std::shared_ptr<const Mesh> shared_mesh(const std::string& name, std::initializer_list<double> params,
                                          Make&& make) {
    auto& slot = meshes_[mesh_key(name, params)];
    if (!slot) slot = std::make_shared<const Mesh>(make());
    return slot;
  }

 private:
  static std::string mesh_key(const std::string& name, std::initializer_list<double> params);
  friend struct ModuleCall;
  struct Frame {
    const char* kind;
    std::string name;
    SourceLoc loc;
  };

  const EvalOptions& options_;
  Diagnostics& diag_;
  // What an operator warns, before it gets its place: one for all of them (a Diagnostics made
  // per operator cost a tenth of an arithmetic loop's time).
  Diagnostics operator_warnings_;
  EvalResult result_;
  csg::NodePtr root_override_;
  std::vector<Frame> stack_;
  std::vector<std::string> module_names_;
  std::vector<Material> materials_;
  std::mt19937 rng_;
  ScopePtr global_;
  std::vector<std::weak_ptr<Scope>> captured_;
  std::map<std::string, std::shared_ptr<const Program>> files_;
  std::vector<std::shared_ptr<const Program>> keep_;
  std::unordered_map<const std::vector<StmtPtr>*, std::unique_ptr<FlatBlock>> blocks_;
  std::map<std::string, std::unique_ptr<Library>> libraries_;
  std::vector<std::string> include_stack_;
  std::vector<StmtPtr> defines_;
  const std::vector<StmtPtr>* main_statements_ = nullptr;
  const char* stack_limit_ = nullptr;
  long tail_calls_ = 0;
  std::uint64_t steps_ = 0;
  unsigned until_cancel_check_ = 1;
  [[noreturn]] void over_budget(const SourceLoc& loc);
  void check_cancel(const SourceLoc& loc);

  void check_stack(const SourceLoc& loc);
  void push_frame(const char* kind, const std::string& name, const SourceLoc& loc);
  void pop_frame() { stack_.pop_back(); }
  std::vector<Note> trace_notes() const;

  // Expressions.
  const Value* lookup(const std::string& name, const Scope& scope) const;
  Value lookup_or_fail(const Expr& e, const Scope& scope);
  Value eval_call(const Expr& e, const ScopePtr& scope);
  Value eval_index(const Expr& e, const ScopePtr& scope);
  Value eval_range(const Expr& e, const ScopePtr& scope);
  Value eval_vector(const Expr& e, const ScopePtr& scope);
  void eval_element(const Expr& e, const ScopePtr& scope, ValueList& out);
  void eval_lc_for(const Expr& e, std::size_t binding, const ScopePtr& scope, ValueList& out);
  void eval_lc_for_c(const Expr& e, const ScopePtr& scope, ValueList& out);
  // `what` names the construct in the error for a name assigned twice.
  ScopePtr bind_let(const std::vector<Argument>& args, const ScopePtr& scope, const char* what = "let()");
  void do_echo(const std::vector<Argument>& args, const ScopePtr& scope, const SourceLoc& loc);
  void do_assert(const std::vector<Argument>& args, const ScopePtr& scope, const SourceLoc& loc);
  Value make_function(const Expr& e, const ScopePtr& scope);
  // The user function a call resolves to (def or literal): params, body, defining scope.
  struct Callee {
    const std::vector<Parameter>* params = nullptr;
    const Expr* body = nullptr;
    ScopePtr scope;
    std::string name;
    BuiltinFunction builtin = nullptr;
  };
  Callee resolve_function(const Expr& callee, const ScopePtr& scope);
  Value call_user_function(const Callee& c, const CallArgs& args, const ScopePtr& caller);
  void bind_params(const std::vector<Parameter>& params, const CallArgs& args, const ScopePtr& frame,
                   const char* kind, const std::string& name);

  // Statements.
  csg::NodePtr instantiate(const Stmt& st, const ScopePtr& scope);
  csg::NodePtr call_module(const Stmt& st, const ScopePtr& scope);
  csg::NodePtr call_user_module(const Stmt& def, const ScopePtr& def_scope, const Stmt& call, const ScopePtr& caller);
  csg::NodePtr call_builtin_module(BuiltinModule fn, const Stmt& st, const ScopePtr& scope);
  csg::NodePtr control_children(const Stmt& st, const ScopePtr& scope);
  csg::NodePtr control_for(const Stmt& st, const ScopePtr& scope, bool intersect);
  void for_bindings(const Stmt& st, std::size_t binding, const ScopePtr& scope, std::vector<csg::NodePtr>& out,
                    bool intersect);
  std::vector<csg::NodePtr> children_in(const Stmt& st, const ScopePtr& scope, Scope* dynamic);
  std::pair<const Stmt*, ScopePtr> find_module(const std::string& name, const ScopePtr& scope) const;
  std::pair<const Stmt*, ScopePtr> find_function(const std::string& name, const ScopePtr& scope) const;
  void flatten(const std::vector<StmtPtr>& stmts, FlatBlock& fb, std::map<std::string, const Stmt*>& assigned,
               bool top);
  const Library* load_library(const Stmt& st);
  std::shared_ptr<const Program> load_file(const std::string& path, const SourceLoc& from);
  std::string resolve_path(const std::string& name, const SourceLoc& from) const;
  bool is_assigned_later(const std::string& name, const Scope& scope, SourceLoc& where) const;
  csg::NodePtr eval_if(const Stmt& st, const ScopePtr& scope);
  Value call_builtin(const Callee& c, const Expr& e, const ScopePtr& scope);
  std::map<std::string, int> warned_;
  std::unordered_map<std::string, std::shared_ptr<const Mesh>> meshes_;
};

// Calls f(value) for each item OpenSCAD's for iterates over: vector elements, range values,
// string characters, nothing for undef, the value itself otherwise. A range of `limit` values
// or more is refused with OpenSCAD's warning.
template <class F>
void for_each_item(Evaluator& ev, const Value& seq, std::uint32_t limit, const SourceLoc& loc, F&& f) {
  switch (seq.type()) {
    case Value::Type::undef:
      return;
    case Value::Type::range: {
      const Range r = seq.as_range();
      const std::uint32_t n = r.count();
      if (n >= limit) {
        ev.warn("Bad range parameter in for statement: too many elements (" + std::to_string(n) + ")", loc);
        return;
      }
      for (std::uint32_t i = 0; i < n; ++i) {
        ev.step(loc);
        f(Value::number(r.at(i)));
      }
      return;
    }
    case Value::Type::vector: {
      const Value keep = seq;
      for (const Value& v : keep.as_vector()) {
        ev.step(loc);
        f(v);
      }
      return;
    }
    case Value::Type::string: {
      for (auto& c : utf8_chars(seq.as_string())) {
        ev.step(loc);
        f(Value::string(std::move(c)));
      }
      return;
    }
    default:
      f(seq);
  }
}

}  // namespace r3d::lang
