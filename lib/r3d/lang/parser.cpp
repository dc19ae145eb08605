#include "r3d/lang/parser.h"

#include "r3d/lang/lexer.h"

#include <utility>

namespace r3d::lang {
namespace {

bool is_lc(const Expr& e) {
  switch (e.kind) {
    case ExprKind::lc_for:
    case ExprKind::lc_for_c:
    case ExprKind::lc_if:
    case ExprKind::lc_each:
    case ExprKind::lc_let:
      return true;
    default:
      return false;
  }
}

class Parser {
 public:
  Parser(std::vector<Token> toks, std::string file) : toks_(std::move(toks)), file_(std::move(file)) {}

  std::vector<StmtPtr> statements_until_end() {
    std::vector<StmtPtr> out;
    while (!at(Tok::end)) {
      if (at(Tok::rbrace)) fail("unexpected '}'");
      if (auto s = statement()) out.push_back(std::move(s));
    }
    return out;
  }

  ExprPtr whole_expression() {
    ExprPtr e = expr();
    if (!at(Tok::end)) fail("unexpected " + describe(peek()) + " after the expression");
    return e;
  }

  StmtPtr whole_assignment() {
    if (!at(Tok::identifier) || peek(1).kind != Tok::assign) fail("expected 'name=value'");
    const Token& name = next();
    next();
    auto s = std::make_shared<Stmt>();
    s->kind = StmtKind::assignment;
    s->loc = loc(name);
    s->text = name.text;
    s->expr = expr();
    accept(Tok::semicolon);
    if (!at(Tok::end)) fail("unexpected " + describe(peek()) + " after the value");
    return s;
  }

 private:
  std::vector<Token> toks_;
  std::string file_;
  std::size_t p_ = 0;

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

  StmtPtr statement() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::semicolon:
        next();
        return nullptr;
      case Tok::lbrace: {
        auto s = std::make_shared<Stmt>();
        s->kind = StmtKind::block;
        s->loc = loc(t);
        s->braces = true;
        s->body = block();
        return s;
      }
      case Tok::kw_module:
        if (peek(1).kind == Tok::identifier) return module_def();
        break;
      case Tok::kw_function:
        if (peek(1).kind == Tok::identifier) return function_def();
        break;
      case Tok::include:
      case Tok::use: {
        auto s = std::make_shared<Stmt>();
        s->kind = t.kind == Tok::include ? StmtKind::include : StmtKind::use;
        s->loc = loc(t);
        s->text = t.text;
        next();
        return s;
      }
      case Tok::identifier:
        if (peek(1).kind == Tok::assign) return assignment();
        break;
      default:
        break;
    }
    return instantiation();
  }

  // '{' statements '}'
  std::vector<StmtPtr> block() {
    expect(Tok::lbrace, "{");
    std::vector<StmtPtr> out;
    while (!at(Tok::rbrace)) {
      if (at(Tok::end)) fail_expected("'}'");
      if (auto s = statement()) out.push_back(std::move(s));
    }
    next();
    return out;
  }

  StmtPtr assignment() {
    const Token& name = next();
    auto s = std::make_shared<Stmt>();
    s->kind = StmtKind::assignment;
    s->loc = loc(name);
    s->text = name.text;
    next();  // '='
    s->expr = expr();
    expect(Tok::semicolon, ";");
    return s;
  }

  StmtPtr module_def() {
    auto s = std::make_shared<Stmt>();
    s->kind = StmtKind::module_def;
    s->loc = loc(next());
    s->text = next().text;
    s->params = parameters();
    if (at(Tok::lbrace)) {
      s->braces = true;
      s->body = block();
    } else if (auto b = statement()) {
      s->body.push_back(std::move(b));
    }
    return s;
  }

  StmtPtr function_def() {
    auto s = std::make_shared<Stmt>();
    s->kind = StmtKind::function_def;
    s->loc = loc(next());
    s->text = next().text;
    s->params = parameters();
    expect(Tok::assign, "=");
    s->expr = expr();
    expect(Tok::semicolon, ";");
    return s;
  }

  bool at_module_name() const {
    switch (peek().kind) {
      case Tok::identifier:
      case Tok::kw_for:
      case Tok::kw_let:
      case Tok::kw_assert:
      case Tok::kw_echo:
      case Tok::kw_each:
        return true;
      default:
        return false;
    }
  }

  StmtPtr instantiation() {
    Modifiers mods;
    const Token& first = peek();
    for (;;) {
      if (accept(Tok::bang)) mods.root = true;
      else if (accept(Tok::hash)) mods.highlight = true;
      else if (accept(Tok::percent)) mods.background = true;
      else if (accept(Tok::star)) mods.disable = true;
      else break;
    }
    auto s = std::make_shared<Stmt>();
    s->modifiers = mods;
    if (at(Tok::kw_if)) {
      s->kind = StmtKind::if_else;
      s->loc = loc(next());
      expect(Tok::lparen, "(");
      s->expr = expr();
      expect(Tok::rparen, ")");
      s->braces = child_statement(s->body);
      if (accept(Tok::kw_else)) {
        s->has_else = true;
        s->else_braces = child_statement(s->else_body);
      }
      return s;
    }
    if (!at_module_name()) {
      if (&first != &peek()) fail_expected("a module instantiation");
      if (at(Tok::end)) fail("unexpected end of input");
      fail("unexpected " + describe(peek()));
    }
    const Token& name = next();
    s->kind = StmtKind::instantiation;
    s->loc = loc(name);
    s->text = name.text;
    if (!at(Tok::lparen)) fail_expected("'('");
    s->args = arguments(Tok::rparen);
    s->braces = child_statement(s->body);
    return s;
  }

  // ';' | '{' statements '}' | instantiation. Returns whether braces were used.
  bool child_statement(std::vector<StmtPtr>& out) {
    if (accept(Tok::semicolon)) return false;
    if (at(Tok::lbrace)) {
      out = block();
      return true;
    }
    out.push_back(instantiation());
    return false;
  }

  // ---- argument and parameter lists ----

  // '(' [arg {',' arg}] [','] ')' where arg is expr or name '=' expr; several commas in a row
  // are accepted, as OpenSCAD's grammar does. Stops at `close` (consumed).
  std::vector<Argument> arguments(Tok close) {
    expect(Tok::lparen, "(");
    auto args = argument_list();
    if (close == Tok::rparen) expect(Tok::rparen, ")");
    return args;
  }

  std::vector<Argument> argument_list() {
    std::vector<Argument> args;
    if (at(Tok::rparen) || at(Tok::semicolon)) return args;
    for (;;) {
      Argument a;
      a.loc = loc(peek());
      if (at(Tok::identifier) && peek(1).kind == Tok::assign) {
        a.name = next().text;
        next();
      }
      a.value = expr();
      args.push_back(std::move(a));
      if (!at(Tok::comma)) break;
      while (accept(Tok::comma)) {}
      if (at(Tok::rparen) || at(Tok::semicolon)) break;
    }
    return args;
  }

  std::vector<Parameter> parameters() {
    expect(Tok::lparen, "(");
    std::vector<Parameter> params;
    while (!at(Tok::rparen)) {
      Parameter p;
      if (!at(Tok::identifier)) fail_expected("a parameter name");
      p.loc = loc(peek());
      p.name = next().text;
      if (accept(Tok::assign)) p.default_value = expr();
      params.push_back(std::move(p));
      if (!at(Tok::comma)) break;
      while (accept(Tok::comma)) {}
    }
    expect(Tok::rparen, ")");
    return params;
  }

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

  ExprPtr expr() {
    ExprPtr c = logic_or();
    if (at(Tok::question)) {
      const Token& q = next();
      auto e = node(ExprKind::ternary, q);
      ExprPtr a = expr();
      expect(Tok::colon, ":");
      ExprPtr b = expr();
      e->items = {std::move(c), std::move(a), std::move(b)};
      return e;
    }
    return c;
  }

  ExprPtr logic_or() {
    ExprPtr a = logic_and();
    while (at(Tok::logical_or)) {
      const Token& t = next();
      a = binary(Op::logical_or, t, a, logic_and());
    }
    return a;
  }
  ExprPtr logic_and() {
    ExprPtr a = equality();
    while (at(Tok::logical_and)) {
      const Token& t = next();
      a = binary(Op::logical_and, t, a, equality());
    }
    return a;
  }
  ExprPtr equality() {
    ExprPtr a = comparison();
    while (at(Tok::eq) || at(Tok::ne)) {
      const Token& t = next();
      a = binary(t.kind == Tok::eq ? Op::eq : Op::ne, t, a, comparison());
    }
    return a;
  }
  ExprPtr comparison() {
    ExprPtr a = additive();
    for (;;) {
      Op op;
      switch (peek().kind) {
        case Tok::lt: op = Op::lt; break;
        case Tok::le: op = Op::le; break;
        case Tok::gt: op = Op::gt; break;
        case Tok::ge: op = Op::ge; break;
        default: return a;
      }
      const Token& t = next();
      a = binary(op, t, a, additive());
    }
  }
  ExprPtr additive() {
    ExprPtr a = multiplicative();
    while (at(Tok::plus) || at(Tok::minus)) {
      const Token& t = next();
      a = binary(t.kind == Tok::plus ? Op::add : Op::sub, t, a, multiplicative());
    }
    return a;
  }
  ExprPtr multiplicative() {
    ExprPtr a = unary();
    for (;;) {
      Op op;
      switch (peek().kind) {
        case Tok::star: op = Op::mul; break;
        case Tok::slash: op = Op::div; break;
        case Tok::percent: op = Op::mod; break;
        default: return a;
      }
      const Token& t = next();
      a = binary(op, t, a, unary());
    }
  }
  ExprPtr unary() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::minus:
      case Tok::bang: {
        next();
        auto e = node(ExprKind::unary, t);
        e->op = t.kind == Tok::minus ? Op::neg : Op::logical_not;
        e->items = {unary()};
        return e;
      }
      case Tok::plus:  // OpenSCAD drops a unary plus
        next();
        return unary();
      case Tok::kw_function:
        if (peek(1).kind == Tok::lparen) {
          next();
          auto e = node(ExprKind::function_literal, t);
          e->params = parameters();
          e->items = {expr()};
          return e;
        }
        break;
      case Tok::kw_let: {
        next();
        auto e = node(ExprKind::let, t);
        e->args = arguments(Tok::rparen);
        e->items = {expr()};
        return e;
      }
      case Tok::kw_assert:
      case Tok::kw_echo: {
        next();
        auto e = node(t.kind == Tok::kw_assert ? ExprKind::assert_ : ExprKind::echo, t);
        e->args = arguments(Tok::rparen);
        e->items = {can_start_expression() ? expr() : nullptr};
        return e;
      }
      default:
        break;
    }
    return power();
  }
  ExprPtr power() {
    ExprPtr base = postfix();
    if (at(Tok::caret)) {
      const Token& t = next();
      return binary(Op::pow, t, base, unary());
    }
    return base;
  }

  bool can_start_expression() const {
    switch (peek().kind) {
      case Tok::number: case Tok::string: case Tok::identifier: case Tok::kw_true:
      case Tok::kw_false: case Tok::kw_undef: case Tok::lparen: case Tok::lbracket:
      case Tok::minus: case Tok::plus: case Tok::bang: case Tok::kw_function:
      case Tok::kw_let: case Tok::kw_assert: case Tok::kw_echo:
        return true;
      default:
        return false;
    }
  }

  ExprPtr postfix() {
    ExprPtr e = primary();
    for (;;) {
      const Token& t = peek();
      if (t.kind == Tok::lparen) {
        auto c = node(ExprKind::call, t);
        c->loc = e->loc;
        c->items = {e};
        c->args = arguments(Tok::rparen);
        e = c;
      } else if (t.kind == Tok::lbracket) {
        next();
        auto i = node(ExprKind::index, t);
        i->items = {e, expr()};
        expect(Tok::rbracket, "]");
        e = i;
      } else if (t.kind == Tok::dot) {
        next();
        if (!at(Tok::identifier)) fail_expected("a member name");
        auto m = node(ExprKind::member, t);
        m->text = next().text;
        m->items = {e};
        e = m;
      } else {
        return e;
      }
    }
  }

  ExprPtr primary() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::number: {
        next();
        auto e = node(ExprKind::number, t);
        e->number = t.number;
        return e;
      }
      case Tok::string: {
        next();
        auto e = node(ExprKind::string, t);
        e->text = t.text;
        return e;
      }
      case Tok::kw_true:
      case Tok::kw_false: {
        next();
        auto e = node(ExprKind::boolean, t);
        e->boolean = t.kind == Tok::kw_true;
        return e;
      }
      case Tok::kw_undef:
        next();
        return node(ExprKind::undef, t);
      case Tok::identifier: {
        next();
        auto e = node(ExprKind::identifier, t);
        e->text = t.text;
        return e;
      }
      case Tok::lparen: {
        next();
        ExprPtr e = expr();
        expect(Tok::rparen, ")");
        return e;
      }
      case Tok::lbracket:
        return vector_or_range();
      default:
        fail_expected("an expression");
    }
  }

  ExprPtr vector_or_range() {
    const Token& open = next();
    auto v = node(ExprKind::vector, open);
    if (at(Tok::comma)) {
      while (accept(Tok::comma)) {}
      expect(Tok::rbracket, "]");
      return v;
    }
    if (accept(Tok::rbracket)) return v;
    ExprPtr first = element();
    if (!is_lc(*first) && at(Tok::colon)) {
      next();
      auto r = node(ExprKind::range, open);
      ExprPtr second = expr();
      if (accept(Tok::colon)) {
        ExprPtr third = expr();
        r->items = {first, third, second};
      } else {
        r->items = {first, second, nullptr};
      }
      expect(Tok::rbracket, "]");
      return r;
    }
    v->items.push_back(first);
    for (;;) {
      if (accept(Tok::rbracket)) return v;
      if (!at(Tok::comma)) fail_expected("',' or ']'");
      while (accept(Tok::comma)) {}
      if (accept(Tok::rbracket)) return v;
      v->items.push_back(element());
    }
  }

  // A vector element: a list-comprehension element or an expression.
  ExprPtr element() {
    const Token& t = peek();
    switch (t.kind) {
      case Tok::kw_for: return lc_for();
      case Tok::kw_if: {
        next();
        auto e = node(ExprKind::lc_if, t);
        expect(Tok::lparen, "(");
        ExprPtr c = expr();
        expect(Tok::rparen, ")");
        ExprPtr a = element();
        ExprPtr b = accept(Tok::kw_else) ? element() : nullptr;
        e->items = {c, a, b};
        return e;
      }
      case Tok::kw_each: {
        next();
        auto e = node(ExprKind::lc_each, t);
        e->items = {element()};
        return e;
      }
      case Tok::kw_let: {
        next();
        auto args = arguments(Tok::rparen);
        ExprPtr body = element();
        auto e = node(is_lc(*body) ? ExprKind::lc_let : ExprKind::let, t);
        e->args = std::move(args);
        e->items = {body};
        return e;
      }
      case Tok::lparen: {
        Tok k = peek(1).kind;
        if (k == Tok::kw_for || k == Tok::kw_if || k == Tok::kw_each || k == Tok::kw_let) {
          std::size_t save = p_;
          next();
          ExprPtr inner = element();
          if (is_lc(*inner) && accept(Tok::rparen)) return inner;
          p_ = save;
        }
        return expr();
      }
      default:
        return expr();
    }
  }

  ExprPtr lc_for() {
    const Token& t = next();
    expect(Tok::lparen, "(");
    auto init = argument_list();
    if (accept(Tok::semicolon)) {
      auto e = node(ExprKind::lc_for_c, t);
      e->args = std::move(init);
      ExprPtr cond = expr();
      expect(Tok::semicolon, ";");
      e->update = argument_list();
      expect(Tok::rparen, ")");
      e->items = {cond, element()};
      check_bindings(e->args);
      check_bindings(e->update);
      return e;
    }
    expect(Tok::rparen, ")");
    auto e = node(ExprKind::lc_for, t);
    e->args = std::move(init);
    check_bindings(e->args);
    e->items = {element()};
    return e;
  }

  void check_bindings(const std::vector<Argument>& args) {
    for (const auto& a : args)
      if (a.name.empty()) throw ParseError("expected 'name = value' in the for loop", a.loc);
  }
};

Parser make_parser(std::string_view text, const std::string& filename, std::vector<Comment>* comments) {
  LexResult lr = lex(text, filename);
  if (comments) *comments = std::move(lr.comments);
  return Parser(std::move(lr.tokens), filename);
}

}  // namespace

Program parse(std::string_view text, const std::string& filename) {
  Program prog;
  prog.file = filename;
  Parser p = make_parser(text, filename, &prog.comments);
  prog.statements = p.statements_until_end();
  return prog;
}

ExprPtr parse_expression(std::string_view text, const std::string& filename) {
  return make_parser(text, filename, nullptr).whole_expression();
}

StmtPtr parse_assignment(std::string_view text, const std::string& filename) {
  return make_parser(text, filename, nullptr).whole_assignment();
}

}  // namespace r3d::lang
