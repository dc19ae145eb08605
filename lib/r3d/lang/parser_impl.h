// The parser's internals, shared by parser.cpp (statements) and parse_expr.cpp (expressions).
#pragma once

#include "r3d/lang/ast.h"
#include "r3d/lang/lexer.h"

#include <string>
#include <utility>
#include <vector>

namespace r3d::lang::detail {

bool is_lc(const Expr& e);

class Parser {
 public:
  Parser(std::vector<Token> toks, std::string file) : toks_(std::move(toks)), file_(std::move(file)) {}

  std::vector<StmtPtr> statements_until_end();

  ExprPtr whole_expression();

  StmtPtr whole_assignment();

 private:
  std::vector<Token> toks_;
  std::string file_;
  std::size_t p_ = 0;
  int depth_ = 0;

  // Nesting guard: pathological input ("((((...") is a ParseError, not a stack overflow.
  static constexpr int kMaxNesting = 2000;
  struct Nest {
    Parser* p;
    explicit Nest(Parser* parser) : p(parser) {
      if (++p->depth_ > kMaxNesting) p->fail("expressions or statements are nested too deeply");
    }
    ~Nest() { --p->depth_; }
  };

  const Token& peek(std::size_t k = 0) const {
    std::size_t i = p_ + k;
    return i < toks_.size() ? toks_[i] : toks_.back();
  }
  bool at(Tok k) const { return peek().kind == k; }
  const Token& next() {
    const Token& t = peek();
    if (p_ < toks_.size() - 1) ++p_;
    return t;
  }
  bool accept(Tok k) {
    if (!at(k)) return false;
    next();
    return true;
  }
  SourceLoc loc(const Token& t) const { return SourceLoc{file_, t.line, t.column}; }

  [[noreturn]] void fail(const std::string& msg) const { throw ParseError(msg, loc(peek())); }
  [[noreturn]] void fail_expected(const std::string& what) const {
    if (at(Tok::end)) fail("expected " + what + " at end of input");
    fail("expected " + what + " before " + describe(peek()));
  }
  const Token& expect(Tok k, const char* spelling) {
    if (!at(k)) fail_expected(std::string("'") + spelling + "'");
    return next();
  }

  // ---- statements ----

  StmtPtr statement();

  // '{' statements '}'
  std::vector<StmtPtr> block();

  StmtPtr assignment();

  StmtPtr module_def();

  StmtPtr function_def();

  bool at_module_name() const;

  StmtPtr instantiation();

  // ';' | '{' statements '}' | instantiation. Returns whether braces were used.
  bool child_statement(std::vector<StmtPtr>& out);

  // ---- argument and parameter lists ----

  // '(' [arg {',' arg}] [','] ')' where arg is expr or name '=' expr; several commas in a row
  // are accepted, as OpenSCAD's grammar does. Stops at `close` (consumed).
  std::vector<Argument> arguments(Tok close);

  std::vector<Argument> argument_list();

  std::vector<Parameter> parameters();

  // ---- expressions ----

  std::shared_ptr<Expr> node(ExprKind k, const Token& t) {
    auto e = std::make_shared<Expr>();
    e->kind = k;
    e->loc = loc(t);
    return e;
  }
  ExprPtr binary(Op op, const Token& t, ExprPtr a, ExprPtr b) {
    auto e = node(ExprKind::binary, t);
    e->op = op;
    e->items = {std::move(a), std::move(b)};
    return e;
  }

  ExprPtr expr();

  ExprPtr logic_or();
  ExprPtr logic_and();
  ExprPtr equality();
  ExprPtr comparison();
  ExprPtr additive();
  ExprPtr multiplicative();
  ExprPtr unary();
  ExprPtr power();

  bool can_start_expression() const;

  ExprPtr postfix();

  ExprPtr primary();

  ExprPtr vector_or_range();

  // A vector element: a list-comprehension element or an expression.
  ExprPtr element();

  ExprPtr lc_for();

  void check_bindings(const std::vector<Argument>& args);
};

}  // namespace r3d::lang::detail
