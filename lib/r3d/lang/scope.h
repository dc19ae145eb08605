// Scopes of the evaluator. Plain variables are found through the lexical chain (closures,
// module definitions); $variables through the dynamic chain (the callers), as in OpenSCAD.
#pragma once

#include "r3d/lang/ast.h"
#include "r3d/lang/value.h"

#include <memory>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace r3d::lang {

struct Library;
struct Scope;
using ScopePtr = std::shared_ptr<Scope>;

// A statement list prepared once: blocks and includes flattened, definitions collected.
struct FlatBlock {
  std::vector<const Stmt*> assignments;     // in order
  std::vector<const Stmt*> instantiations;  // instantiations and if/else, in order
  std::unordered_map<std::string, const Stmt*> modules;
  std::unordered_map<std::string, const Stmt*> functions;
  std::vector<const Library*> uses;         // `use <...>` libraries, in order
};

// A `use`d file: its definitions and the scope its top-level assignments were evaluated in.
struct Library {
  std::string path;
  const FlatBlock* block = nullptr;
  ScopePtr scope;
};

// The module call whose children() the statements of a scope can reach.
struct Invocation {
  const std::vector<StmtPtr>* children = nullptr;
  ScopePtr call_scope;  // children are evaluated in a child of this scope
  const Stmt* call = nullptr;
  std::size_t child_count = 0;
};

struct Scope {
  ScopePtr lexical;
  // The scope that was active when this one was made (the caller for call frames). Callers
  // outlive the calls they make, and $-lookups start only at scopes of the active chain.
  Scope* dynamic = nullptr;
  std::shared_ptr<const Invocation> invocation;
  const FlatBlock* block = nullptr;  // definitions made in this scope, or null

  const Value* find(const std::string& name) const {
    if (!index_.empty()) {
      auto it = index_.find(name);
      return it == index_.end() ? nullptr : &vars_[it->second].second;
    }
    for (const auto& [n, v] : vars_)
      if (n == name) return &v;
    return nullptr;
  }
  bool has_special() const { return specials_ > 0; }
  void set(const std::string& name, Value v) {
    if (!index_.empty()) {
      auto it = index_.find(name);
      if (it != index_.end()) { vars_[it->second].second = std::move(v); return; }
    } else {
      for (auto& [n, old] : vars_) {
        if (n == name) { old = std::move(v); return; }
      }
    }
    if (!name.empty() && name[0] == '$') ++specials_;
    vars_.emplace_back(name, std::move(v));
    if (!index_.empty()) {
      index_.emplace(name, vars_.size() - 1);
    } else if (vars_.size() > 12) {
      for (std::size_t i = 0; i < vars_.size(); ++i) index_.emplace(vars_[i].first, i);
    }
  }
  // Drops everything this scope holds on to. Every reference cycle runs through a scope a
  // closure captured (closure -> scope -> ... -> variable -> closure), so clearing those at the
  // end of an evaluation frees them all.
  void clear() {
    vars_.clear();
    index_.clear();
    lexical.reset();
    invocation.reset();
  }

  static ScopePtr child_of(const ScopePtr& parent) {
    auto s = std::make_shared<Scope>();
    s->lexical = parent;
    s->dynamic = parent.get();
    s->invocation = parent ? parent->invocation : nullptr;
    return s;
  }

 private:
  std::vector<std::pair<std::string, Value>> vars_;
  std::unordered_map<std::string, std::size_t> index_;
  int specials_ = 0;
};

}  // namespace r3d::lang
