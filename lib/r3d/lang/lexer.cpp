#include "r3d/lang/lexer.h"

#include "r3d/lang/utf8.h"

#include <charconv>
#include <cstdlib>
#include <unordered_map>

namespace r3d::lang {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_ident_char(char c) { return is_digit(c) || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
int hex_value(char c) {
  if (is_digit(c)) return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

const std::unordered_map<std::string_view, Tok>& keywords() {
  static const std::unordered_map<std::string_view, Tok> k = {
      {"module", Tok::kw_module}, {"function", Tok::kw_function}, {"if", Tok::kw_if},
      {"else", Tok::kw_else},     {"for", Tok::kw_for},           {"let", Tok::kw_let},
      {"assert", Tok::kw_assert}, {"echo", Tok::kw_echo},         {"each", Tok::kw_each},
      {"true", Tok::kw_true},     {"false", Tok::kw_false},       {"undef", Tok::kw_undef}};
  return k;
}

class Lexer {
 public:
  Lexer(std::string_view text, const std::string& file) : s_(text), file_(file) {}

  LexResult run() {
    LexResult r;
    // A UTF-8 byte order mark (editors on Windows write one) is not part of the text.
    if (s_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = line_start_ = 3;
    for (;;) {
      skip_space_and_comments(r.comments);
      Token t;
      t.line = line_;
      t.column = col();
      if (pos_ >= s_.size()) {
        t.kind = Tok::end;
        r.tokens.push_back(std::move(t));
        return r;
      }
      scan(t);
      r.tokens.push_back(std::move(t));
    }
  }

 private:
  std::string_view s_;
  const std::string& file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  std::size_t line_start_ = 0;

  int col() const { return int(pos_ - line_start_) + 1; }
  char at(std::size_t i) const { return i < s_.size() ? s_[i] : '\0'; }
  void newline() { ++line_; line_start_ = pos_; }

  [[noreturn]] void fail(const std::string& msg, int line, int column) {
    throw ParseError(msg, SourceLoc{file_, line, column});
  }

  void skip_space_and_comments(std::vector<Comment>& comments) {
    while (pos_ < s_.size()) {
      char c = s_[pos_];
      if (c == '\n') { ++pos_; newline(); continue; }
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') { ++pos_; continue; }
      if (c == '/' && at(pos_ + 1) == '/') {
        Comment cm{{}, SourceLoc{file_, line_, col()}};
        std::size_t b = pos_;
        while (pos_ < s_.size() && s_[pos_] != '\n') ++pos_;
        cm.text = std::string(s_.substr(b, pos_ - b));
        comments.push_back(std::move(cm));
        continue;
      }
      if (c == '/' && at(pos_ + 1) == '*') {
        Comment cm{{}, SourceLoc{file_, line_, col()}};
        std::size_t b = pos_;
        pos_ += 2;
        for (;;) {
          if (pos_ >= s_.size()) fail("unterminated comment", cm.loc.line, cm.loc.column);
          if (s_[pos_] == '*' && at(pos_ + 1) == '/') { pos_ += 2; break; }
          if (s_[pos_] == '\n') { ++pos_; newline(); } else ++pos_;
        }
        cm.text = std::string(s_.substr(b, pos_ - b));
        comments.push_back(std::move(cm));
        continue;
      }
      break;
    }
  }

  // Length of a number starting at pos_ ({D}+{E}? | {D}*\.{D}+{E}? | {D}+\.{D}*{E}?), or 0.
  std::size_t number_length() const {
    std::size_t i = pos_;
    std::size_t ints = 0;
    while (is_digit(at(i))) { ++i; ++ints; }
    std::size_t frac = 0;
    if (at(i) == '.') {
      std::size_t j = i + 1;
      while (is_digit(at(j))) { ++j; ++frac; }
      if (ints == 0 && frac == 0) return 0;
      i = j;
    } else if (ints == 0) {
      return 0;
    }
    if (at(i) == 'e' || at(i) == 'E') {
      std::size_t j = i + 1;
      if (at(j) == '+' || at(j) == '-') ++j;
      if (is_digit(at(j))) {
        while (is_digit(at(j))) ++j;
        i = j;
      }
    }
    return i - pos_;
  }

  void scan(Token& t) {
    const char c = s_[pos_];
    // Numbers and identifiers: flex's longest match, the number rule winning ties.
    std::size_t num = number_length();
    std::size_t ident = 0;
    {
      std::size_t i = pos_;
      if (at(i) == '$') ++i;
      std::size_t b = i;
      while (is_ident_char(at(i))) ++i;
      if (i > b) ident = i - pos_;
    }
    if (num > 0 && num >= ident) {
      std::string_view txt = s_.substr(pos_, num);
      t.kind = Tok::number;
      t.text = std::string(txt);
      std::string tmp(txt);
      t.number = std::strtod(tmp.c_str(), nullptr);
      pos_ += num;
      return;
    }
    if (ident > 0) {
      std::string_view word = s_.substr(pos_, ident);
      pos_ += ident;
      t.text = std::string(word);
      if ((word == "include" || word == "use") && scan_path(t)) {
        t.kind = word == "include" ? Tok::include : Tok::use;
        return;
      }
      auto it = keywords().find(word);
      t.kind = it == keywords().end() ? Tok::identifier : it->second;
      return;
    }
    if (c == '"') { scan_string(t); return; }
    auto two = [&](char a, char b) { return c == a && at(pos_ + 1) == b; };
    struct Op2 { char a, b; Tok k; };
    static const Op2 ops2[] = {{'<', '=', Tok::le}, {'>', '=', Tok::ge}, {'=', '=', Tok::eq},
                               {'!', '=', Tok::ne}, {'&', '&', Tok::logical_and}, {'|', '|', Tok::logical_or}};
    for (const auto& o : ops2) {
      if (two(o.a, o.b)) {
        t.kind = o.k;
        t.text = std::string{o.a, o.b};
        pos_ += 2;
        return;
      }
    }
    static const std::pair<char, Tok> ops1[] = {
        {'(', Tok::lparen}, {')', Tok::rparen}, {'[', Tok::lbracket}, {']', Tok::rbracket},
        {'{', Tok::lbrace}, {'}', Tok::rbrace}, {';', Tok::semicolon}, {',', Tok::comma},
        {'.', Tok::dot},    {':', Tok::colon},  {'?', Tok::question}, {'=', Tok::assign},
        {'+', Tok::plus},   {'-', Tok::minus},  {'*', Tok::star},     {'/', Tok::slash},
        {'%', Tok::percent}, {'^', Tok::caret}, {'!', Tok::bang},     {'#', Tok::hash},
        {'<', Tok::lt},     {'>', Tok::gt}};
    for (const auto& [ch, k] : ops1) {
      if (c == ch) {
        t.kind = k;
        t.text = std::string(1, c);
        ++pos_;
        return;
      }
    }
    std::size_t len = utf8_sequence_length(static_cast<unsigned char>(c));
    fail("unexpected character '" + std::string(s_.substr(pos_, len)) + "'", line_, col());
  }

  // After `include` / `use`: [ \t\r\n>]* '<' path '>' (OpenSCAD's lexer rule). Restores the
  // position and returns false when no '<' follows.
  bool scan_path(Token& t) {
    std::size_t save = pos_, save_ls = line_start_;
    int save_line = line_;
    while (pos_ < s_.size() && (s_[pos_] == ' ' || s_[pos_] == '\t' || s_[pos_] == '\r' ||
                                s_[pos_] == '\n' || s_[pos_] == '>')) {
      if (s_[pos_] == '\n') { ++pos_; newline(); } else ++pos_;
    }
    if (at(pos_) != '<') {
      pos_ = save;
      line_ = save_line;
      line_start_ = save_ls;
      return false;
    }
    int line = line_, column = col();
    ++pos_;
    std::size_t b = pos_;
    while (pos_ < s_.size() && s_[pos_] != '>' && s_[pos_] != '\n') ++pos_;
    if (at(pos_) != '>') fail("expected '>' after the file name", line, column);
    t.text = std::string(s_.substr(b, pos_ - b));
    ++pos_;
    return true;
  }

  void scan_string(Token& t) {
    const int line = line_, column = col();
    ++pos_;
    t.kind = Tok::string;
    std::string out;
    for (;;) {
      if (pos_ >= s_.size()) fail("unterminated string", line, column);
      char c = s_[pos_];
      if (c == '"') { ++pos_; break; }
      // OpenSCAD drops a line break written inside a string (\n writes one).
      if (c == '\n') { ++pos_; newline(); continue; }
      if (c != '\\') { out += c; ++pos_; continue; }
      char e = at(pos_ + 1);
      switch (e) {
        case 'n': out += '\n'; pos_ += 2; continue;
        case 't': out += '\t'; pos_ += 2; continue;
        case 'r': out += '\r'; pos_ += 2; continue;
        case '\\': out += '\\'; pos_ += 2; continue;
        case '"': out += '"'; pos_ += 2; continue;
        default: break;
      }
      if (e == 'x' && at(pos_ + 2) >= '0' && at(pos_ + 2) <= '7' && hex_value(at(pos_ + 3)) >= 0) {
        int v = hex_value(at(pos_ + 2)) * 16 + hex_value(at(pos_ + 3));
        // OpenSCAD drops \x00.
        if (v != 0) out += char(v);
        pos_ += 4;
        continue;
      }
      if (e == 'u' || e == 'U') {
        int n = e == 'u' ? 4 : 6;
        bool ok = true;
        unsigned cp = 0;
        for (int i = 0; i < n; ++i) {
          int h = hex_value(at(pos_ + 2 + i));
          if (h < 0) { ok = false; break; }
          cp = cp * 16 + unsigned(h);
        }
        if (ok) {
          if (cp != 0) out += utf8_encode(cp);
          pos_ += 2 + n;
          continue;
        }
      }
      // Unknown escape: OpenSCAD drops the backslash.
      ++pos_;
    }
    t.text = std::move(out);
  }
};

}  // namespace

LexResult lex(std::string_view text, const std::string& filename) { return Lexer(text, filename).run(); }

std::string describe(const Token& t) {
  switch (t.kind) {
    case Tok::end: return "end of input";
    case Tok::string: return "string \"" + t.text + "\"";
    case Tok::include: return "'include <" + t.text + ">'";
    case Tok::use: return "'use <" + t.text + ">'";
    default: return "'" + t.text + "'";
  }
}

}  // namespace r3d::lang
