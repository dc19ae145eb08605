// Tokens of OpenSCAD's language (2021.01's lexer rules).
#pragma once

#include "r3d/lang/ast.h"

#include <string>
#include <string_view>
#include <vector>

namespace r3d::lang {

enum class Tok {
  end, number, string, identifier,
  kw_module, kw_function, kw_if, kw_else, kw_for, kw_let, kw_assert, kw_echo, kw_each,
  kw_true, kw_false, kw_undef,
  include, use,  // `include <path>` / `use <path>`: text is the path
  lparen, rparen, lbracket, rbracket, lbrace, rbrace,
  semicolon, comma, dot, colon, question, assign,
  plus, minus, star, slash, percent, caret, bang, hash,
  lt, le, gt, ge, eq, ne, logical_and, logical_or,
};

struct Token {
  Tok kind = Tok::end;
  int line = 0, column = 0;  // 1-based; columns count bytes
  std::string text;          // identifier name, string contents (unescaped), include path, spelling
  double number = 0;
};

struct LexResult {
  std::vector<Token> tokens;  // ends with Tok::end
  std::vector<Comment> comments;
};

// Throws ParseError (file:line:col) for a character that starts no token, an unterminated
// string or comment.
LexResult lex(std::string_view text, const std::string& filename);

// How a token is named in messages: 'cube', '12', "\"abc\"", 'end of input'.
std::string describe(const Token& t);

}  // namespace r3d::lang
