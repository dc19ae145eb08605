#include "r3d/lang/lexer.h"

#include <catch2/catch.hpp>

using namespace r3d;
using namespace r3d::lang;

namespace {
std::vector<Tok> kinds(const std::string& s) {
  std::vector<Tok> out;
  for (const auto& t : lex(s, "t.scad").tokens) out.push_back(t.kind);
  return out;
}
}  // namespace

TEST_CASE("lexer: numbers in OpenSCAD's forms", "[lang][lexer]") {
  auto toks = lex("1 2.5 .5 3. 1e3 2E-2 7e+1", "t.scad").tokens;
  REQUIRE(toks.size() == 8);
  CHECK(toks[0].number == 1);
  CHECK(toks[1].number == 2.5);
  CHECK(toks[2].number == 0.5);
  CHECK(toks[3].number == 3);
  CHECK(toks[4].number == 1000);
  CHECK(toks[5].number == 0.02);
  CHECK(toks[6].number == 70);
  CHECK(toks[7].kind == Tok::end);
}

TEST_CASE("lexer: identifiers, keywords and $variables", "[lang][lexer]") {
  auto toks = lex("module foo $fn for let each true undef intersection_for", "t.scad").tokens;
  CHECK(toks[0].kind == Tok::kw_module);
  CHECK(toks[1].kind == Tok::identifier);
  CHECK(toks[2].kind == Tok::identifier);
  CHECK(toks[2].text == "$fn");
  CHECK(toks[3].kind == Tok::kw_for);
  CHECK(toks[4].kind == Tok::kw_let);
  CHECK(toks[5].kind == Tok::kw_each);
  CHECK(toks[6].kind == Tok::kw_true);
  CHECK(toks[7].kind == Tok::kw_undef);
  CHECK(toks[8].kind == Tok::identifier);
}

TEST_CASE("lexer: operators", "[lang][lexer]") {
  CHECK(kinds("<= >= == != && || ! < > ^ % ? :") ==
        std::vector<Tok>{Tok::le, Tok::ge, Tok::eq, Tok::ne, Tok::logical_and, Tok::logical_or, Tok::bang, Tok::lt,
                         Tok::gt, Tok::caret, Tok::percent, Tok::question, Tok::colon, Tok::end});
}

TEST_CASE("lexer: string escapes", "[lang][lexer]") {
  auto toks = lex(R"("a\"b\\c\n\t\x41\u00e9\U01F600\q")", "t.scad").tokens;
  REQUIRE(toks[0].kind == Tok::string);
  CHECK(toks[0].text == "a\"b\\c\n\tA\xc3\xa9\xf0\x9f\x98\x80q");
}

TEST_CASE("lexer: line and column of every token, comments kept", "[lang][lexer]") {
  auto r = lex("a = 1; // one\n/* two\n lines */  cube();", "t.scad");
  REQUIRE(r.tokens.size() >= 8);
  CHECK(r.tokens[0].line == 1);
  CHECK(r.tokens[0].column == 1);
  CHECK(r.tokens[2].column == 5);
  CHECK(r.tokens[4].text == "cube");
  CHECK(r.tokens[4].line == 3);
  CHECK(r.tokens[4].column == 12);
  REQUIRE(r.comments.size() == 2);
  CHECK(r.comments[0].text == "// one");
  CHECK(r.comments[1].loc.line == 2);
}

TEST_CASE("lexer: include and use paths", "[lang][lexer]") {
  auto toks = lex("include <lib/a.scad>\nuse\t<b.scad> use = 3;", "t.scad").tokens;
  CHECK(toks[0].kind == Tok::include);
  CHECK(toks[0].text == "lib/a.scad");
  CHECK(toks[1].kind == Tok::use);
  CHECK(toks[1].text == "b.scad");
  CHECK(toks[2].kind == Tok::identifier);  // `use` not followed by '<' is a name
}

TEST_CASE("lexer: errors carry file, line and column", "[lang][lexer]") {
  try {
    lex("x = 1;\ny = \"open", "t.scad");
    FAIL("no error");
  } catch (const ParseError& e) {
    CHECK(e.loc().str() == "t.scad:2:5");
    CHECK(e.message() == "unterminated string");
  }
  try {
    lex("a = 3 @ 4;", "t.scad");
    FAIL("no error");
  } catch (const ParseError& e) {
    CHECK(e.loc().str() == "t.scad:1:7");
  }
}

TEST_CASE("lexer: a line break inside a string is dropped, as OpenSCAD does", "[lang][lexer]") {
  auto r = lex("x = \"p\n  q\";\ny = 1;", "t.scad");
  CHECK(r.tokens[2].text == "p  q");
  CHECK(r.tokens[4].line == 3);
}

TEST_CASE("lexer: a UTF-8 byte order mark is skipped", "[lang][lexer]") {
  auto toks = lex("\xEF\xBB\xBFx = 1;", "t.scad").tokens;
  CHECK(toks[0].text == "x");
  CHECK(toks[0].column == 1);
}
