#include "r3d/lang/parser.h"

#include "r3d/lang/parser_impl.h"

#include <utility>

namespace r3d::lang {
namespace detail {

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

std::vector<StmtPtr> Parser::statements_until_end() {
  std::vector<StmtPtr> out;
  while (!at(Tok::end)) {
    if (at(Tok::rbrace)) fail("unexpected '}'");
    if (auto s = statement()) out.push_back(std::move(s));
  }
  return out;
}

ExprPtr Parser::whole_expression() {
  ExprPtr e = expr();
  if (!at(Tok::end)) fail("unexpected " + describe(peek()) + " after the expression");
  return e;
}

StmtPtr Parser::whole_assignment() {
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

StmtPtr Parser::statement() {
  Nest nest(this);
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

std::vector<StmtPtr> Parser::block() {
  expect(Tok::lbrace, "{");
  std::vector<StmtPtr> out;
  while (!at(Tok::rbrace)) {
    if (at(Tok::end)) fail_expected("'}'");
    if (auto s = statement()) out.push_back(std::move(s));
  }
  next();
  return out;
}

StmtPtr Parser::assignment() {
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

StmtPtr Parser::module_def() {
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

StmtPtr Parser::function_def() {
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

bool Parser::at_module_name() const {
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

StmtPtr Parser::instantiation() {
  Nest nest(this);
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

bool Parser::child_statement(std::vector<StmtPtr>& out) {
  if (accept(Tok::semicolon)) return false;
  if (at(Tok::lbrace)) {
    out = block();
    return true;
  }
  if (!at_module_name() && !at(Tok::kw_if) && !at(Tok::bang) && !at(Tok::hash) && !at(Tok::percent) &&
      !at(Tok::star))
    fail_expected("';'");
  out.push_back(instantiation());
  return false;
}

std::vector<Argument> Parser::arguments(Tok close) {
  expect(Tok::lparen, "(");
  auto args = argument_list();
  if (close == Tok::rparen) expect(Tok::rparen, ")");
  return args;
}

std::vector<Argument> Parser::argument_list() {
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

std::vector<Parameter> Parser::parameters() {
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

}  // namespace detail

namespace {
using detail::Parser;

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
