// Statements: scopes (definitions, ordered assignments, instantiations), module calls as
// macros, children(), the control modules (for, intersection_for, if, let, echo, assert).
#include "r3d/lang/evaluator.h"

#include <cmath>

namespace r3d::lang {
namespace {

constexpr std::uint32_t kMaxStatementRange = 10000;  // OpenSCAD's limit for `for` over a range

}  // namespace

csg::NodePtr group_of(std::vector<csg::NodePtr> nodes, const SourceLoc& loc, const std::string& name) {
  if (nodes.empty()) return nullptr;
  if (nodes.size() == 1) return nodes.front();
  return csg::make(csg::Op::group, std::move(nodes), loc, name);
}

const FlatBlock& Evaluator::flat(const std::vector<StmtPtr>& stmts) {
  if (auto it = blocks_.find(&stmts); it != blocks_.end()) return *it->second;
  auto fb = std::make_unique<FlatBlock>();
  std::map<std::string, const Stmt*> assigned;
  const bool top = &stmts == main_statements_;
  flatten(stmts, *fb, assigned, top);
  if (top) {
    // -D name=value: replaces the file's assignment in place (as OpenSCAD, where the last
    // assignment wins but keeps the first one's position), or comes last.
    for (const StmtPtr& d : defines_) {
      auto it = assigned.find(d->text);
      if (it == assigned.end()) {
        fb->assignments.push_back(d.get());
        assigned[d->text] = d.get();
        continue;
      }
      for (auto& a : fb->assignments)
        if (a == it->second) a = d.get();
      it->second = d.get();
    }
  }
  const FlatBlock& ref = *fb;
  blocks_.emplace(&stmts, std::move(fb));
  return ref;
}

void Evaluator::flatten(const std::vector<StmtPtr>& stmts, FlatBlock& fb, std::map<std::string, const Stmt*>& assigned,
                        bool top) {
  for (const StmtPtr& sp : stmts) {
    const Stmt& s = *sp;
    switch (s.kind) {
      case StmtKind::assignment: {
        auto it = assigned.find(s.text);
        // The same file included twice (a diamond of includes) repeats the same statement:
        // that is not a second assignment.
        if (it != assigned.end() && it->second == &s) break;
        if (it != assigned.end())
          fail("'" + s.text + "' is assigned twice in the same scope", s.loc,
               {Note("the first assignment is", it->second->loc)});
        assigned.emplace(s.text, &s);
        fb.assignments.push_back(&s);
        break;
      }
      // A second definition replaces the first without a word, as in OpenSCAD (libraries
      // such as BOSL2 rely on it).
      case StmtKind::module_def:
        fb.modules[s.text] = &s;
        break;
      case StmtKind::function_def:
        fb.functions[s.text] = &s;
        break;
      case StmtKind::instantiation:
      case StmtKind::if_else:
        fb.instantiations.push_back(&s);
        break;
      case StmtKind::block:
        flatten(s.body, fb, assigned, top);
        break;
      case StmtKind::include: {
        const std::string path = resolve_path(s.text, s.loc);
        for (const auto& p : include_stack_)
          if (p == path) fail("include cycle: '" + s.text + "' includes itself", s.loc);
        auto prog = load_file(path, s.loc);
        include_stack_.push_back(path);
        flatten(prog->statements, fb, assigned, top);
        include_stack_.pop_back();
        break;
      }
      case StmtKind::use:
        if (const Library* lib = load_library(s)) fb.uses.push_back(lib);
        break;
    }
  }
}

void Evaluator::run_block(const std::vector<StmtPtr>& stmts, const ScopePtr& scope, std::vector<csg::NodePtr>& out,
                          const std::vector<std::size_t>* select) {
  const FlatBlock& b = flat(stmts);
  scope->block = &b;
  for (const Stmt* a : b.assignments) {
    Value v = eval(*a->expr, scope);
    scope->set(a->text, std::move(v));
  }
  if (select) {
    for (std::size_t i : *select)
      if (auto n = instantiate(*b.instantiations[i], scope)) out.push_back(std::move(n));
    return;
  }
  for (const Stmt* st : b.instantiations)
    if (auto n = instantiate(*st, scope)) {
      if (&stmts == main_statements_)
        result_.top_level.push_back({st->loc, st->kind == StmtKind::if_else ? "if" : st->text, n});
      out.push_back(std::move(n));
    }
}

csg::NodePtr Evaluator::instantiate(const Stmt& st, const ScopePtr& scope) {
  check_stack(st.loc);
  step(st.loc);
  const Modifiers& m = st.modifiers;
  if (m.disable) return nullptr;
  csg::NodePtr node = st.kind == StmtKind::if_else ? eval_if(st, scope) : call_module(st, scope);
  if (m.background) {
    if (node) result_.background.push_back(node);
    return nullptr;
  }
  if (m.root && !root_override_) root_override_ = node ? node : csg::make(csg::Op::group, {}, st.loc, "root");
  return node;
}

csg::NodePtr Evaluator::eval_if(const Stmt& st, const ScopePtr& scope) {
  const bool c = eval(*st.expr, scope).truthy();
  const auto& body = c ? st.body : st.else_body;
  if (body.empty()) return nullptr;
  std::vector<csg::NodePtr> out;
  run_block(body, Scope::child_of(scope), out);
  return group_of(std::move(out), st.loc, "if");
}

std::vector<csg::NodePtr> Evaluator::children_in(const Stmt& st, const ScopePtr& scope, Scope* dynamic) {
  std::vector<csg::NodePtr> out;
  if (st.body.empty()) return out;
  auto cs = Scope::child_of(scope);
  cs->dynamic = dynamic;
  run_block(st.body, cs, out);
  return out;
}

csg::NodePtr Evaluator::call_module(const Stmt& st, const ScopePtr& scope) {
  const std::string& name = st.text;
  if (auto [def, def_scope] = find_module(name, scope); def) return call_user_module(*def, def_scope, st, scope);
  if (name == "children") return control_children(st, scope);
  if (name == "for") return control_for(st, scope, false);
  if (name == "intersection_for") return control_for(st, scope, true);
  if (name == "echo") {
    do_echo(st.args, scope, st.loc);
    return group_of(children_in(st, scope, scope.get()), st.loc, "echo");
  }
  if (name == "assert") {
    do_assert(st.args, scope, st.loc);
    return group_of(children_in(st, scope, scope.get()), st.loc, "assert");
  }
  if (name == "let") {
    ScopePtr s = bind_let(st.args, scope);
    return group_of(children_in(st, s, s.get()), st.loc, "let");
  }
  const Builtins& b = builtins();
  if (auto it = b.modules.find(name); it != b.modules.end()) return call_builtin_module(it->second, st, scope);
  if (find_function(name, scope).first || b.functions.count(name))
    fail("unknown module '" + name + "'", st.loc, {"'" + name + "' is a function, not a module"});
  fail("unknown module '" + name + "'", st.loc);
}

csg::NodePtr Evaluator::call_builtin_module(BuiltinModule fn, const Stmt& st, const ScopePtr& scope) {
  CallArgs args = eval_args(st.args, scope, st.loc, st.text);
  // A builtin module goes through what it is given (points and faces that share rows).
  for (const auto& a : args.list) step_through(st.loc, a.value);
  ScopePtr frame = scope;
  for (const auto& a : args.list) {
    if (a.name.empty() || a.name[0] != '$') continue;
    if (frame == scope) {
      frame = std::make_shared<Scope>();
      frame->lexical = scope;
      frame->dynamic = scope.get();
      frame->invocation = scope->invocation;
    }
    frame->set(a.name, a.value);
  }
  ModuleCall mc{*this, st, args, scope, frame};
  return fn(mc);
}

csg::NodePtr Evaluator::call_user_module(const Stmt& def, const ScopePtr& def_scope, const Stmt& call,
                                         const ScopePtr& caller) {
  CallArgs args = eval_args(call.args, caller, call.loc, call.text);
  if (int(stack_.size()) >= options_.max_recursion)
    fail("recursion too deep: more than " + std::to_string(options_.max_recursion) + " nested calls", call.loc);
  push_frame("module", call.text, call.loc);
  module_names_.push_back(call.text);
  struct Pop {
    Evaluator* ev;
    ~Pop() {
      ev->pop_frame();
      ev->module_names_.pop_back();
    }
  } pop{this};

  auto inv = std::make_shared<Invocation>();
  inv->children = &call.body;
  inv->call_scope = caller;
  inv->call = &call;
  inv->child_count = call.body.empty() ? 0 : flat(call.body).instantiations.size();

  auto frame = std::make_shared<Scope>();
  frame->lexical = def_scope;
  frame->dynamic = caller.get();
  frame->invocation = inv;
  frame->set("$children", Value::number(double(inv->child_count)));
  bind_params(def.params, args, frame, "module", call.text);

  std::vector<csg::NodePtr> out;
  run_block(def.body, Scope::child_of(frame), out);
  return group_of(std::move(out), call.loc, call.text);
}

csg::NodePtr Evaluator::control_children(const Stmt& st, const ScopePtr& scope) {
  CallArgs args = eval_args(st.args, scope, st.loc, "children");
  const auto& inv = scope->invocation;
  if (!inv || inv->child_count == 0) return nullptr;
  const std::size_t count = inv->child_count;
  std::vector<std::size_t> select;
  bool all = args.list.empty();
  auto pick = [&](double d) {
    if (d >= 0 && d < double(count)) {
      select.push_back(std::size_t(d));
    } else {
      warn("children(" + Value::number(d).to_echo() + ") is out of range: the module has " + std::to_string(count) +
               " children",
           st.loc);
    }
  };
  if (!all) {
    const Value& v = args.list[0].value;
    if (v.is_number()) {
      pick(std::trunc(v.as_number()));
    } else if (v.is_vector()) {
      for (const auto& e : v.as_vector())
        if (e.is_number()) pick(std::trunc(e.as_number()));
    } else if (v.is_range()) {
      for_each_item(*this, v, kMaxStatementRange, st.loc, [&](const Value& e) { pick(std::trunc(e.as_number())); });
    } else {
      warn("children() index must be a number, a vector or a range, not " + std::string(v.type_name()), st.loc);
      return nullptr;
    }
  }
  auto cs = Scope::child_of(inv->call_scope);
  cs->dynamic = scope.get();
  std::vector<csg::NodePtr> out;
  run_block(*inv->children, cs, out, all ? nullptr : &select);
  return group_of(std::move(out), st.loc, "children");
}

void Evaluator::for_bindings(const Stmt& st, std::size_t binding, const ScopePtr& scope,
                             std::vector<csg::NodePtr>& out, bool intersect) {
  while (binding < st.args.size() && st.args[binding].name.empty()) {
    warn("for() argument without a loop variable is ignored", st.args[binding].loc);
    ++binding;
  }
  if (binding == st.args.size()) {
    auto nodes = children_in(st, scope, scope.get());
    if (intersect) {
      if (auto g = group_of(std::move(nodes), st.loc, "intersection_for")) out.push_back(std::move(g));
    } else {
      for (auto& n : nodes) out.push_back(std::move(n));
    }
    return;
  }
  const Argument& a = st.args[binding];
  Value seq = eval(*a.value, scope);
  for_each_item(*this, seq, kMaxStatementRange, a.loc, [&](Value v) {
    auto s = Scope::child_of(scope);
    s->set(a.name, std::move(v));
    for_bindings(st, binding + 1, s, out, intersect);
  });
}

csg::NodePtr Evaluator::control_for(const Stmt& st, const ScopePtr& scope, bool intersect) {
  std::vector<csg::NodePtr> out;
  for_bindings(st, 0, scope, out, intersect);
  if (intersect && out.size() > 1) return csg::make(csg::Op::intersection, std::move(out), st.loc, "intersection_for");
  return group_of(std::move(out), st.loc, intersect ? "intersection_for" : "for");
}

}  // namespace r3d::lang
