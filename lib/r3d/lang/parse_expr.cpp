// Expressions, vectors and list comprehensions (OpenSCAD 2021.01's grammar and precedence:
// ?: < || < && < == != < comparisons < + - < * / % < unary - ! < ^ < postfix () [] .).
#include "r3d/lang/parser_impl.h"

namespace r3d::lang::detail {

ExprPtr Parser::expr() {
  Nest nest(this);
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

ExprPtr Parser::logic_or() {
  ExprPtr a = logic_and();
  while (at(Tok::logical_or)) {
    const Token& t = next();
    a = binary(Op::logical_or, t, a, logic_and());
  }
  return a;
}

ExprPtr Parser::logic_and() {
  ExprPtr a = equality();
  while (at(Tok::logical_and)) {
    const Token& t = next();
    a = binary(Op::logical_and, t, a, equality());
  }
  return a;
}

ExprPtr Parser::equality() {
  ExprPtr a = comparison();
  while (at(Tok::eq) || at(Tok::ne)) {
    const Token& t = next();
    a = binary(t.kind == Tok::eq ? Op::eq : Op::ne, t, a, comparison());
  }
  return a;
}

ExprPtr Parser::comparison() {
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

ExprPtr Parser::additive() {
  ExprPtr a = multiplicative();
  while (at(Tok::plus) || at(Tok::minus)) {
    const Token& t = next();
    a = binary(t.kind == Tok::plus ? Op::add : Op::sub, t, a, multiplicative());
  }
  return a;
}

ExprPtr Parser::multiplicative() {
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

ExprPtr Parser::unary() {
  Nest nest(this);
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

ExprPtr Parser::power() {
  ExprPtr base = postfix();
  if (at(Tok::caret)) {
    const Token& t = next();
    return binary(Op::pow, t, base, unary());
  }
  return base;
}

bool Parser::can_start_expression() const {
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

ExprPtr Parser::postfix() {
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

ExprPtr Parser::primary() {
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

ExprPtr Parser::vector_or_range() {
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

ExprPtr Parser::element() {
  Nest nest(this);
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

ExprPtr Parser::lc_for() {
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

void Parser::check_bindings(const std::vector<Argument>& args) {
  for (const auto& a : args)
    if (a.name.empty()) throw ParseError("expected 'name = value' in the for loop", a.loc);
}

}  // namespace r3d::lang::detail
