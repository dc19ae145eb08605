// Expressions: values, operators, calls (with tail calls turned into a loop), list comprehensions.
#include "r3d/lang/evaluator.h"
#include "r3d/lang/operators.h"
#include "r3d/math/saturate.h"

#include <cmath>
#include <set>

namespace r3d::lang {
namespace {

// OpenSCAD's C-style for and tail recursion have no limit of their own; ours stop runaway
// loops with an error instead of hanging.
constexpr std::size_t kMaxLoopIterations = 1000000;
constexpr long kMaxTailCalls = 100000000;
constexpr std::uint32_t kMaxComprehensionRange = 1000000;

bool is_lc(ExprKind k) {
  return k == ExprKind::lc_for || k == ExprKind::lc_for_c || k == ExprKind::lc_if || k == ExprKind::lc_each ||
         k == ExprKind::lc_let;
}

}  // namespace

Value Evaluator::eval(const Expr& e, const ScopePtr& scope) {
  check_stack(e.loc);
  step(e.loc);
  switch (e.kind) {
    case ExprKind::number: return Value::number(e.number);
    case ExprKind::string: return Value::string(e.text);
    case ExprKind::boolean: return Value::boolean(e.boolean);
    case ExprKind::undef: return {};
    case ExprKind::identifier: return lookup_or_fail(e, *scope);
    case ExprKind::range: return eval_range(e, scope);
    case ExprKind::vector: return eval_vector(e, scope);
    case ExprKind::unary: {
      Value a = eval(*e.items[0], scope);
      step_through(e.loc, a);
      Value r = unary_op(e.op, a, operator_warnings_);
      if (operator_warnings_.count())
        for (const Diagnostic& d : operator_warnings_.take()) warn(d.message, e.loc);
      return r;
    }
    case ExprKind::binary: {
      if (e.op == Op::logical_and) {
        if (!eval(*e.items[0], scope).truthy()) return Value::boolean(false);
        return Value::boolean(eval(*e.items[1], scope).truthy());
      }
      if (e.op == Op::logical_or) {
        if (eval(*e.items[0], scope).truthy()) return Value::boolean(true);
        return Value::boolean(eval(*e.items[1], scope).truthy());
      }
      Value a = eval(*e.items[0], scope);
      Value b = eval(*e.items[1], scope);
      if (options_.max_steps && (a.is_vector() || b.is_vector())) step(e.loc, binary_cost(e.op, a, b, steps_left()));
      Value r = binary_op(e.op, a, b, operator_warnings_);
      if (operator_warnings_.count())  // (all() would copy under the lock every time)
        for (const Diagnostic& d : operator_warnings_.take()) warn(d.message, e.loc);
      return r;
    }
    case ExprKind::ternary:
      return eval(eval(*e.items[0], scope).truthy() ? *e.items[1] : *e.items[2], scope);
    case ExprKind::call: return eval_call(e, scope);
    case ExprKind::index: return eval_index(e, scope);
    case ExprKind::member: {
      Value v = eval(*e.items[0], scope);
      std::size_t i = e.text == "x" ? 0 : e.text == "y" ? 1 : e.text == "z" ? 2 : 3;
      if (v.is_vector() && i < v.as_vector().size()) return v.as_vector()[i];
      return {};
    }
    case ExprKind::let: return eval(*e.items[0], bind_let(e.args, scope));
    case ExprKind::assert_:
      do_assert(e.args, scope, e.loc);
      return e.item(0) ? eval(*e.items[0], scope) : Value();
    case ExprKind::echo:
      do_echo(e.args, scope, e.loc);
      return e.item(0) ? eval(*e.items[0], scope) : Value();
    case ExprKind::function_literal: return make_function(e, scope);
    default:
      fail("a list comprehension element is only allowed inside [ ]", e.loc);
  }
}

const Value* Evaluator::lookup(const std::string& name, const Scope& scope) const {
  if (!name.empty() && name[0] == '$') {
    for (const Scope* s = &scope; s; s = s->dynamic)
      if (const Value* v = s->find(name)) return v;
    return nullptr;
  }
  for (const Scope* s = &scope; s; s = s->lexical.get())
    if (const Value* v = s->find(name)) return v;
  return nullptr;
}

Value Evaluator::special(const std::string& name, const Scope& scope) const {
  const Value* v = lookup(name, scope);
  return v ? *v : Value();
}

bool Evaluator::is_assigned_later(const std::string& name, const Scope& scope, SourceLoc& where) const {
  const bool dyn = !name.empty() && name[0] == '$';
  for (const Scope* s = &scope; s; s = dyn ? s->dynamic : s->lexical.get()) {
    if (!s->block) continue;
    for (const Stmt* a : s->block->assignments) {
      if (a->text == name) {
        where = a->loc;
        return true;
      }
    }
  }
  return false;
}

Value Evaluator::lookup_or_fail(const Expr& e, const Scope& scope) {
  if (const Value* v = lookup(e.text, scope)) return *v;
  if (e.text == "$parent_modules") return Value::number(double(module_names_.size()));
  SourceLoc where;
  std::vector<Note> notes;
  if (is_assigned_later(e.text, scope, where))
    notes.emplace_back("'" + e.text + "' is assigned", where, ", which runs after this use (assignments run in order)");
  fail("unknown variable '" + e.text + "'", e.loc, std::move(notes));
}

namespace {

// OpenSCAD's isLiteral(): a constant, possibly signed, or a vector or range of them.
bool is_literal(const Expr& e) {
  switch (e.kind) {
    case ExprKind::number:
    case ExprKind::string:
    case ExprKind::boolean:
    case ExprKind::undef: return true;
    case ExprKind::unary: return e.item(0) && is_literal(*e.item(0));
    case ExprKind::vector:
    case ExprKind::range:
      return std::all_of(e.items.begin(), e.items.end(), [](const ExprPtr& x) { return !x || is_literal(*x); });
    default: return false;
  }
}

}  // namespace

Value Evaluator::eval_range(const Expr& e, const ScopePtr& scope) {
  // As OpenSCAD 2021.01: begin, then end, then step, each only while the ones before are
  // numbers; anything else makes undef without a word (BOSL2's is_range() tests rely on it).
  Value b = eval(*e.items[0], scope);
  if (!b.is_number()) return {};
  Value en = eval(*e.items[1], scope);
  if (!en.is_number()) return {};
  Value st = e.item(2) ? eval(*e.items[2], scope) : Value::number(1);
  if (!st.is_number()) return {};
  Range r{b.as_number(), st.as_number(), en.as_number()};
  if (!e.item(2)) {
    if (r.begin > r.end) {
      warn("DEPRECATED: Using ranges of the form [begin:end] with begin value greater than the end value is deprecated",
           e.loc);
      std::swap(r.begin, r.end);
    }
  } else if (!is_literal(e)) {
    // OpenSCAD 2021.01 checks the direction of literal ranges only: computed ranges that go
    // the wrong way are how libraries write "no values" (`[len(v):1:len(v) - 1]`).
  } else if (r.begin < r.end && r.step < 0) {
    warn("begin is smaller than the end, but step is negative", e.loc);
  } else if (r.begin > r.end && r.step > 0) {
    warn("begin is greater than the end, but step is positive", e.loc);
  }
  return Value::range(r);
}

Value Evaluator::eval_index(const Expr& e, const ScopePtr& scope) {
  Value v = eval(*e.items[0], scope);
  Value i = eval(*e.items[1], scope);
  if (!i.is_number()) return {};
  const double d = i.as_number();
  if (!(d >= 0)) return {};
  switch (v.type()) {
    case Value::Type::vector:
      if (d < double(v.as_vector().size())) return v.as_vector()[std::size_t(d)];
      return {};
    case Value::Type::string: {
      auto chars = utf8_chars(v.as_string());
      if (d < double(chars.size())) return Value::string(chars[std::size_t(d)]);
      return {};
    }
    case Value::Type::range: {
      // OpenSCAD 2021.01: a range's elements are begin, step and end.
      const Range& r = v.as_range();
      const std::size_t k = saturate<std::size_t>(d);
      if (k > 2) return {};
      return Value::number(k == 0 ? r.begin : k == 1 ? r.step : r.end);
    }
    default:
      return {};
  }
}

Value Evaluator::eval_vector(const Expr& e, const ScopePtr& scope) {
  ValueList out;
  out.reserve(e.items.size());
  for (const auto& item : e.items) eval_element(*item, scope, out);
  Value v = Value::vector(std::move(out));
  // The one place lists get deeper. Printing a list 3 million deep overflowed the 512 MB
  // evaluation stack (SIGSEGV); 10000 is far past any model's and safe on a small stack.
  if (v.depth() > kMaxListDepth)
    fail("lists nested more than " + std::to_string(kMaxListDepth) + " deep (a recursion that wraps a list in a list?)",
         e.loc);
  return v;
}

void Evaluator::eval_element(const Expr& e, const ScopePtr& scope, ValueList& out) {
  switch (e.kind) {
    case ExprKind::lc_for:
      check_stack(e.loc);
      eval_lc_for(e, 0, scope, out);
      return;
    case ExprKind::lc_for_c:
      check_stack(e.loc);
      eval_lc_for_c(e, scope, out);
      return;
    case ExprKind::lc_if:
      if (eval(*e.items[0], scope).truthy()) eval_element(*e.items[1], scope, out);
      else if (e.item(2)) eval_element(*e.items[2], scope, out);
      return;
    case ExprKind::lc_let:
      eval_element(*e.items[0], bind_let(e.args, scope), out);
      return;
    case ExprKind::lc_each: {
      // each undef adds nothing; each of a number, bool or function adds it; each of a
      // generator (for, if, let, each) spreads every element it makes (OpenSCAD 2021.01:
      // `[each for (i = [0:1]) [i, 9]]` is [0, 9, 1, 9]).
      const Expr& body = *e.items[0];
      ValueList made;
      if (is_lc(body.kind)) eval_element(body, scope, made);
      else made.push_back(eval(body, scope));
      for (Value& v : made)
        for_each_item(*this, v, kMaxComprehensionRange, e.loc, [&](Value x) { out.push_back(std::move(x)); });
      return;
    }
    default:
      out.push_back(eval(e, scope));
  }
}

void Evaluator::eval_lc_for(const Expr& e, std::size_t binding, const ScopePtr& scope, ValueList& out) {
  if (binding == e.args.size()) {
    eval_element(*e.items[0], scope, out);
    return;
  }
  const Argument& a = e.args[binding];
  Value seq = eval(*a.value, scope);
  for_each_item(*this, seq, kMaxComprehensionRange, a.loc, [&](Value v) {
    auto s = Scope::child_of(scope);
    s->set(a.name, std::move(v));
    eval_lc_for(e, binding + 1, s, out);
  });
}

void Evaluator::eval_lc_for_c(const Expr& e, const ScopePtr& scope, ValueList& out) {
  ScopePtr s = bind_let(e.args, scope, "for loop");
  // The loop's variables: the initial ones and any the update adds (OpenSCAD keeps them too).
  std::vector<const std::string*> names;
  auto known = [&](const std::string& n) {
    return std::any_of(names.begin(), names.end(), [&](const std::string* m) { return *m == n; });
  };
  for (const auto& a : e.args)
    if (!known(a.name)) names.push_back(&a.name);
  for (const auto& u : e.update)
    if (!known(u.name)) names.push_back(&u.name);
  std::size_t n = 0;
  while (eval(*e.items[0], s).truthy()) {
    if (++n > kMaxLoopIterations)
      fail("for loop ran more than " + std::to_string(kMaxLoopIterations) + " times", e.loc);
    eval_element(*e.items[1], s, out);
    // The update runs left to right, each assignment seeing the ones before it, as in
    // OpenSCAD: `d = i + 1, s = s + d, i = d`. The next iteration gets a flat scope with every
    // loop variable, so long loops stay shallow.
    ScopePtr updated = bind_let(e.update, s, "for loop's update");
    auto next = Scope::child_of(scope);
    for (const std::string* name : names) {
      const Value* v = updated->find(*name);
      if (!v) v = s->find(*name);
      next->set(*name, v ? *v : Value());
    }
    s = std::move(next);
  }
}

ScopePtr Evaluator::bind_let(const std::vector<Argument>& args, const ScopePtr& scope, const char* what) {
  auto s = Scope::child_of(scope);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const Argument& a = args[i];
    if (a.name.empty()) {
      warn("let() argument without a name is ignored", a.loc);
      continue;
    }
    for (std::size_t j = 0; j < i; ++j)
      if (args[j].name == a.name)
        fail("'" + a.name + "' is assigned twice in the same " + what, a.loc,
             {Note("the first assignment is", args[j].loc)});
    // Evaluated in the new scope: later bindings see earlier ones; `x = x + 1` sees the
    // outer x because this x is not set yet.
    Value v = eval(*a.value, s);
    s->set(a.name, std::move(v));
  }
  return s;
}

CallArgs Evaluator::eval_args(const std::vector<Argument>& args, const ScopePtr& scope, const SourceLoc& loc,
                              const std::string& name) {
  CallArgs out;
  out.loc = loc;
  out.name = name;
  out.list.reserve(args.size());
  for (const auto& a : args) out.list.push_back(CallArg{a.name, eval(*a.value, scope), a.loc});
  return out;
}

void Evaluator::do_echo(const std::vector<Argument>& args, const ScopePtr& scope, const SourceLoc& loc) {
  CallArgs a = eval_args(args, scope, loc, "echo");
  std::string line = "ECHO: ";
  for (std::size_t i = 0; i < a.list.size(); ++i) {
    if (i) line += ", ";
    if (!a.list[i].name.empty()) line += a.list[i].name + " = ";
    step_through(loc, a.list[i].value);
    line += a.list[i].value.to_echo();
  }
  echo(line);
}

void Evaluator::do_assert(const std::vector<Argument>& args, const ScopePtr& scope, const SourceLoc& loc) {
  const Argument* cond = nullptr;
  const Argument* message = nullptr;
  std::size_t positional = 0;
  for (const auto& a : args) {
    if (a.name == "condition" || (a.name.empty() && positional == 0)) cond = &a;
    else if (a.name == "message" || (a.name.empty() && positional == 1)) message = &a;
    if (a.name.empty()) ++positional;
  }
  if (!cond) fail("assert() needs a condition", loc);
  if (eval(*cond->value, scope).truthy()) return;
  std::string msg = "assertion '" + to_source(*cond->value) + "' failed";
  if (message) {
    const Value m = eval(*message->value, scope);
    step_through(loc, m);
    msg += ": " + m.to_echo();
  }
  fail(msg, loc);
}

Value Evaluator::make_function(const Expr& e, const ScopePtr& scope) {
  // The closure may be stored in a variable of the scope it captures (a reference cycle);
  // run() clears captured scopes at the end.
  if (captured_.empty() || captured_.back().lock() != scope) {
    captured_.push_back(scope);
    if (captured_.size() % 4096 == 0) {
      std::erase_if(captured_, [](const std::weak_ptr<Scope>& w) { return w.expired(); });
    }
  }
  return Value::function(FunctionValue{&e, nullptr, scope});
}

Evaluator::Callee Evaluator::resolve_function(const Expr& callee, const ScopePtr& scope) {
  Callee c;
  if (callee.kind == ExprKind::identifier) {
    const std::string& name = callee.text;
    c.name = name;
    // A variable holding a function comes first, then function definitions (OpenSCAD's order).
    const Value* v = lookup(name, *scope);
    if (v && v->is_function()) {
      const FunctionValue& f = v->as_function();
      c.params = &f.literal->params;
      c.body = f.literal->items[0].get();
      c.scope = f.closure;
      return c;
    }
    auto [def, def_scope] = find_function(name, scope);
    if (def) {
      c.params = &def->params;
      c.body = def->expr.get();
      c.scope = def_scope;
      return c;
    }
    const auto& fns = builtins().functions;
    if (auto it = fns.find(name); it != fns.end()) {
      c.builtin = it->second;
      return c;
    }
    if (v) fail("'" + name + "' is a " + std::string(v->type_name()) + ", not a function", callee.loc);
    if (find_module(name, scope).first || builtins().modules.count(name))
      fail("unknown function '" + name + "'", callee.loc, {"'" + name + "' is a module, not a function"});
    fail("unknown function '" + name + "'", callee.loc);
  }
  Value f = eval(callee, scope);
  if (!f.is_function()) fail("called value is a " + std::string(f.type_name()) + ", not a function", callee.loc);
  c.name = "function literal";
  c.params = &f.as_function().literal->params;
  c.body = f.as_function().literal->items[0].get();
  c.scope = f.as_function().closure;
  return c;
}

Value Evaluator::call_builtin(const Callee& c, const Expr& e, const ScopePtr& scope) {
  // is_undef(name) looks the name up silently: an unknown variable is simply undef.
  if (c.name == "is_undef" && e.args.size() == 1 && e.args[0].name.empty() &&
      e.args[0].value->kind == ExprKind::identifier) {
    const Value* v = lookup(e.args[0].value->text, *scope);
    return Value::boolean(!v || v->is_undef());
  }
  CallArgs args = eval_args(e.args, scope, e.loc, c.name);
  FunctionCall fc{*this, args, scope};
  Value v = c.builtin(fc);
  // What a builtin makes counts by its size (concat or str doubling a value in a loop).
  if (v.is_vector()) step(e.loc, v.as_vector().size());
  else if (v.is_string()) step(e.loc, v.as_string().size());
  return v;
}

Value Evaluator::eval_call(const Expr& e, const ScopePtr& scope) {
  Callee c = resolve_function(*e.items[0], scope);
  if (c.builtin) return call_builtin(c, e, scope);
  CallArgs args = eval_args(e.args, scope, e.loc, c.name);
  return call_user_function(c, args, scope);
}

Value Evaluator::call_function_value(const Value& f, const CallArgs& args, const ScopePtr& caller) {
  Callee c;
  c.name = "function literal";
  c.params = &f.as_function().literal->params;
  c.body = f.as_function().literal->items[0].get();
  c.scope = f.as_function().closure;
  return call_user_function(c, args, caller);
}

void Evaluator::bind_params(const std::vector<Parameter>& params, const CallArgs& args, const ScopePtr& frame,
                            const char* kind, const std::string& name) {
  const std::size_t n = params.size();
  // A name listed twice binds as in OpenSCAD: arguments in call order, the last one that
  // reaches the name wins; unbound, the name takes its last listing's default. Each listing
  // stands for its name's last one (`module m(a, r, b, r)`: m(1, r = 2) gives r = 2).
  std::vector<std::size_t> last(n);
  for (std::size_t i = 0; i < n; ++i) {
    last[i] = i;
    for (std::size_t j = i + 1; j < n; ++j)
      if (params[j].name == params[i].name) last[i] = j;
  }
  std::vector<const Value*> bound(n, nullptr);
  std::size_t pos = 0;
  for (const CallArg& a : args.list) {
    if (a.name.empty()) {
      if (pos < n) bound[last[pos]] = &a.value;
      else if (pos == n) warn(std::string("too many arguments to ") + kind + " '" + name + "'", a.loc);
      ++pos;
      continue;
    }
    std::size_t i = 0;
    while (i < n && params[i].name != a.name) ++i;
    if (i < n) bound[last[i]] = &a.value;
    else if (a.name[0] == '$') frame->set(a.name, a.value);
    else warn(std::string(kind) + " '" + name + "' has no parameter '" + a.name + "'", a.loc);
  }
  // Defaults see the definition's scope (and $-arguments) but not the other parameters,
  // exactly as OpenSCAD evaluates them.
  std::vector<Value> defaults(n);
  for (std::size_t i = 0; i < n; ++i)
    if (last[i] == i && !bound[i] && params[i].default_value) defaults[i] = eval(*params[i].default_value, frame);
  for (std::size_t i = 0; i < n; ++i)
    if (last[i] == i) frame->set(params[i].name, bound[i] ? *bound[i] : std::move(defaults[i]));
}

Value Evaluator::call_user_function(const Callee& c0, const CallArgs& args0, const ScopePtr& caller) {
  if (int(stack_.size()) >= options_.max_recursion)
    fail("recursion too deep: more than " + std::to_string(options_.max_recursion) + " nested calls", args0.loc);
  push_frame("function", c0.name, args0.loc);
  struct Pop {
    Evaluator* ev;
    ~Pop() { ev->pop_frame(); }
  } pop{this};

  auto frame = std::make_shared<Scope>();
  frame->lexical = c0.scope;
  frame->dynamic = caller.get();
  frame->invocation = c0.scope ? c0.scope->invocation : nullptr;
  bind_params(*c0.params, args0, frame, "function", c0.name);

  // Tail positions (ternary branches, let/assert/echo bodies, a final call) loop instead of
  // recursing, as OpenSCAD's tail-recursion elimination does.
  std::vector<ScopePtr> keep;  // scopes that tail callees still reach through $-lookups
  ScopePtr fr = frame;         // the current call's frame
  ScopePtr scope = frame;
  const Expr* e = c0.body;
  for (;;) {
    check_stack(e->loc);
    switch (e->kind) {
      case ExprKind::ternary:
        e = eval(*e->items[0], scope).truthy() ? e->items[1].get() : e->items[2].get();
        continue;
      case ExprKind::let:
        scope = bind_let(e->args, scope);
        e = e->items[0].get();
        continue;
      case ExprKind::assert_:
      case ExprKind::echo:
        if (e->kind == ExprKind::assert_) do_assert(e->args, scope, e->loc);
        else do_echo(e->args, scope, e->loc);
        if (!e->item(0)) return {};
        e = e->items[0].get();
        continue;
      case ExprKind::call: {
        Callee c = resolve_function(*e->items[0], scope);
        if (c.builtin) return call_builtin(c, *e, scope);
        CallArgs args = eval_args(e->args, scope, e->loc, c.name);
        if (++tail_calls_ > kMaxTailCalls) fail("too many tail calls (endless recursion?)", e->loc);
        // The callee's callers for $variables: this frame's caller, unless the scopes
        // between here and this frame hold $variables the callee must see.
        Scope* dyn = fr->dynamic;
        for (Scope* s = scope.get(); s; s = s->lexical.get()) {
          if (s->has_special()) {
            keep.push_back(scope);
            dyn = scope.get();
            break;
          }
          if (s == fr.get()) break;
        }
        auto next = std::make_shared<Scope>();
        next->lexical = c.scope;
        next->dynamic = dyn;
        next->invocation = c.scope ? c.scope->invocation : nullptr;
        bind_params(*c.params, args, next, "function", c.name);
        stack_.back() = Frame{"function", c.name, e->loc};
        fr = next;
        scope = std::move(next);
        e = c.body;
        continue;
      }
      default:
        return eval(*e, scope);
    }
  }
}

std::pair<const Stmt*, ScopePtr> Evaluator::find_function(const std::string& name, const ScopePtr& scope) const {
  for (const ScopePtr* p = &scope; *p; p = &(*p)->lexical) {
    const FlatBlock* b = (*p)->block;
    if (!b) continue;
    if (auto it = b->functions.find(name); it != b->functions.end()) return {it->second, *p};
    for (const Library* lib : b->uses)
      if (auto it = lib->block->functions.find(name); it != lib->block->functions.end()) return {it->second, lib->scope};
  }
  return {nullptr, nullptr};
}

std::pair<const Stmt*, ScopePtr> Evaluator::find_module(const std::string& name, const ScopePtr& scope) const {
  for (const ScopePtr* p = &scope; *p; p = &(*p)->lexical) {
    const FlatBlock* b = (*p)->block;
    if (!b) continue;
    if (auto it = b->modules.find(name); it != b->modules.end()) return {it->second, *p};
    for (const Library* lib : b->uses)
      if (auto it = lib->block->modules.find(name); it != lib->block->modules.end()) return {it->second, lib->scope};
  }
  return {nullptr, nullptr};
}

}  // namespace r3d::lang
