// The syntax tree of a scene file (OpenSCAD's language plus render3d's statements).
// Plain data: the parser builds it, the evaluator, a formatter or the editor read it.
// Every node carries a SourceLoc: its first token, or the operator of an operator expression.
#pragma once

#include "r3d/core/error.h"

#include <memory>
#include <string>
#include <vector>

namespace r3d::lang {

struct Expr;
struct Stmt;
using ExprPtr = std::shared_ptr<const Expr>;
using StmtPtr = std::shared_ptr<const Stmt>;

// A call argument or a binding (let, for, echo): `name = value`, or a positional `value`
// when name is empty.
struct Argument {
  std::string name;
  ExprPtr value;
  SourceLoc loc;
};

// A parameter of a module, a function or a function literal; default_value may be null.
struct Parameter {
  std::string name;
  ExprPtr default_value;
  SourceLoc loc;
};

enum class ExprKind {
  number,            // number
  string,            // text
  boolean,           // boolean
  undef,
  identifier,        // text
  range,             // items: begin, end, step (step null for [begin:end])
  vector,            // items: elements (plain expressions or list-comprehension elements)
  unary,             // op, items[0]
  binary,            // op, items[0], items[1] (&& and || short-circuit)
  ternary,           // items: condition, then, else
  call,              // items[0] callee (usually an identifier), args
  index,             // items[0][items[1]]
  member,            // items[0].text (x, y or z)
  let,               // args: bindings (in order), items[0] body
  assert_,           // args, items[0] body (null when the expression is empty)
  echo,              // args, items[0] body (null when the expression is empty)
  function_literal,  // params, items[0] body
  // List-comprehension elements; they appear only as vector elements (or nested in one another).
  lc_for,            // args: bindings (several = nested loops), items[0] element
  lc_for_c,          // args: init, update: step bindings, items: condition, element
  lc_if,             // items: condition, then, else (else null when absent)
  lc_each,           // items[0]
  lc_let,            // args: bindings, items[0] element
};

enum class Op { neg, logical_not, add, sub, mul, div, mod, pow, lt, le, gt, ge, eq, ne, logical_and, logical_or };

// The operator's spelling ("+", "&&", ...).
const char* op_text(Op op);

struct Expr {
  ExprKind kind = ExprKind::undef;
  SourceLoc loc;
  Op op = Op::add;
  double number = 0;
  bool boolean = false;
  std::string text;
  std::vector<ExprPtr> items;
  std::vector<Argument> args;
  std::vector<Argument> update;
  std::vector<Parameter> params;

  const Expr* item(std::size_t i) const { return i < items.size() ? items[i].get() : nullptr; }
};

// Modifier characters before a module instantiation.
struct Modifiers {
  bool disable = false;     // '*': not evaluated at all
  bool root = false;        // '!': only this subtree is the result
  bool highlight = false;   // '#': part of the result (OpenSCAD also shows it in red)
  bool background = false;  // '%': not part of the result (shown transparent by OpenSCAD)
};

enum class StmtKind {
  assignment,     // text = expr;
  module_def,     // module text(params) body
  function_def,   // function text(params) = expr;
  instantiation,  // modifiers text(args) body   (body: the children; `;` = none)
  if_else,        // modifiers if (expr) body [else else_body]
  block,          // { body } at statement level: no new scope (as OpenSCAD)
  include,        // include <text>
  use,            // use <text>
};

struct Stmt {
  StmtKind kind = StmtKind::block;
  SourceLoc loc;
  std::string text;  // variable, module or function name; include/use path as written
  ExprPtr expr;      // assignment value, function body, if condition
  std::vector<Argument> args;
  std::vector<Parameter> params;
  std::vector<StmtPtr> body;
  std::vector<StmtPtr> else_body;
  bool has_else = false;
  bool braces = false;       // body written in { } (formatters keep it)
  bool else_braces = false;
  Modifiers modifiers;
};

struct Comment {
  std::string text;  // including the // or /* */ markers
  SourceLoc loc;
};

// One parsed file.
struct Program {
  std::string file;
  std::vector<StmtPtr> statements;
  std::vector<Comment> comments;  // in source order, for formatters and the editor
};

// Prints an expression the way OpenSCAD 2021.01 prints it (echo of a function literal,
// assertion messages): fully parenthesised binary operators, strings escaped.
std::string to_source(const Expr& e);
std::string to_source(const std::vector<Argument>& args);
std::string to_source(const std::vector<Parameter>& params);

}  // namespace r3d::lang
