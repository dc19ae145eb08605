#include "r3d/lang/ast.h"

#include "r3d/lang/number_format.h"

#include <cmath>

namespace r3d::lang {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default: out += c;
    }
  }
  return out + "\"";
}

std::string print(const Expr* e) { return e ? to_source(*e) : std::string(); }

// The operand of a call, index or member access: in parentheses unless it is one token or
// brackets itself, so that `(200).r` does not print as `200.r` (the number "200." then "r") and
// `(-x).y`, `(function(x) x)(1)` keep their meaning.
std::string print_postfix_operand(const Expr* e) {
  if (!e) return {};
  switch (e->kind) {
    case ExprKind::identifier:
    case ExprKind::string:
    case ExprKind::boolean:
    case ExprKind::undef:
    case ExprKind::vector:
    case ExprKind::range:
    case ExprKind::binary:   // prints its own parentheses
    case ExprKind::ternary:  // likewise
    case ExprKind::call:
    case ExprKind::index:
    case ExprKind::member: return to_source(*e);
    case ExprKind::number:  // "inf" (a literal too large for a double) is one word
      return std::isfinite(e->number) ? "(" + to_source(*e) + ")" : to_source(*e);
    default: return "(" + to_source(*e) + ")";
  }
}

// An operand of a unary or binary operator, or a ternary's condition: let, assert, echo and function literals
// take everything after them as their body, so they go in parentheses (`(let(a = 1) a) + b`).
std::string print_operand(const Expr* e) {
  if (!e) return {};
  switch (e->kind) {
    case ExprKind::let:
    case ExprKind::assert_:
    case ExprKind::echo:
    case ExprKind::function_literal: return "(" + to_source(*e) + ")";
    default: return to_source(*e);
  }
}

// OpenSCAD prints `for (a = x, b = y) e` as nested loops.
std::string print_for(const std::vector<Argument>& args, std::size_t i, const Expr* body) {
  if (i >= args.size()) return print(body);
  return "for(" + args[i].name + " = " + print(args[i].value.get()) + ") (" + print_for(args, i + 1, body) + ")";
}

}  // namespace

const char* op_text(Op op) {
  switch (op) {
    case Op::neg: return "-";
    case Op::logical_not: return "!";
    case Op::add: return "+";
    case Op::sub: return "-";
    case Op::mul: return "*";
    case Op::div: return "/";
    case Op::mod: return "%";
    case Op::pow: return "^";
    case Op::lt: return "<";
    case Op::le: return "<=";
    case Op::gt: return ">";
    case Op::ge: return ">=";
    case Op::eq: return "==";
    case Op::ne: return "!=";
    case Op::logical_and: return "&&";
    case Op::logical_or: return "||";
  }
  return "?";
}

std::string to_source(const std::vector<Argument>& args) {
  std::string s;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (i) s += ", ";
    if (!args[i].name.empty()) s += args[i].name + " = ";
    s += print(args[i].value.get());
  }
  return s;
}

std::string to_source(const std::vector<Parameter>& params) {
  std::string s;
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (i) s += ", ";
    s += params[i].name;
    if (params[i].default_value) s += " = " + print(params[i].default_value.get());
  }
  return s;
}

std::string to_source(const Expr& e) {
  switch (e.kind) {
    case ExprKind::number: return format_number(e.number);
    case ExprKind::string: return quoted(e.text);
    case ExprKind::boolean: return e.boolean ? "true" : "false";
    case ExprKind::undef: return "undef";
    case ExprKind::identifier: return e.text;
    case ExprKind::range:
      if (e.item(2))
        return "[" + print(e.item(0)) + " : " + print(e.item(2)) + " : " + print(e.item(1)) + "]";
      return "[" + print(e.item(0)) + " : " + print(e.item(1)) + "]";
    case ExprKind::vector: {
      std::string s = "[";
      for (std::size_t i = 0; i < e.items.size(); ++i) {
        if (i) s += ", ";
        s += print(e.item(i));
      }
      return s + "]";
    }
    case ExprKind::unary: return std::string(op_text(e.op)) + print_operand(e.item(0));
    case ExprKind::binary: {
      // `^` binds tighter than a sign on its left: (-2) ^ 2 is not -2 ^ 2, which is -(2 ^ 2).
      // (OpenSCAD prints both as `(-2 ^ 2)`; the meaning is kept here.)
      const Expr* left = e.item(0);
      const bool wrap = e.op == Op::pow && left && left->kind == ExprKind::unary;
      const std::string l = wrap ? "(" + to_source(*left) + ")" : print_operand(left);
      return "(" + l + " " + op_text(e.op) + " " + print_operand(e.item(1)) + ")";
    }
    case ExprKind::ternary:
      // The branches as OpenSCAD prints them, a let, echo, assert or function literal without
      // parentheses: the meaning stays, as `:` ends the first and the ternary's ")" the second.
      // The condition keeps them (`(function(y) y) ? 1 : 2` is not `function(y) (y ? 1 : 2)`).
      return "(" + print_operand(e.item(0)) + " ? " + print(e.item(1)) + " : " + print(e.item(2)) + ")";
    case ExprKind::call: return print_postfix_operand(e.item(0)) + "(" + to_source(e.args) + ")";
    case ExprKind::index: return print_postfix_operand(e.item(0)) + "[" + print(e.item(1)) + "]";
    case ExprKind::member: {
      // A name may start with a digit (OpenSCAD's rule); `.9re` would read as the number .9.
      const bool digit = !e.text.empty() && e.text[0] >= '0' && e.text[0] <= '9';
      return print_postfix_operand(e.item(0)) + (digit ? ". " : ".") + e.text;
    }
    case ExprKind::let: return "let(" + to_source(e.args) + ") " + print(e.item(0));
    case ExprKind::assert_:
    case ExprKind::echo: {
      std::string s = std::string(e.kind == ExprKind::assert_ ? "assert(" : "echo(") + to_source(e.args) + ")";
      if (e.item(0)) s += " " + print(e.item(0));
      return s;
    }
    case ExprKind::function_literal: return "function(" + to_source(e.params) + ") " + print(e.item(0));
    case ExprKind::lc_for:
      if (e.args.empty()) return "for() (" + print(e.item(0)) + ")";  // one pass, no bindings
      return print_for(e.args, 0, e.item(0));
    case ExprKind::lc_for_c:
      return "for(" + to_source(e.args) + ";" + print(e.item(0)) + ";" + to_source(e.update) + ") " +
             print(e.item(1));
    case ExprKind::lc_if: {
      std::string s = "if(" + print(e.item(0)) + ") (" + print(e.item(1)) + ")";
      if (e.item(2)) s += " else (" + print(e.item(2)) + ")";
      return s;
    }
    case ExprKind::lc_each: return "each (" + print(e.item(0)) + ")";
    case ExprKind::lc_let: return "let(" + to_source(e.args) + ") " + print(e.item(0));
  }
  return "";
}

}  // namespace r3d::lang
